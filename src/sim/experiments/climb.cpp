#include "sim/experiments/climb.hpp"

#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "sim/experiments/robot_params.hpp"
#include "sim/run_timer.hpp"
#include "sim/trace.hpp"

namespace gremlins::sim {

namespace {

void append_numbers(std::string& b, const char* key, const std::vector<double>& v) {
  b += ",\"";
  b += key;
  b += "\":[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) b += ',';
    b += trace_number(v[i]);
  }
  b += ']';
}

// docs/trace.md, version 2: `climb` at every gait state change (lifts: the move each lift
// makes on entering the state: 1 extend, -1 retract, 0 keeps the previous state's target),
// `climb_sample` at every trace sample, then `climb_end` and `end`.
void write_trace(TraceWriter& w, const ClimbParams& p, const ClimbResult& r) {
  w.header("climb", Json{{"robots", p.robots},
                         {"gait", p.gait.name},
                         {"staircase",
                          {{"rise_m", p.stairs.rise_m},
                           {"tread_m", p.stairs.tread_m},
                           {"steps", p.stairs.count},
                           {"first_face_m", p.stairs.first_face_m}}},
                         {"footprint", {{"length_m", p.pitch_m}}}});
  std::string b;
  int state = -1;
  std::vector<bool> targets(static_cast<std::size_t>(p.robots), false);
  for (const auto& s : r.trace) {
    if (s.state != state && s.state >= 0 && s.state < static_cast<int>(p.gait.states.size())) {
      const auto& next = p.gait.states[static_cast<std::size_t>(s.state)].lifts;
      b = "{\"t\":" + trace_number(s.t) + ",\"ev\":\"climb\",\"state\":" + std::to_string(s.state) +
          ",\"lifts\":[";
      for (std::size_t i = 0; i < targets.size(); ++i) {
        const bool target = i < next.size() && next[i];
        if (i) b += ',';
        b += state < 0 || target != targets[i] ? (target ? "1" : "-1") : "0";
        targets[i] = target;
      }
      b += "],\"x_m\":" + trace_number(s.x) + "}";
      w.line(b);
      state = s.state;
    }
    b = "{\"t\":" + trace_number(s.t) + ",\"ev\":\"climb_sample\",\"x_m\":" + trace_number(s.x);
    append_numbers(b, "base_z_m", s.base_z);
    append_numbers(b, "lift_extension_m", s.lift_ext);
    append_numbers(b, "lift_current_a", s.lift_current);
    append_numbers(b, "drive_current_a", s.drive_current);
    append_numbers(b, "bus_v", s.bus_v);
    b += '}';
    w.line(b);
  }
  const double t_end = r.trace.empty() ? r.time_s : std::max(r.time_s, r.trace.back().t);
  const Json end = {{"t", t_end},
                    {"ev", "climb_end"},
                    {"outcome", mission::outcome_name(r.outcome)},
                    {"mechanism", r.mechanism}};
  w.line(end.dump());
  w.line(Json{{"t", t_end}, {"ev", "end"}, {"reason", mission::outcome_name(r.outcome)}}.dump());
}

class ClimbExperiment final : public TypedExperiment<ClimbConfig> {
 public:
  std::string name() const override { return "climb"; }
  std::vector<std::string> categorical_metrics() const override {
    return {"outcome", "cause", "mechanism", "gait", "final_state", "time_min_sec"};
  }
  std::string summary() const override {
    return "one stair-climbing trial of the Gremlin chain (table 5.1); --trace records it";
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
               "trace sample interval (samples are also taken at every event; 0 = no trace)");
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
    res.metrics["outcome"] = mission::outcome_name(r.outcome);
    res.metrics["cause"] = r.cause;
    res.metrics["mechanism"] = r.mechanism;
    res.metrics["stair_reached"] = r.stair_reached;
    res.metrics["failed_robot"] = r.failed_robot;
    res.metrics["exposure"] = {{"lift_moves", r.exposure.lift_moves},
                               {"limit_events", r.exposure.limit_events},
                               {"switch_events", r.exposure.switch_events},
                               {"riser_contacts", r.exposure.riser_contacts},
                               {"drive_starts", r.exposure.drive_starts}};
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
