#include "sim/experiments/climb.hpp"

#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "sim/experiments/robot_params.hpp"
#include "sim/run_timer.hpp"

namespace gremlins::sim {

namespace {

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
    Json trace = Json::object();
    Json t = Json::array(), st = Json::array(), x = Json::array();
    for (const auto& s : r.trace) {
      t.push_back(s.t);
      st.push_back(s.state);
      x.push_back(s.x);
    }
    trace["t_s"] = t;
    trace["state"] = st;
    trace["chain_x_m"] = x;
    for (int k = 0; k < p.robots; ++k) {
      Json bz = Json::array(), le = Json::array(), lc = Json::array(), dc = Json::array(),
           bv = Json::array();
      for (const auto& s : r.trace) {
        const auto i = static_cast<std::size_t>(k);
        bz.push_back(s.base_z[i]);
        le.push_back(s.lift_ext[i]);
        lc.push_back(s.lift_current[i]);
        dc.push_back(s.drive_current[i]);
        bv.push_back(s.bus_v[i]);
      }
      trace["robot_" + std::to_string(k + 1)] = Json{{"base_z_m", bz},
                                                     {"lift_extension_m", le},
                                                     {"lift_current_a", lc},
                                                     {"drive_current_a", dc},
                                                     {"bus_v", bv}};
    }
    res.metrics["trace"] = trace;
    report_clock(res.timing, elapsed, r.time_s);
    return res;
  }
};

}  // namespace

std::unique_ptr<ExperimentKind> make_climb_experiment() {
  return std::make_unique<ClimbExperiment>();
}

}  // namespace gremlins::sim
