#include "sim/experiments/alliance_takeover.hpp"

#include <algorithm>
#include <optional>
#include <random>

#include "behavior/controller.hpp"
#include "behavior/ideal_medium.hpp"
#include "sim/alliance_trace.hpp"
#include "sim/experiments/alliance_params.hpp"
#include "sim/experiments/alliance_world.hpp"
#include "sim/run_timer.hpp"
#include "sim/trace.hpp"

namespace gremlins::sim {

namespace {

using behavior::SetId;

const std::vector<double> kDefaultStageDurations = {18, 20, 22, 24, 26};

struct TakeoverConfig : AllianceMedium {
  std::int64_t observers = 1;
  std::int64_t stages = 5;
  std::vector<double> stage_durations_s = kDefaultStageDurations;
  std::int64_t stall_stage = 5;
  double duration_s = 600;
  AllianceConfig alliance;
};

// A stage of the class: completes after its duration, unless it is the performer's stall.
class TimedStage final : public behavior::BehaviorSet {
 public:
  TimedStage(des::Simulator& sim, SetId set, des::Time d, bool stall)
      : sim_(sim), set_(set), d_(d), stall_(stall) {}
  void activate(behavior::Controller& c) override {
    if (stall_) return;
    ev_ = sim_.schedule(d_, [this, &c] { c.complete(set_); });
  }
  void deactivate() override { sim_.cancel(ev_); }

 private:
  des::Simulator& sim_;
  SetId set_;
  des::Time d_;
  bool stall_;
  des::EventId ev_;
};

class TaskDone final : public behavior::Sensors {
 public:
  bool applicable(behavior::TaskId, SetId) const override { return !done; }
  bool done = false;
};

// Ground truth for the metrics.
class Recorder final : public behavior::AllianceObserver {
 public:
  Recorder(des::Simulator& sim, const behavior::TaskTable& t, TaskDone& done)
      : sim_(sim), table_(t), done_(done) {}
  void activated(behavior::RobotId r, SetId s, des::Time t, behavior::ActivationCause c) override {
    if (table_.position(s) == 0) {
      enter(t);
      if (c != behavior::ActivationCause::forced) {
        ++class_activations;
        if (r != 0 && !takeover) {
          takeover = t;
          taker = r;
        }
      }
    }
  }
  void deactivated(behavior::RobotId r, SetId s, des::Time t, behavior::EndCause c) override {
    using behavior::EndCause;
    const bool last = table_.next_in_class(s) == behavior::kIdle;
    if (c == EndCause::acquiesced_psi || c == EndCause::acquiesced_lambda) ++acquiescences;
    if (r == 0 && !performer_end) {
      if (c != EndCause::completed || last) {
        performer_end = c;
        performer_end_t = t;
      }
    }
    if (c != EndCause::completed || last) leave(t);
    if (c == EndCause::completed && last && !done_.done) {
      done_.done = true;
      done_at = t;
      completed_by = r;
      sim_.stop();
    }
  }
  void claim_heard(behavior::RobotId, behavior::RobotId, SetId, des::Time) override {
    ++boards_heard;
  }
  void finish(des::Time t) {
    if (in_class_ >= 2) overlap += t - overlap_since_;
  }

  std::uint64_t class_activations = 0, acquiescences = 0, boards_heard = 0;
  std::optional<des::Time> takeover, done_at, performer_end_t;
  std::optional<behavior::EndCause> performer_end;
  behavior::RobotId taker = 0, completed_by = 0;
  int max_in_class = 0;
  des::Time overlap;

 private:
  void enter(des::Time t) {
    if (++in_class_ == 2) overlap_since_ = t;
    max_in_class = std::max(max_in_class, in_class_);
  }
  void leave(des::Time t) {
    if (in_class_-- == 2) overlap += t - overlap_since_;
  }
  des::Simulator& sim_;
  const behavior::TaskTable& table_;
  TaskDone& done_;
  int in_class_ = 0;
  des::Time overlap_since_;
};

class AllianceTakeoverExperiment final : public TypedExperiment<TakeoverConfig> {
 public:
  std::string name() const override { return "alliance-takeover"; }
  std::string summary() const override {
    return "ALLIANCE: observers take a behaviour class over from a performer that stalls";
  }

 protected:
  const Schema<TakeoverConfig>& schema() const override {
    static const Schema<TakeoverConfig> s = [] {
      using C = TakeoverConfig;
      Schema<C> s;
      s.integer("observers", &C::observers, std::int64_t{1}, std::int64_t{1}, std::int64_t{65533},
                "1", "robots watching the performer (ids 1..N)");
      s.integer("stages", &C::stages, std::int64_t{5}, std::int64_t{1},
                std::int64_t{behavior::kMaxClassSets}, "1", "behaviour sets in the class");
      s.custom(
          "stage_durations_s", &C::stage_durations_s, kDefaultStageDurations, "[number]", "s",
          "> 0, one per stage",
          [](const Json& v, const ConfigSource& src, const std::string& path) {
            return parse_numbers(v, src, path, time_bounds(Bounds::above(0)));
          },
          [](const std::vector<double>& d) { return Json(d); },
          "time each stage takes (performer and takers alike)");
      s.integer("stall_stage", &C::stall_stage, std::int64_t{5}, std::int64_t{0},
                std::int64_t{behavior::kMaxClassSets}, "1",
                "the performer stalls for ever in this stage (1-based; 0 = never)");
      s.number("duration_s", &C::duration_s, 600.0, Bounds::above(0), "s",
               "simulated time (the longest a run may take)");
      add_medium_params(s);
      s.group("alliance", &C::alliance, alliance_schema(), "ALLIANCE parameters");
      s.check([](const C& c, const ConfigSource& src, const std::string&) {
        if (static_cast<std::int64_t>(c.stage_durations_s.size()) != c.stages) {
          const Json got = c.stage_durations_s;
          src.fail("stage_durations_s",
                   "one duration per stage (stages = " + std::to_string(c.stages) + ")", &got);
        }
        if (c.stall_stage > c.stages) {
          const Json got = c.stall_stage;
          src.fail("stall_stage", "0 or a stage 1.." + std::to_string(c.stages), &got);
        }
        if (c.alliance.class_weights.size() != 1 &&
            static_cast<std::int64_t>(c.alliance.class_weights.size()) != c.stages) {
          const Json got = c.alliance.class_weights;
          src.fail("alliance.class_weights",
                   "one weight or one per stage (" + std::to_string(c.stages) + ")", &got);
        }
        const auto robots = static_cast<std::size_t>(c.observers) + 1;
        check_alliance(c.alliance, robots, static_cast<std::size_t>(c.stages), src, "alliance");
        check_medium(c, robots, c.duration_s, src);
      });
      return s;
    }();
    return s;
  }

  RunResult run_typed(const TakeoverConfig& cfg, const RunContext& ctx) const override {
    const auto n_sets = static_cast<int>(cfg.stages);
    std::vector<SetId> ids;
    std::vector<std::string> names;
    for (int k = 1; k <= n_sets; ++k) {
      ids.push_back(static_cast<SetId>(k));
      names.push_back("stage " + std::to_string(k));
    }
    const behavior::TaskTable table(n_sets, {{"class", ids}}, names);
    const des::RandomStreams streams(ctx.seed, ctx.run);
    const int robots = static_cast<int>(cfg.observers) + 1;
    AllianceWorld world(cfg, table, robots, cfg.alliance.rho_s, cfg.alliance.tau_s, streams);
    des::Simulator& sim = world.sim();

    TaskDone done;
    Recorder rec(sim, table, done);
    std::optional<AllianceTrace> tracer;
    AllianceTee tee;
    tee.add(&rec);
    if (ctx.trace) {
      Json meta = alliance_trace_meta(table);
      meta["robots"] = robots;
      meta["medium"] = mission::medium_name(cfg.medium);
      ctx.trace->header(name(), meta);
      tracer.emplace(*ctx.trace);
      tee.add(&*tracer);
    }

    std::vector<std::unique_ptr<behavior::Controller>> ctl;
    std::vector<std::unique_ptr<TimedStage>> stages;
    des::Engine phases = streams.stream("alliance/update-phase");
    for (int r = 0; r < robots; ++r) {
      auto p = alliance_params_for(cfg.alliance, static_cast<std::size_t>(r),
                                   static_cast<std::size_t>(n_sets));
      ctl.push_back(std::make_unique<behavior::Controller>(
          sim, static_cast<behavior::RobotId>(r), table, std::move(p), world.comms(r), done, &tee));
      for (int k = 1; k <= n_sets; ++k) {
        const bool stall = r == 0 && k == cfg.stall_stage;
        stages.push_back(std::make_unique<TimedStage>(
            sim, static_cast<SetId>(k),
            des::Time::from_seconds(cfg.stage_durations_s[static_cast<std::size_t>(k - 1)]),
            stall));
        ctl.back()->set_action(static_cast<SetId>(k), stages.back().get());
      }
    }
    std::uniform_real_distribution<double> u(0, cfg.alliance.update_period_s);
    for (int r = 0; r < robots; ++r)
      ctl[static_cast<std::size_t>(r)]->start(
          des::Time::from_seconds(u(phases)) %
          des::Time::from_seconds(cfg.alliance.update_period_s));
    ctl[0]->activate_now(1);

    const RunTimer timer;
    sim.run_until(des::Time::from_seconds(cfg.duration_s));
    const Elapsed elapsed = timer.elapsed();
    rec.finish(sim.now());

    using behavior::cause_name;
    auto opt_s = [](const std::optional<des::Time>& t) {
      return t ? Json(t->to_seconds()) : Json(nullptr);
    };
    RunResult out;
    auto& m = out.metrics;
    m["takeover_time_s"] = opt_s(rec.takeover);
    m["taker"] = rec.takeover ? Json(rec.taker) : Json(nullptr);
    m["performer_acquiesce_time_s"] =
        rec.performer_end && (*rec.performer_end == behavior::EndCause::acquiesced_psi ||
                              *rec.performer_end == behavior::EndCause::acquiesced_lambda)
            ? opt_s(rec.performer_end_t)
            : Json(nullptr);
    m["performer_end"] = rec.performer_end ? Json(cause_name(*rec.performer_end)) : Json(nullptr);
    m["class_activations"] = rec.class_activations;
    m["max_in_class"] = rec.max_in_class;
    m["overlap_s"] = rec.overlap.to_seconds();
    m["task_done"] = done.done;
    m["task_done_s"] = opt_s(rec.done_at);
    m["completed_by"] = rec.done_at ? Json(rec.completed_by) : Json(nullptr);
    m["acquiescences"] = rec.acquiescences;
    m["boards_heard"] = rec.boards_heard;
    m["broadcast_period_s"] = world.broadcast_period_s();
    add_medium_metrics(world.stats(), m);
    m["kernel_events"] = sim.stats().executed;
    m["simulated_s"] = sim.now().to_seconds();
    report_clock(out.timing, elapsed, sim.now().to_seconds());
    return out;
  }
};

}  // namespace

std::unique_ptr<ExperimentKind> make_alliance_takeover_experiment() {
  return std::make_unique<AllianceTakeoverExperiment>();
}

}  // namespace gremlins::sim
