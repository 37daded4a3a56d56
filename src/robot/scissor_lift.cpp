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
      sin_min_(sine(0)) {}

// cos(theta) = s / arm_m; theta is in [0, pi], so sin(theta) = sqrt(1 - cos^2) >= 0. The
// plant evaluates these at every right-hand side and root evaluation: a square root
// instead of acos and sin (or tan) is the same function at a fraction of the cost.
double ScissorLift::cosine(double u) const {
  return std::clamp((s0_ - u) / p_.arm_m, -1.0, 1.0);
}

double ScissorLift::sine(double u) const {
  const double c = cosine(u);
  return std::sqrt(std::max(0.0, 1.0 - c * c));
}

double ScissorLift::theta(double u) const {
  return std::acos(cosine(u));
}

double ScissorLift::extension(double u) const {
  return p_.stages * p_.arm_m * (sine(u) - sin_min_);
}

double ScissorLift::mechanical_advantage(double u) const {
  return p_.stages * cosine(u) / sine(u);
}

double ScissorLift::gravity_torque(double u, double w_n) const {
  return w_n * mechanical_advantage(u) * p_.lead_m / (2 * std::numbers::pi);
}

double ScissorLift::load_torque(double u, double w_n, double w_rod, double w_eps) const {
  const double tg = gravity_torque(u, w_n);
  return tg + tg * (1.0 / p_.screw_efficiency - 1.0) * std::tanh(w_rod / w_eps);
}

double ScissorLift::static_torque(double u, double w_n, int direction) const {
  const double tau_g = gravity_torque(u, w_n);
  const double eta = p_.screw_efficiency;
  return direction > 0 ? tau_g / eta : tau_g * (1.0 / eta - 2.0);
}

double ScissorLift::nut_speed(double w_rod) const {
  return p_.lead_m / (2 * std::numbers::pi) * w_rod;
}

}  // namespace gremlins::robot
