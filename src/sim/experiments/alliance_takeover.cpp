#include "sim/experiments/alliance_takeover.hpp"
#include "des/progress.hpp"

#include <optional>
#include <utility>

#include "mission/alliance/alliance_takeover.hpp"
#include "sim/alliance_trace.hpp"
#include "sim/experiments/alliance_params.hpp"
#include "sim/experiments/alliance_world.hpp"
#include "sim/run_timer.hpp"
#include "sim/trace.hpp"

namespace gremlins::sim {

namespace {

using TakeoverConfig = mission::TakeoverConfig;

class AllianceTakeoverExperiment final : public TypedExperiment<TakeoverConfig> {
 public:
  std::string name() const override { return "alliance-takeover"; }
  std::vector<std::string> categorical_metrics() const override {
    return {"taker", "completed_by", "performer_end", "medium"};
  }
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
          "stage_durations_s", &C::stage_durations_s, C{}.stage_durations_s, "[number]", "s",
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
    std::optional<ScenarioTrace> tracer;
    if (ctx.trace) {
      Json extra;
      extra["robots"] = static_cast<int>(cfg.observers) + 1;
      extra["medium"] = mission::medium_name(cfg.medium);
      tracer.emplace(*ctx.trace, name(), std::move(extra));
    }
    const RunTimer timer;
    des::ProgressLine progress(name(), ctx.progress);
    const mission::TakeoverResult r = mission::run_alliance_takeover(
        cfg, ctx.seed, ctx.run, tracer ? &*tracer : nullptr, &progress);
    const Elapsed elapsed = timer.elapsed();

    RunResult out;
    auto& m = out.metrics;
    m["takeover_time_s"] = or_null(r.takeover_time_s);
    m["taker"] = or_null(r.taker);
    m["performer_acquiesce_time_s"] = or_null(r.performer_acquiesce_time_s);
    m["performer_end"] =
        r.performer_end ? Json(behavior::cause_name(*r.performer_end)) : Json(nullptr);
    m["class_activations"] = r.class_activations;
    m["max_in_class"] = r.max_in_class;
    m["overlap_s"] = r.overlap_s;
    m["task_done"] = r.task_done;
    m["task_done_s"] = or_null(r.task_done_s);
    m["completed_by"] = or_null(r.completed_by);
    m["acquiescences"] = r.acquiescences;
    m["boards_heard"] = r.boards_heard;
    m["broadcast_period_s"] = r.broadcast_period_s;
    add_medium_metrics(r.medium, m);
    m["event_driven_robots"] = r.event_driven_robots;
    m["kernel_events"] = r.kernel_events;
    m["simulated_s"] = r.simulated_s;
    report_clock(out.timing, elapsed, r.simulated_s);
    return out;
  }
};

}  // namespace

std::unique_ptr<ExperimentKind> make_alliance_takeover_experiment() {
  return std::make_unique<AllianceTakeoverExperiment>();
}

}  // namespace gremlins::sim
