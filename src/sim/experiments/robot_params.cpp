#include "sim/experiments/robot_params.hpp"

#include <cmath>
#include <cstdio>

namespace gremlins::sim {

using namespace robot;
using namespace behavior;

namespace {
constexpr int kMaxRobots = behavior::kMaxChainRobots;
// A coupling plate with about 5 mm of play taken up by 10 N (docs/robot.md): assumed,
// the thesis gives no figure.
constexpr double kCouplingStiffness = 0.0;
constexpr double kCouplingSlip = 5.0;
// Calibrated for the mean successful climb time (docs/robot.md, "Calibration").
constexpr double kCalibratedLead = 0.0020;
}  // namespace

Schema<MotorParams> motor_schema() {
  Schema<MotorParams> s;
  s.shared();
  const MotorParams d;
  s.number("resistance_ohm", &MotorParams::resistance_ohm, d.resistance_ohm, Bounds::above(0),
           "ohm", "armature resistance R (6 V / 0.36 A stall current)");
  s.number("inductance_h", &MotorParams::inductance_h, d.inductance_h, Bounds::above(0), "H",
           "armature inductance L (typical of N20-size motors; not on the datasheet)");
  s.number("torque_constant", &MotorParams::torque_constant, d.torque_constant, Bounds::above(0),
           "N m/A", "torque constant K = back-EMF constant (from 100 rpm no-load at 6 V, 40 mA)");
  s.number("rotor_inertia", &MotorParams::rotor_inertia, d.rotor_inertia, Bounds::above(0),
           "kg m^2", "rotor inertia J (typical of N20-size motors)");
  s.number("viscous_friction", &MotorParams::viscous_friction, d.viscous_friction,
           Bounds::at_least(0), "N m s/rad", "viscous friction b (no-load torque K*40mA)");
  s.number("gear_ratio", &MotorParams::gear_ratio, d.gear_ratio, Bounds::at_least(1), "1",
           "gear ratio N (298:1)");
  s.number("gear_efficiency", &MotorParams::gear_efficiency, d.gear_efficiency,
           Bounds{0, 1, true, false}, "1", "gearbox efficiency (5 spur stages)");
  return s;
}

Schema<BatteryParams> battery_schema() {
  Schema<BatteryParams> s;
  s.shared();
  const BatteryParams d;
  s.number("cells", &BatteryParams::cells, d.cells, Bounds::at_least(1), "1",
           "NiMH cells in series (7.2 V pack)");
  s.number("e0_v", &BatteryParams::e0_v, d.e0_v, Bounds::above(0), "V",
           "E0 per cell (Tremblay 2007, NiMH)");
  s.number("polarization_v", &BatteryParams::polarization_v, d.polarization_v, Bounds::at_least(0),
           "V", "K per cell (Tremblay 2007, NiMH)");
  s.number("capacity_ah", &BatteryParams::capacity_ah, d.capacity_ah, Bounds::above(0), "Ah",
           "maximum capacity Q (350 mAh cells; Q = 7/6.5 of the rating as in Tremblay 2007)");
  s.number("exp_amplitude_v", &BatteryParams::exp_amplitude_v, d.exp_amplitude_v,
           Bounds::at_least(0), "V", "exponential-zone amplitude A per cell");
  s.number("exp_rate_per_ah", &BatteryParams::exp_rate_per_ah, d.exp_rate_per_ah,
           Bounds::at_least(0), "1/Ah", "exponential-zone rate B (2.3077 x 6.5/0.35)");
  s.number("resistance_ohm", &BatteryParams::resistance_ohm, d.resistance_ohm, Bounds::at_least(0),
           "ohm", "internal resistance per cell (4.6 mOhm x 6.5/0.35)");
  return s;
}

Schema<LiftParams> lift_schema() {
  Schema<LiftParams> s;
  const LiftParams d;
  s.integer("stages", &LiftParams::stages, d.stages, 1, 10, "1", "crossed arm pairs");
  s.number("arm_m", &LiftParams::arm_m, d.arm_m, Bounds::above(0), "m", "arm length");
  s.number("theta_min_deg", &LiftParams::theta_min_deg, d.theta_min_deg, Bounds{0, 89, true}, "deg",
           "arm angle at the retracted limit switch");
  s.number("theta_max_deg", &LiftParams::theta_max_deg, d.theta_max_deg, Bounds{0, 89, true}, "deg",
           "arm angle at the extended limit switch");
  s.number("lead_m", &LiftParams::lead_m, kCalibratedLead, Bounds::above(0), "m",
           "threaded-rod lead (advance per turn); calibrated for the climb time");
  s.number("screw_efficiency", &LiftParams::screw_efficiency, d.screw_efficiency,
           Bounds{0, 0.5, true, true}, "1", "thread efficiency (< 0.5: self-locking)");
  return s;
}

Schema<SolverOptions> solver_schema(double rtol, double atol, bool sparse_option) {
  Schema<SolverOptions> s;
  s.shared();
  s.number("relative_tolerance", &SolverOptions::relative_tolerance, rtol, Bounds{0, 1, true}, "1",
           "CVODE relative tolerance");
  s.number("absolute_tolerance", &SolverOptions::absolute_tolerance, atol, Bounds::above(0), "1",
           "CVODE absolute tolerance (every state component, SI units)");
  s.integer("max_steps", &SolverOptions::max_steps, long{100'000}, long{10}, long{100'000'000}, "1",
            "internal steps allowed per advance");
  s.number("max_step_s", &SolverOptions::max_step_s, 0.0, Bounds::at_least(0), "s",
           "largest internal step (0 = unlimited)");
  s.boolean("own_ops", &SolverOptions::own_ops, true,
            "CVODE's state-vector and sparse-Jacobian arithmetic (linear sums, scalings, "
            "weighted norms, the Newton matrix I - gamma J) by the project's own compiled "
            "loops instead of the SUNDIALS library's unoptimised ones: the same operations "
            "in the same order, so identical results (exact); false = the library's");
  if (sparse_option)
    s.boolean("sparse", &SolverOptions::sparse, true,
              "Newton linear solver: true = sparse KLU with the chain's O(N) Jacobian (18 % "
              "less CPU than dense already for 3 robots, same outcomes), false = dense LU");
  return s;
}

Schema<BodyParams> body_schema() {
  Schema<BodyParams> s;
  const BodyParams d;
  s.group("lift_motor", &BodyParams::lift_motor, motor_schema(), "lift gear motor");
  s.group("drive_motor", &BodyParams::drive_motor, motor_schema(), "drive gear motor");
  s.group("lift", &BodyParams::lift, lift_schema(), "scissor lift and threaded rod");
  s.group("battery", &BodyParams::battery, battery_schema(), "NiMH pack");
  s.number("base_mass_kg", &BodyParams::base_mass_kg, d.base_mass_kg, Bounds::above(0), "kg",
           "base tier (battery, drive motors, PCB)");
  s.number("top_mass_kg", &BodyParams::top_mass_kg, d.top_mass_kg, Bounds::above(0), "kg",
           "lift, support and top tiers");
  s.number("wheel_radius_m", &BodyParams::wheel_radius_m, d.wheel_radius_m, Bounds::above(0), "m",
           "drive wheel radius");
  s.number("rolling_coefficient", &BodyParams::rolling_coefficient, d.rolling_coefficient,
           Bounds::at_least(0), "1", "rolling resistance per weight");
  s.number("electronics_current_a", &BodyParams::electronics_current_a, d.electronics_current_a,
           Bounds::at_least(0), "A", "logic, LEDs and radio supply current");
  s.number("hbridge_drop_v", &BodyParams::hbridge_drop_v, d.hbridge_drop_v, Bounds::at_least(0),
           "V", "motor driver voltage drop (L293 class)");
  s.number("brownout_v", &BodyParams::brownout_v, d.brownout_v, Bounds::above(0), "V",
           "bus voltage below which the electronics stop (5 V LDO + dropout)");
  s.number("speed_epsilon", &BodyParams::speed_epsilon, d.speed_epsilon, Bounds::above(0), "rad/s",
           "rotor speed scale of the smoothed friction direction");
  return s;
}

namespace {

Json dist_to_json(const Distribution& d) {
  if (d.kind == "uniform") return Json{{"dist", "uniform"}, {"lo", d.a}, {"hi", d.b}};
  if (d.kind == "normal")
    return Json{{"dist", "normal"}, {"mean", d.a}, {"sd", d.b}, {"lo", d.lo}, {"hi", d.hi}};
  return Json{{"dist", "fixed"}, {"value", d.a}};
}

Distribution dist_from_json(const Json& v, const ConfigSource& src, const std::string& path) {
  if (v.is_number()) return Distribution::fixed(v.get<double>());
  const char* expected =
      "a number or {\"dist\": \"fixed\"|\"uniform\"|\"normal\", value | lo, hi | mean, sd, lo, "
      "hi}";
  if (!v.is_object() || !v.contains("dist") || !v["dist"].is_string()) src.fail(path, expected, &v);
  auto num = [&](const char* key) {
    if (!v.contains(key) || !v[key].is_number())
      src.fail(join_path(path, key), "a number", v.contains(key) ? &v[key] : nullptr);
    return v[key].get<double>();
  };
  const auto kind = v["dist"].get<std::string>();
  Distribution d;
  if (kind == "fixed") {
    d = Distribution::fixed(num("value"));
  } else if (kind == "uniform") {
    d = Distribution::uniform(num("lo"), num("hi"));
  } else if (kind == "normal") {
    d = Distribution::normal(num("mean"), num("sd"), num("lo"), num("hi"));
    if (d.b < 0) src.fail(join_path(path, "sd"), "a number >= 0", &v["sd"]);
  } else {
    src.fail(join_path(path, "dist"), "one of \"fixed\", \"uniform\", \"normal\"", &v["dist"]);
  }
  if (const auto err = d.validate(); !err.empty()) {
    const char* key = kind == "fixed"                      ? "value"
                      : err == "hi >= lo"                  ? "hi"
                      : err.rfind("a finite mean", 0) == 0 ? "mean"
                                                           : "lo";
    src.fail(join_path(path, key), err, &v[key]);
  }
  return d;
}

// A distribution parameter whose every sample must lie in `support` (e.g. a depth of
// discharge in [0, 0.999], a factor on a resistance > 0).
template <class Cfg>
void add_dist(Schema<Cfg>& s, const char* key, Distribution Cfg::*m, Distribution def,
              const char* unit, Bounds support, const char* meaning) {
  const std::string constraint = "fixed | uniform | normal, samples " + support.describe();
  s.custom(
      key, m, def, "distribution", unit, constraint,
      [support](const Json& v, const ConfigSource& src, const std::string& path) {
        const Distribution d = dist_from_json(v, src, path);
        if (!support.contains(d.support_lo()) || !support.contains(d.support_hi()))
          src.fail(path,
                   "a distribution whose samples are all " + support.describe() +
                       " (its range is [" + format_number(d.support_lo()) + ", " +
                       format_number(d.support_hi()) + "])",
                   &v);
        return d;
      },
      dist_to_json, meaning);
}

GaitTable gait_object_from_json(const Json& v, const ConfigSource& src, const std::string& path);

GaitTable gait_from_json(const Json& v, const ConfigSource& src, const std::string& path) {
  if (v.is_string()) {
    const auto name = v.get<std::string>();
    if (name == "table-5.1") return table_5_1();
    if (name == "table-5.1-adapted") return table_5_1_adapted();
    if (name == "table-5.1-printed") return table_5_1_printed();
    if (name.rfind("single-leg-", 0) == 0) {
      const std::string digits = name.substr(11);
      if (!digits.empty() && digits.size() <= 4 &&
          digits.find_first_not_of("0123456789") == std::string::npos) {
        const int n = std::stoi(digits);
        if (n >= 1 && n <= kMaxRobots) return generate_single_leg_gait(n);
      }
    }
    if (name.rfind("wave-", 0) == 0) {
      const std::string digits = name.substr(5);
      if (!digits.empty() && digits.size() <= 4 &&
          digits.find_first_not_of("0123456789") == std::string::npos) {
        const int n = std::stoi(digits);
        if (n >= 1 && n <= kMaxRobots) return generate_travelling_wave_gait(n);
      }
    }
    src.fail(path,
             "\"table-5.1\" (= \"table-5.1-adapted\"), \"table-5.1-printed\", \"single-leg-N\", "
             "\"wave-N\" (1 <= N <= " +
                 std::to_string(kMaxRobots) + ") or a table object",
             &v);
  }
  if (!v.is_object() || !v.contains("states") || !v["states"].is_array())
    src.fail(path, "a table object {\"name\", \"states\": [...]}", &v);
  try {
    return gait_object_from_json(v, src, path);
  } catch (const Json::exception& e) {
    src.fail(path, std::string("a table object with well-typed fields (") + e.what() + ")", &v);
  }
}

GaitTable gait_object_from_json(const Json& v, const ConfigSource& src, const std::string& path) {
  GaitTable t;
  t.name = v.value("name", "custom");
  const auto& states = v["states"];
  for (std::size_t i = 0; i < states.size(); ++i) {
    const std::string sp = path + ".states[" + std::to_string(i) + "]";
    const auto& js = states[i];
    if (!js.is_object() || !js.contains("lifts") || !js["lifts"].is_array())
      src.fail(sp, "an object with \"lifts\": [0|1, ...]", &js);
    GaitState st;
    for (const auto& l : js["lifts"]) {
      if (!l.is_number_integer() || (l.get<std::int64_t>() != 0 && l.get<std::int64_t>() != 1))
        src.fail(sp + ".lifts", "an array of 0 and 1", &js["lifts"]);
      st.lifts.push_back(l.get<std::int64_t>() == 1);
    }
    if (st.lifts.empty() || st.lifts.size() > static_cast<std::size_t>(kMaxRobots))
      src.fail(sp + ".lifts", "1 to " + std::to_string(kMaxRobots) + " lift entries", &js["lifts"]);
    if (i == 0) t.robots = static_cast<int>(st.lifts.size());
    if (js.contains("forward")) {
      const Json& f = js["forward"];
      const bool ok =
          f.is_boolean() ||
          (f.is_number_integer() && (f.get<std::int64_t>() == 0 || f.get<std::int64_t>() == 1));
      if (!ok) src.fail(sp + ".forward", "0, 1, true or false", &f);
      st.forward = f.is_boolean() ? f.get<bool>() : f.get<std::int64_t>() == 1;
    }
    if (js.contains("done") && !js["done"].is_boolean())
      src.fail(sp + ".done", "true or false", &js["done"]);
    st.done = js.value("done", false);
    if (js.contains("transitions")) {
      for (const auto& jt : js["transitions"]) {
        GaitCondition c;
        if (!jt.is_object() || !jt.contains("when") || !jt["when"].is_string() ||
            !parse_condition(jt["when"].get<std::string>(), c) || !jt.contains("next") ||
            !jt["next"].is_number_integer())
          src.fail(sp + ".transitions", "[{\"when\": \"1F(1)\", \"next\": state}, ...]", &jt);
        if (jt["next"].get<std::int64_t>() < 0 ||
            jt["next"].get<std::int64_t>() >= static_cast<std::int64_t>(states.size()))
          src.fail(sp + ".transitions",
                   "a next state index in [0, " + std::to_string(states.size() - 1) + "]",
                   &jt["next"]);
        c.next = static_cast<int>(jt["next"].get<std::int64_t>());
        st.transitions.push_back(c);
      }
    }
    if (js.contains("else_next")) {
      const auto& e = js["else_next"];
      if (!e.is_number_integer() || e.get<std::int64_t>() < -1 ||
          e.get<std::int64_t>() >= static_cast<std::int64_t>(states.size()))
        src.fail(sp + ".else_next",
                 "-1 (none) or a state index in [0, " + std::to_string(states.size() - 1) + "]",
                 &e);
      st.else_next = static_cast<int>(e.get<std::int64_t>());
    }
    if (js.contains("else_after_m")) {
      const auto& e = js["else_after_m"];
      if (!e.is_number() || !(e.get<double>() > 0) || !std::isfinite(e.get<double>()))
        src.fail(sp + ".else_after_m", "a distance > 0 [m]", &e);
      st.else_after_m = e.get<double>();
    }
    t.states.push_back(st);
  }
  const std::string err = validate(t);
  if (!err.empty()) src.fail(path, "a valid gait table (" + err + ")", &v);
  return t;
}

}  // namespace

Json gait_to_json(const GaitTable& t) {
  if (t.name == "table-5.1" || t.name == "table-5.1-adapted" || t.name == "table-5.1-printed" ||
      t.name.rfind("single-leg-", 0) == 0 || t.name.rfind("wave-", 0) == 0)
    return Json(t.name);
  Json states = Json::array();
  for (const auto& st : t.states) {
    Json js;
    Json lifts = Json::array();
    for (bool b : st.lifts) lifts.push_back(b ? 1 : 0);
    js["lifts"] = lifts;
    js["forward"] = st.forward ? 1 : 0;
    Json tr = Json::array();
    for (const auto& c : st.transitions)
      tr.push_back(Json{{"when", format_condition(c)}, {"next", c.next}});
    js["transitions"] = tr;
    if (st.else_next >= 0) {
      js["else_next"] = st.else_next;
      js["else_after_m"] = st.else_after_m;
    }
    if (st.done) js["done"] = true;
    states.push_back(js);
  }
  return Json{{"name", t.name}, {"states", states}};
}

namespace {
// A cross-field failure names the value found as well.
[[noreturn]] void fail_at(const ConfigSource& src, const std::string& path,
                          const std::string& expected, double got) {
  const Json v(got);
  src.fail(path, expected, &v);
}
}  // namespace

void check_lift(const LiftParams& l, const ConfigSource& src, const std::string& base) {
  if (!(l.theta_max_deg > l.theta_min_deg))
    fail_at(src, join_path(base, "theta_max_deg"),
            "an angle above theta_min_deg (" + format_number(l.theta_min_deg) + " deg)",
            l.theta_max_deg);
}

void check_body(const BodyParams& b, const ConfigSource& src, const std::string& base) {
  check_lift(b.lift, src, join_path(base, "lift"));
  const double full_v = NimhBattery(b.battery).open_circuit_v(0);
  if (!(b.brownout_v < full_v))
    fail_at(src, join_path(base, "brownout_v"),
            "a voltage below the full pack's open-circuit voltage (" + format_number(full_v) +
                " V with body.battery)",
            b.brownout_v);
  if (!(b.hbridge_drop_v < full_v))
    fail_at(src, join_path(base, "hbridge_drop_v"),
            "a drop below the full pack's open-circuit voltage (" + format_number(full_v) + " V)",
            b.hbridge_drop_v);
}

void check_climb(const ClimbParams& c, const ConfigSource& src) {
  check_body(c.body, src, "body");
  const auto& e = c.executor;
  if (e.lift_timeout_s > 0 && e.state_timeout_s > 0 && !(e.lift_timeout_s < e.state_timeout_s))
    fail_at(src, "executor.lift_timeout_s",
            "a time below executor.state_timeout_s (" + format_number(e.state_timeout_s) +
                " s), so that a stalled lift is caught by its own watchdog",
            e.lift_timeout_s);
  if (!(e.state_timeout_s <= e.max_time_s))
    fail_at(src, "executor.state_timeout_s",
            "a time at most executor.max_time_s (" + format_number(e.max_time_s) + " s)",
            e.state_timeout_s);
  if (!(e.lift_timeout_s <= e.max_time_s))
    fail_at(src, "executor.lift_timeout_s",
            "a time at most executor.max_time_s (" + format_number(e.max_time_s) + " s)",
            e.lift_timeout_s);
  const auto& f = c.faults;
  const std::pair<const char*, double> hazards[] = {
      {"bumper_snag_per_contact", f.bumper_snag_per_contact},
      {"lift_jam_per_move", f.lift_jam_per_move},
      {"shaft_coupling_per_move", f.shaft_coupling_per_move},
      {"opto_miss_per_limit", f.opto_miss_per_limit},
      {"stair_switch_stuck_per_event", f.stair_switch_stuck_per_event},
      {"coupling_disengage_per_drive", f.coupling_disengage_per_drive}};
  for (const auto& [name, value] : hazards) {
    if (f.scale * value > 1) {
      std::string what = "a scale at which every hazard stays a probability (faults.";
      what += name;
      what += " x scale = " + format_number(f.scale * value) + " > 1)";
      fail_at(src, "faults.scale", what, f.scale);
    }
  }
  if (c.faults.coupling_window_s > e.max_time_s)
    fail_at(src, "faults.coupling_window_s",
            "a time at most executor.max_time_s (" + format_number(e.max_time_s) + " s)",
            c.faults.coupling_window_s);
}

std::string min_sec(double seconds) {
  const long total = std::lround(seconds);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld", total / 60, total % 60);
  return buf;
}

ClimbParams prepared(const ClimbParams& c) {
  ClimbParams p = c;
  p.robots = p.gait.robots;
  return p;
}

VariationParams calibrated_variation() {
  VariationParams v;
  v.initial_dod = Distribution::uniform(0.65, 0.93);
  v.lift_speed_factor = Distribution::normal(1, 0.10, 0.7, 1.3);
  return v;
}

FaultParams calibrated_faults() {
  FaultParams f;
  f.bumper_snag_per_contact = 0.025;
  f.lift_jam_per_move = 0.0085;
  f.shaft_coupling_per_move = 0.0057;
  f.opto_miss_per_limit = 0.0043;
  f.stair_switch_stuck_per_event = 0.0036;
  f.coupling_disengage_per_drive = 0.011;
  return f;
}

Schema<VariationParams> variation_schema() {
  Schema<VariationParams> s;
  const VariationParams d = calibrated_variation();
  add_dist(s, "initial_dod", &VariationParams::initial_dod, d.initial_dod, "1",
           Bounds::between(0, 0.999),
           "depth of discharge of each robot's pack at the start (charge drawn / Q); "
           "calibrated for the power-failure share");
  add_dist(s, "resistance_factor", &VariationParams::resistance_factor, d.resistance_factor, "1",
           Bounds::above(0), "per-robot factor on the motors' armature resistance");
  add_dist(s, "torque_constant_factor", &VariationParams::torque_constant_factor,
           d.torque_constant_factor, "1", Bounds::above(0),
           "per-robot factor on the motors' torque constant");
  add_dist(s, "lift_speed_factor", &VariationParams::lift_speed_factor, d.lift_speed_factor, "1",
           Bounds::above(0),
           "per-robot factor f on the lift motor's no-load speed at the same stall torque (K/f, "
           "R/f), so the lifts run at different speeds (thesis 7.3); sd 0.10 is the usual "
           "+-10 % speed tolerance of small gear motors, assumed, not fitted");
  return s;
}

Schema<FaultParams> fault_schema(const FaultParams& d) {
  Schema<FaultParams> s;
  const Bounds p = Bounds::between(0, 1);
  s.number("scale", &FaultParams::scale, d.scale, Bounds::between(0, 1e6), "1",
           "factor on every hazard below (0 = no injected faults, 1 = as calibrated on table "
           "C.1's three-robot trials); scale x hazard must stay <= 1");
  s.number("bumper_snag_per_contact", &FaultParams::bumper_snag_per_contact,
           d.bumper_snag_per_contact, p, "1",
           "mechanical: probability that a bumper catches on the riser it touches");
  s.number("lift_jam_per_move", &FaultParams::lift_jam_per_move, d.lift_jam_per_move, p, "1",
           "mechanical: probability that a lift move jams part-way");
  s.number("shaft_coupling_per_move", &FaultParams::shaft_coupling_per_move,
           d.shaft_coupling_per_move, p, "1",
           "mechanical: probability that the rod's shaft coupling fails during a lift move");
  s.number("opto_miss_per_limit", &FaultParams::opto_miss_per_limit, d.opto_miss_per_limit, p, "1",
           "sensor: probability that a limit opto does not trigger");
  s.number("stair_switch_stuck_per_event", &FaultParams::stair_switch_stuck_per_event,
           d.stair_switch_stuck_per_event, p, "1",
           "sensor: probability that a bumper/stair switch change is not registered (and the "
           "switch stays stuck)");
  s.number("coupling_disengage_per_drive", &FaultParams::coupling_disengage_per_drive,
           d.coupling_disengage_per_drive, p, "1",
           "sensor: probability that a coupling disengages when the chain starts driving");
  s.number("coupling_window_s", &FaultParams::coupling_window_s, d.coupling_window_s,
           Bounds{0, 1e8, true, false}, "s",
           "a disengaging coupling lets go uniformly within this time");
  return s;
}

Schema<ExecutorParams> executor_schema() {
  Schema<ExecutorParams> s;
  const ExecutorParams d;
  // Every duration becomes a des::Time (int64 ns, about 292 years): 1e8 s keeps far inside.
  const Bounds duration{0, 1e8, true, false};
  s.number("watchdog_margin", &ExecutorParams::watchdog_margin, d.watchdog_margin,
           Bounds::between(1, 1e6), "1",
           "watchdogs derived from the gait: a state's lifts must settle within margin x the "
           "longest nominal move it makes (the slowest lift the variation allows, at the bus "
           "voltage at the move's start), and the state may last margin x (that move + the "
           "nominal drive to the next stair feature)");
  const Bounds fixed_or_derived = Bounds::between(0, 1e8);
  s.number("lift_timeout_s", &ExecutorParams::lift_timeout_s, d.lift_timeout_s, fixed_or_derived,
           "s", "> 0: a fixed lift watchdog instead of the derived one (0 = derived)");
  s.number("state_timeout_s", &ExecutorParams::state_timeout_s, d.state_timeout_s, fixed_or_derived,
           "s", "> 0: a fixed state watchdog instead of the derived one (0 = derived)");
  s.number("max_time_s", &ExecutorParams::max_time_s, d.max_time_s, duration, "s",
           "end of a trial that neither succeeds nor fails");
  return s;
}

Schema<world::StairsParams> stairs_schema() {
  Schema<world::StairsParams> s;
  const world::StairsParams d;
  s.integer("count", &world::StairsParams::count, d.count, 1, 100, "1", "stairs (thesis: 3)");
  s.number("rise_m", &world::StairsParams::rise_m, d.rise_m, Bounds::above(0), "m",
           "riser height (thesis: 20 cm)");
  s.number("tread_m", &world::StairsParams::tread_m, d.tread_m, Bounds::above(0), "m",
           "tread depth (thesis: 20 cm)");
  s.number("first_face_m", &world::StairsParams::first_face_m, d.first_face_m, Bounds::above(0),
           "m", "start distance from the first riser (thesis: 10 cm)");
  return s;
}

template <class Cfg>
Schema<Cfg> climb_schema() {
  Schema<Cfg> s;
  s.shared();
  const ClimbParams d;
  s.template custom<GaitTable>("gait", &ClimbParams::gait, table_5_1(), "gait table", "",
                               "\"table-5.1\" | \"single-leg-N\" | \"wave-N\" | table object",
                               gait_from_json, gait_to_json,
                               "gait control table; its column count sets the number of robots");
  s.number("pitch_m", &ClimbParams::pitch_m, d.pitch_m, Bounds::above(0), "m",
           "front-to-front distance of coupled robots");
  s.number("opposed_motion_load_n", &ClimbParams::opposed_motion_load_n, d.opposed_motion_load_n,
           Bounds::at_least(0), "N",
           "extra lift load while a neighbour's lift moves the other way (thesis 7.3)");
  s.number("coupling_stiffness_n_per_m", &ClimbParams::coupling_stiffness_n_per_m,
           kCouplingStiffness, Bounds::between(0, 1e6), "N/m",
           "spring of the coupling between neighbours whose lifts move in opposite directions: "
           "the lift that gets ahead is loaded by this times the difference (chain_plant.hpp)");
  s.number("coupling_slip_force_n", &ClimbParams::coupling_slip_force_n, kCouplingSlip,
           Bounds::between(0, 1e4), "N",
           "largest fight force: beyond it the coupling slips (assumed; chain_plant.hpp)");
  s.template group<BodyParams>("body", &ClimbParams::body, body_schema(), "robot body constants");
  s.template group<VariationParams>("variation", &ClimbParams::variation, variation_schema(),
                                    "robot-to-robot variation");
  s.template group<FaultParams>("faults", &ClimbParams::faults, fault_schema(calibrated_faults()),
                                "fault hazards");
  s.template group<ExecutorParams>("executor", &ClimbParams::executor, executor_schema(),
                                   "gait executor watchdogs");
  s.template group<SolverOptions>("solver", &ClimbParams::solver, solver_schema(1e-4, 1e-6, true),
                                  "CVODE options");
  s.template group<world::StairsParams>("stairs", &ClimbParams::stairs, stairs_schema(),
                                        "staircase (thesis 7.2)");
  return s;
}

template Schema<ClimbConfig> climb_schema<ClimbConfig>();
template Schema<ClimbTrialsConfig> climb_schema<ClimbTrialsConfig>();
template Schema<ClimbParams> climb_schema<ClimbParams>();

}  // namespace gremlins::sim
