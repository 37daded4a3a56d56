#include "sim/experiments/climb.hpp"

#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "sim/experiments/robot_params.hpp"
#include "sim/run_timer.hpp"
#include "sim/trace.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace gremlins::sim {

namespace {

// The climb's trace (docs/trace.md, kind "climb"): `climb` at every gait state entered,
// `lift` at every opto limit switch, `plant` for the other plant events, `sample` every
// trace_dt_s, then `climb_end` and `end`; merged in time order (ties keep this order).
void write_trace(TraceWriter& w, const ClimbParams& p, const ClimbResult& r) {
  Json states = Json::array();
  for (const auto& st : p.gait.states) {
    Json lifts = Json::array();
    for (bool b : st.lifts) lifts.push_back(b ? 1 : 0);
    states.push_back(Json{{"lifts", lifts}, {"forward", st.forward}, {"done", st.done}});
  }
  Json stairs = Json{{"rise_m", p.stairs.rise_m},
                     {"tread_m", p.stairs.tread_m},
                     {"steps", p.stairs.count},
                     {"first_face_m", p.stairs.first_face_m}};
  w.header("climb", Json{{"robots", p.robots},
                         {"gait", p.gait.name},
                         {"gait_states", states},
                         {"pitch_m", p.pitch_m},
                         {"staircase", stairs}});
  std::vector<std::pair<double, Json>> lines;
  for (const auto& st : r.steps)
    lines.emplace_back(
        st.t,
        Json{
            {"t", st.t}, {"ev", "climb"}, {"state", st.state}, {"lifts", st.lifts}, {"x_m", st.x}});
  for (const auto& e : r.events) {
    if (e.what.rfind("state ", 0) == 0 || e.what.rfind("finish", 0) == 0) continue;
    if (e.what == "extended limit" || e.what == "retracted limit")
      lines.emplace_back(e.plant_t, Json{{"t", e.plant_t},
                                         {"ev", "lift"},
                                         {"robot", e.robot},
                                         {"at", e.what == "extended limit" ? 1 : -1}});
    else
      lines.emplace_back(
          e.plant_t, Json{{"t", e.plant_t}, {"ev", "plant"}, {"robot", e.robot}, {"what", e.what}});
  }
  for (const auto& s : r.trace)
    lines.emplace_back(s.t, Json{{"t", s.t},
                                 {"ev", "sample"},
                                 {"state", s.state},
                                 {"x_m", s.x},
                                 {"base_z_m", s.base_z},
                                 {"lift_extension_m", s.lift_ext},
                                 {"lift_current_a", s.lift_current},
                                 {"drive_current_a", s.drive_current},
                                 {"bus_v", s.bus_v}});
  std::stable_sort(lines.begin(), lines.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [t, j] : lines) w.line(j.dump());
  w.line(Json{{"t", r.time_s},
              {"ev", "climb_end"},
              {"outcome", r.outcome},
              {"mechanism", r.mechanism},
              {"cause", r.cause},
              {"stair_reached", r.stair_reached}}
             .dump());
  w.line(Json{{"t", r.time_s},
              {"ev", "end"},
              {"reason", r.outcome == "success" ? std::string("done") : "failed: " + r.mechanism}}
             .dump());
}

class ClimbExperiment final : public TypedExperiment<ClimbConfig> {
 public:
  std::string name() const override { return "climb"; }
  std::string summary() const override {
    return "one stair-climbing trial of the Gremlin chain with a trace (table 5.1)";
  }

  Json resolve(const Json& params, const ConfigSource& src) const override {
    const auto c = schema().parse(params, src);
    check_climb(c, src);
    return schema().emit(c);
  }

 protected:
  const Schema<ClimbConfig>& schema() const override {
    static const Schema<ClimbConfig> s = [] {
      Schema<ClimbConfig> s = climb_schema<ClimbConfig>();
      s.number("trace_dt_s", &ClimbParams::trace_dt_s, 0.5, Bounds::between(0, 1e8), "s",
               "interval of the `sample` records in the --trace file (samples are also taken "
               "at every event; 0 = none)");
      s.boolean("randomize", &ClimbParams::randomize, false,
                "draw robot variation and faults from (seed, run); false = nominal robots");
      s.integer("trial", &ClimbConfig::trial, std::int64_t{0}, std::int64_t{0},
                std::int64_t{10'000'000}, "1",
                "which trial's random streams to use (\"trial/<trial>/...\"): with randomize, "
                "replays trial <trial> of climb-trials at the same seed and run");
      return s;
    }();
    return s;
  }

  RunResult run_typed(const ClimbConfig& c, const RunContext& ctx) const override {
    const auto p = prepared(c);
    const des::RandomStreams streams(ctx.seed, ctx.run);
    const RunTimer timer;
    des::Simulator sim;
    const auto r = run_climb_trial(sim, p, streams, "trial/" + std::to_string(c.trial) + "/", true);
    const Elapsed elapsed = timer.elapsed();
    RunResult res;
    res.metrics["outcome"] = r.outcome;
    res.metrics["cause"] = r.cause;
    res.metrics["mechanism"] = r.mechanism;
    res.metrics["stair_reached"] = r.stair_reached;
    res.metrics["time_s"] = r.time_s;
    res.metrics["time_min_sec"] = min_sec(r.time_s);
    res.metrics["gait"] = p.gait.name;
    res.metrics["final_state"] = r.final_state;
    res.metrics["state_transitions"] = r.transitions;
    res.metrics["initial_dod"] = r.initial_dod;
    res.metrics["charge_used_ah"] = r.charge_used_ah;
    res.metrics["min_bus_v"] = r.min_bus_v;
    res.metrics["solver_steps"] = r.solver.steps;
    res.metrics["solver_rhs_evaluations"] = r.solver.rhs_evaluations;
    res.metrics["solver_reinitializations"] = r.solver.reinitializations;
    res.metrics["kernel_events"] = r.kernel_events;
    Json events = Json::array();
    for (const auto& e : r.events)
      events.push_back(Json{{"t_s", e.plant_t},
                            {"robot", e.robot},
                            {"what", e.what},
                            {"solver_steps", e.solver_steps}});
    res.metrics["events"] = events;
    if (ctx.trace) write_trace(*ctx.trace, p, r);
    report_clock(res.timing, elapsed, r.time_s);
    return res;
  }
};

}  // namespace

std::unique_ptr<ExperimentKind> make_climb_experiment() {
  return std::make_unique<ClimbExperiment>();
}

}  // namespace gremlins::sim
