#include "mission/alliance/alliance_takeover.hpp"

#include <memory>
#include <random>
#include <string>

#include "behavior/controller.hpp"
#include "des/progress.hpp"
#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "mission/class_occupancy.hpp"

namespace gremlins::mission {

namespace {

using behavior::SetId;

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
  bool notifies() const override { return true; }
  void set_done() {
    done = true;
    for (auto* c : controllers) c->inputs_changed();
  }
  bool done = false;
  std::vector<behavior::Controller*> controllers;  // told when the task is done
};

// Ground truth for the result.
class Recorder final : public behavior::AllianceObserver {
 public:
  Recorder(des::Simulator& sim, const behavior::TaskTable& t, TaskDone& done)
      : sim_(sim), table_(t), done_(done) {}
  void activated(behavior::RobotId r, SetId s, des::Time t, behavior::ActivationCause c) override {
    if (table_.position(s) == 0) {
      occupancy.enter(t);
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
    if (c != EndCause::completed || last) occupancy.leave(t);
    if (c == EndCause::completed && last && !done_.done) {
      done_.set_done();
      done_at = t;
      completed_by = r;
      sim_.stop();
    }
  }
  void claim_heard(behavior::RobotId, behavior::RobotId, SetId, des::Time) override {
    ++boards_heard;
  }

  std::uint64_t class_activations = 0, acquiescences = 0, boards_heard = 0;
  std::optional<des::Time> takeover, done_at, performer_end_t;
  std::optional<behavior::EndCause> performer_end;
  behavior::RobotId taker = 0, completed_by = 0;
  ClassOccupancy occupancy;

 private:
  des::Simulator& sim_;
  const behavior::TaskTable& table_;
  TaskDone& done_;
};

TakeoverResult result_of(const Recorder& rec, const TaskDone& done) {
  auto opt_s = [](const std::optional<des::Time>& t) {
    return t ? std::optional<double>(t->to_seconds()) : std::nullopt;
  };
  TakeoverResult out;
  out.takeover_time_s = opt_s(rec.takeover);
  if (rec.takeover) out.taker = rec.taker;
  out.performer_end = rec.performer_end;
  if (rec.performer_end && (*rec.performer_end == behavior::EndCause::acquiesced_psi ||
                            *rec.performer_end == behavior::EndCause::acquiesced_lambda))
    out.performer_acquiesce_time_s = opt_s(rec.performer_end_t);
  out.class_activations = rec.class_activations;
  out.max_in_class = rec.occupancy.max_in_class();
  out.overlap_s = rec.occupancy.overlap().to_seconds();
  out.task_done = done.done;
  out.task_done_s = opt_s(rec.done_at);
  if (rec.done_at) out.completed_by = rec.completed_by;
  out.acquiescences = rec.acquiescences;
  out.boards_heard = rec.boards_heard;
  return out;
}

}  // namespace

TakeoverResult run_alliance_takeover(const TakeoverConfig& cfg, std::uint64_t seed,
                                     std::uint64_t run, ScenarioObserver* observer,
                                     des::ProgressLine* progress) {
  const auto n_sets = static_cast<int>(cfg.stages);
  std::vector<SetId> ids;
  std::vector<std::string> names;
  for (int k = 1; k <= n_sets; ++k) {
    ids.push_back(static_cast<SetId>(k));
    names.push_back("stage " + std::to_string(k));
  }
  const behavior::TaskTable table(n_sets, {{"class", ids}}, names);
  const des::RandomStreams streams(seed, run);
  const int robots = static_cast<int>(cfg.observers) + 1;
  Medium world(cfg, table, robots, cfg.alliance.rho_s, cfg.alliance.tau_s, streams);
  des::Simulator& sim = world.sim();

  TaskDone done;
  Recorder rec(sim, table, done);
  AllianceTee tee;
  tee.add(&rec);
  if (observer) {
    observer->started(table);
    tee.add(observer);
  }

  std::vector<std::unique_ptr<behavior::Controller>> ctl;
  std::vector<std::unique_ptr<TimedStage>> stages;
  des::Engine phases = streams.stream("alliance/update-phase");
  for (int r = 0; r < robots; ++r) {
    auto p = behavior::alliance_params_for(cfg.alliance, static_cast<std::size_t>(r),
                                           static_cast<std::size_t>(n_sets), &streams);
    ctl.push_back(std::make_unique<behavior::Controller>(
        sim, static_cast<behavior::RobotId>(r), table, std::move(p), world.comms(r), done, &tee));
    for (int k = 1; k <= n_sets; ++k) {
      const bool stall = r == 0 && k == cfg.stall_stage;
      stages.push_back(std::make_unique<TimedStage>(
          sim, static_cast<SetId>(k),
          des::Time::from_seconds(cfg.stage_durations_s[static_cast<std::size_t>(k - 1)]), stall));
      ctl.back()->set_action(static_cast<SetId>(k), stages.back().get());
    }
  }
  for (auto& c : ctl) done.controllers.push_back(c.get());
  std::uniform_real_distribution<double> u(0, cfg.alliance.update_period_s);
  for (int r = 0; r < robots; ++r)
    ctl[static_cast<std::size_t>(r)]->start(des::Time::from_seconds(u(phases)) %
                                            des::Time::from_seconds(cfg.alliance.update_period_s));
  ctl[0]->activate_now(1);

  des::ProgressLine quiet("", false);
  des::run_until_showing(sim, des::Time::from_seconds(cfg.duration_s),
                         progress ? *progress : quiet);
  rec.occupancy.finish(sim.now());

  TakeoverResult out = result_of(rec, done);
  out.broadcast_period_s = world.broadcast_period_s();
  out.medium = world.stats();
  for (const auto& c : ctl) out.event_driven_robots += c->event_driven();
  out.kernel_events = sim.stats().executed;
  out.simulated_s = sim.now().to_seconds();
  return out;
}

}  // namespace gremlins::mission
