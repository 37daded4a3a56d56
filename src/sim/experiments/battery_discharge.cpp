#include "sim/experiments/battery_discharge.hpp"

#include <cmath>

#include "robot/nimh_battery.hpp"
#include "robot/ode_solver.hpp"
#include "sim/experiments/robot_params.hpp"
#include "sim/run_timer.hpp"

namespace gremlins::sim {

namespace {

struct BatteryDischargeConfig {
  robot::BatteryParams battery;
  double current_a = 0.35;
  double initial_dod = 0.0;
  double cutoff_v = 6.0;
  std::int64_t samples = 41;
  robot::SolverOptions solver;
};

class DischargeOde final : public robot::OdeSystem {
 public:
  DischargeOde(const robot::NimhBattery& b, double i, double cutoff)
      : b_(b), i_(i), cutoff_(cutoff) {}
  std::size_t size() const override { return 1; }
  void derivatives(double, std::span<const double>, std::span<double> d) override {
    d[0] = i_ / 3600.0;
  }
  std::size_t root_count() const override { return 1; }
  void roots(double, std::span<const double> y, std::span<double> g) override {
    g[0] = b_.terminal_v(y[0], i_) - cutoff_;
  }

 private:
  const robot::NimhBattery& b_;
  double i_, cutoff_;
};

class BatteryDischargeExperiment final : public TypedExperiment<BatteryDischargeConfig> {
 public:
  std::string name() const override { return "battery-discharge"; }
  std::string summary() const override {
    return "NiMH pack constant-current discharge, CVODE against the closed form";
  }
  // Cross-field: the cut-off must be crossed between the start and 0.999 Q, or there is
  // no discharge to compare.
  Json resolve(const Json& params, const ConfigSource& src) const override {
    const auto c = schema().parse(params, src);
    const robot::NimhBattery bat(c.battery);
    const double v_start = bat.terminal_v(c.initial_dod * c.battery.capacity_ah, c.current_a);
    const double v_end = bat.terminal_v(0.999 * c.battery.capacity_ah, c.current_a);
    if (!(c.cutoff_v < v_start && c.cutoff_v >= v_end)) {
      const Json got(c.cutoff_v);
      src.fail("cutoff_v",
               "a voltage in [" + format_number(v_end) + ", " + format_number(v_start) +
                   ") V, the pack's terminal voltage at current_a between the start and 0.999 Q",
               &got);
    }
    return schema().emit(c);
  }

 protected:
  const Schema<BatteryDischargeConfig>& schema() const override {
    static const Schema<BatteryDischargeConfig> s = [] {
      Schema<BatteryDischargeConfig> s;
      s.group("battery", &BatteryDischargeConfig::battery, battery_schema(), "the pack");
      s.number("current_a", &BatteryDischargeConfig::current_a, 0.35, Bounds{0, 100, true}, "A",
               "constant discharge current (default 1C)");
      s.number("initial_dod", &BatteryDischargeConfig::initial_dod, 0.0, Bounds{0, 0.99}, "1",
               "charge drawn at the start / Q");
      s.number("cutoff_v", &BatteryDischargeConfig::cutoff_v, 6.0, Bounds::above(0), "V",
               "end-of-discharge terminal voltage (1.0 V per cell)");
      s.integer("samples", &BatteryDischargeConfig::samples, std::int64_t{41}, std::int64_t{2},
                std::int64_t{100'000}, "1", "uniformly spaced samples up to the cut-off");
      s.group("solver", &BatteryDischargeConfig::solver, solver_schema(1e-6, 1e-9),
              "CVODE options");
      return s;
    }();
    return s;
  }

  RunResult run_typed(const BatteryDischargeConfig& c, const RunContext&) const override {
    const RunTimer timer;
    const robot::NimhBattery bat(c.battery);
    const double q0 = c.initial_dod * c.battery.capacity_ah;
    // Closed-form cut-off time: V(q) is decreasing in q; bisect V(q) = cutoff.
    double lo = q0, hi = 0.999 * c.battery.capacity_ah;
    RunResult res;
    if (bat.terminal_v(lo, c.current_a) <= c.cutoff_v ||
        bat.terminal_v(hi, c.current_a) > c.cutoff_v) {
      res.metrics["error"] = "the cut-off voltage is not crossed between the start and 0.999 Q";
      res.metrics["max_rel_error"] = nullptr;
      return res;
    }
    for (int k = 0; k < 200; ++k) {
      const double mid = (lo + hi) / 2;
      (bat.terminal_v(mid, c.current_a) > c.cutoff_v ? lo : hi) = mid;
    }
    const double t_cut_exact = ((lo + hi) / 2 - q0) * 3600.0 / c.current_a;
    DischargeOde ode(bat, c.current_a, c.cutoff_v);
    const double y0[1] = {q0};
    robot::OdeSolver solver(ode, 0.0, y0, c.solver);
    double max_err = 0;
    Json samples = Json::array();
    double t_cut = -1;
    for (std::int64_t k = 0; k < c.samples; ++k) {
      const double t = t_cut_exact * static_cast<double>(k) / static_cast<double>(c.samples);
      const auto r = solver.advance_to(t);
      if (r.root) t_cut = r.t;
      const double v = bat.terminal_v(solver.state()[0], c.current_a);
      const double v_exact = bat.constant_current_v(q0, c.current_a, solver.time());
      max_err = std::max(max_err, std::abs(v - v_exact) / std::abs(v_exact));
      samples.push_back(Json{{"t_s", solver.time()},
                             {"charge_drawn_ah", solver.state()[0]},
                             {"terminal_v", v},
                             {"terminal_exact_v", v_exact}});
    }
    while (t_cut < 0) {
      const auto r = solver.advance_to(2 * t_cut_exact);
      t_cut = r.root ? r.t : 2 * t_cut_exact;
    }
    const double cut_err = std::abs(t_cut - t_cut_exact) / t_cut_exact;
    max_err = std::max(max_err, cut_err);
    res.metrics["max_rel_error"] = max_err;
    res.metrics["cutoff_time_s"] = t_cut;
    res.metrics["cutoff_time_exact_s"] = t_cut_exact;
    res.metrics["cutoff_time_rel_error"] = cut_err;
    res.metrics["full_charge_ocv_v"] = bat.open_circuit_v(0);
    res.metrics["delivered_ah"] = t_cut * c.current_a / 3600.0;
    res.metrics["samples"] = samples;
    const Elapsed elapsed = timer.elapsed();
    report_clock(res.timing, elapsed, t_cut);
    return res;
  }
};

}  // namespace

std::unique_ptr<ExperimentKind> make_battery_discharge_experiment() {
  return std::make_unique<BatteryDischargeExperiment>();
}

}  // namespace gremlins::sim
