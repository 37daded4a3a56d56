#include "robot/body.hpp"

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

}  // namespace gremlins::robot
