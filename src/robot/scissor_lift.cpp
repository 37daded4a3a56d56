#include "robot/scissor_lift.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gremlins::robot {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

ScissorLift::ScissorLift(LiftParams p)
    : p_(p),
      s0_(p.arm_m * std::cos(p.theta_min_deg * kDeg)),
      travel_(s0_ - p.arm_m * std::cos(p.theta_max_deg * kDeg)),
      sin_min_(std::sin(theta(0))) {}

double ScissorLift::theta(double u) const {
  const double c = std::clamp((s0_ - u) / p_.arm_m, -1.0, 1.0);
  return std::acos(c);
}

double ScissorLift::extension(double u) const {
  return p_.stages * p_.arm_m * (std::sin(theta(u)) - sin_min_);
}

double ScissorLift::mechanical_advantage(double u) const {
  return p_.stages / std::tan(theta(u));
}

double ScissorLift::gravity_torque(double u, double w_n) const {
  return w_n * mechanical_advantage(u) * p_.lead_m / (2 * std::numbers::pi);
}

double ScissorLift::load_torque(double u, double w_n, double w_rod, double w_eps) const {
  const double tg = gravity_torque(u, w_n);
  return tg + tg * (1.0 / p_.screw_efficiency - 1.0) * std::tanh(w_rod / w_eps);
}

double ScissorLift::nut_speed(double w_rod) const {
  return p_.lead_m / (2 * std::numbers::pi) * w_rod;
}

}  // namespace gremlins::robot
