#include "sim/experiments/motor_step.hpp"

#include <cmath>
#include <numbers>

#include "robot/dc_motor.hpp"
#include "robot/ode_solver.hpp"
#include "sim/experiments/robot_params.hpp"
#include "sim/run_timer.hpp"

namespace gremlins::sim {

namespace {

struct MotorStepConfig {
  robot::MotorParams motor;
  double voltage_v = 6.0;
  double load_torque_nm = 0.0;
  double duration_s = 0.3;
  std::int64_t samples = 40;
  robot::SolverOptions solver;
};

class MotorOde final : public robot::OdeSystem {
 public:
  MotorOde(const robot::MotorParams& m, double v, double tau) : m_(m), v_(v), tau_(tau) {}
  std::size_t size() const override { return 2; }
  void derivatives(double, std::span<const double> y, std::span<double> d) override {
    const auto r = robot::motor_derivatives(m_, v_, tau_, y[0], y[1]);
    d[0] = r[0];
    d[1] = r[1];
  }

 private:
  robot::MotorParams m_;
  double v_, tau_;
};

class MotorStepExperiment final : public TypedExperiment<MotorStepConfig> {
 public:
  std::string name() const override { return "motor-step"; }
  std::string summary() const override {
    return "DC gear motor step response, CVODE against the closed form";
  }

 protected:
  const Schema<MotorStepConfig>& schema() const override {
    static const Schema<MotorStepConfig> s = [] {
      Schema<MotorStepConfig> s;
      s.group("motor", &MotorStepConfig::motor, motor_schema(), "the gear motor");
      s.number("voltage_v", &MotorStepConfig::voltage_v, 6.0, Bounds::between(-100, 100), "V",
               "terminal voltage step");
      s.number("load_torque_nm", &MotorStepConfig::load_torque_nm, 0.0, Bounds::between(-10, 10),
               "N m", "constant load torque on the output shaft");
      s.number("duration_s", &MotorStepConfig::duration_s, 0.3, Bounds{1e-5, 1e4, true}, "s",
               "end of the sampled response");
      s.integer("samples", &MotorStepConfig::samples, std::int64_t{40}, std::int64_t{2},
                std::int64_t{100'000}, "1", "sample times, geometric from 10 us");
      s.group("solver", &MotorStepConfig::solver, solver_schema(1e-6, 1e-9), "CVODE options");
      return s;
    }();
    return s;
  }

  RunResult run_typed(const MotorStepConfig& c, const RunContext&) const override {
    const RunTimer timer;
    MotorOde ode(c.motor, c.voltage_v, c.load_torque_nm);
    const double y0[2] = {0, 0};
    robot::OdeSolver solver(ode, 0.0, y0, c.solver);
    const robot::MotorStepResponse exact(c.motor, c.voltage_v, c.load_torque_nm);
    const double rpm = 60.0 / (2 * std::numbers::pi) / c.motor.gear_ratio;
    std::vector<std::array<double, 4>> rows;
    double peak_i = 0, peak_w = 0;
    const double t_first = std::min(1e-5, c.duration_s);
    for (std::int64_t k = 0; k < c.samples; ++k) {
      const double f = static_cast<double>(k) / static_cast<double>(c.samples - 1);
      const double t = t_first * std::pow(c.duration_s / t_first, f);
      solver.advance_to(t);
      const auto y = solver.state();
      const auto e = exact.at(t);
      rows.push_back({y[0], y[1], e[0], e[1]});
      peak_i = std::max(peak_i, std::abs(e[0]));
      peak_w = std::max(peak_w, std::abs(e[1]));
    }
    double max_err = 0;
    Json samples = Json::array();
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const auto& r = rows[k];
      const double f = static_cast<double>(k) / static_cast<double>(c.samples - 1);
      const double t = t_first * std::pow(c.duration_s / t_first, f);
      const double ei = peak_i > 0 ? std::abs(r[0] - r[2]) / peak_i : 0;
      const double ew = peak_w > 0 ? std::abs(r[1] - r[3]) / peak_w : 0;
      max_err = std::max({max_err, ei, ew});
      samples.push_back(Json{{"t_s", t},
                             {"current_a", r[0]},
                             {"current_exact_a", r[2]},
                             {"output_rpm", r[1] * rpm},
                             {"output_exact_rpm", r[3] * rpm}});
    }
    const auto ss = exact.steady_state();
    const auto cnt = solver.counters();
    RunResult res;
    res.metrics["max_rel_error"] = max_err;
    res.metrics["steady_current_a"] = ss[0];
    res.metrics["steady_output_rpm"] = ss[1] * rpm;
    res.metrics["electrical_time_constant_s"] = c.motor.inductance_h / c.motor.resistance_ohm;
    res.metrics["mechanical_time_constant_s"] = c.motor.rotor_inertia * c.motor.resistance_ohm /
                                                (c.motor.torque_constant * c.motor.torque_constant +
                                                 c.motor.resistance_ohm * c.motor.viscous_friction);
    res.metrics["solver_steps"] = cnt.steps;
    res.metrics["samples"] = samples;
    const Elapsed elapsed = timer.elapsed();
    report_clock(res.timing, elapsed, c.duration_s);
    return res;
  }
};

}  // namespace

std::unique_ptr<ExperimentKind> make_motor_step_experiment() {
  return std::make_unique<MotorStepExperiment>();
}

}  // namespace gremlins::sim
