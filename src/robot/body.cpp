#include "robot/body.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gremlins::robot {

std::vector<RobotBody> make_bodies(int robots, const BodyParams& body,
                                   const VariationParams& variation, bool randomize,
                                   std::span<const double> start_dod,
                                   const des::RandomStreams& streams, const std::string& prefix,
                                   std::vector<double>& dod) {
  std::vector<RobotBody> out;
  for (int k = 0; k < robots; ++k) {
    auto rng = streams.stream(prefix + "robot/" + std::to_string(k + 1) + "/variation");
    const auto& v = variation;
    auto draw = [&](const Distribution& d) { return randomize ? d.sample(rng) : d.mean(); };
    dod.push_back(draw(v.initial_dod));
    if (static_cast<std::size_t>(k) < start_dod.size()) dod.back() = start_dod[k];
    MotorParams lm = body.lift_motor, dm = body.drive_motor;
    lm.resistance_ohm *= draw(v.resistance_factor);
    lm.torque_constant *= draw(v.torque_constant_factor);
    dm.resistance_ohm *= draw(v.resistance_factor);
    dm.torque_constant *= draw(v.torque_constant_factor);
    // Drawn last, so that the earlier draws are those of a chain without this spread. A
    // winding variant: K / f and R / f scale the no-load speed by f at the same stall
    // torque (K V / R).
    const double f = draw(v.lift_speed_factor);
    lm.torque_constant /= f;
    lm.resistance_ohm /= f;
    out.push_back(RobotBody{lm, dm, ScissorLift(body.lift), NimhBattery(body.battery),
                            body.base_mass_kg, body.top_mass_kg, body.electronics_current_a,
                            body.hbridge_drop_v, body.brownout_v});
  }
  return out;
}

double lift_move_time_s(const ScissorLift& lift, const MotorParams& m, double u_from, int direction,
                        double w_n, double v_motor) {
  const double u_to = direction > 0 ? lift.travel() : 0.0;
  const double span = std::abs(u_to - u_from);
  constexpr int kSteps = 64;
  double t = 0;
  for (int i = 0; i < kSteps; ++i) {
    const double u = u_from + (u_to - u_from) * (i + 0.5) / kSteps;
    const double rod = lift.static_torque(u, w_n, direction);
    const double w = steady_speed(m, v_motor, rod / (m.gear_ratio * m.gear_efficiency));
    if (!(w > 0)) return std::numeric_limits<double>::infinity();
    t += span / kSteps / lift.nut_speed(w / m.gear_ratio);
  }
  return t;
}

std::vector<MotorParams> slowest_lift_motors(const MotorParams& nominal, const VariationParams& v) {
  const double f = v.lift_speed_factor.support_lo();
  std::vector<MotorParams> out;
  for (const double r : {v.resistance_factor.support_lo(), v.resistance_factor.support_hi()}) {
    for (const double k :
         {v.torque_constant_factor.support_lo(), v.torque_constant_factor.support_hi()}) {
      MotorParams m = nominal;
      m.resistance_ohm *= r / f;
      m.torque_constant *= k / f;
      out.push_back(m);
    }
  }
  return out;
}

}  // namespace gremlins::robot
