#include "robot/dc_motor.hpp"

#include <cmath>
#include <complex>

namespace gremlins::robot {

std::array<double, 2> motor_derivatives(const MotorParams& m, double v, double tau_out, double i,
                                        double w) {
  const double tau_rotor = tau_out / (m.gear_ratio * m.gear_efficiency);
  return {(v - m.resistance_ohm * i - m.torque_constant * w) / m.inductance_h,
          (m.torque_constant * i - m.viscous_friction * w - tau_rotor) / m.rotor_inertia};
}

double steady_speed(const MotorParams& m, double v, double tau_rotor) {
  return (m.torque_constant * v - m.resistance_ohm * tau_rotor) /
         (m.resistance_ohm * m.viscous_friction + m.torque_constant * m.torque_constant);
}

MotorStepResponse::MotorStepResponse(const MotorParams& m, double v, double tau_out, double i0,
                                     double w0) {
  const double L = m.inductance_h, R = m.resistance_ohm, K = m.torque_constant;
  const double J = m.rotor_inertia, b = m.viscous_friction;
  const double tau_rotor = tau_out / (m.gear_ratio * m.gear_efficiency);
  a_[0][0] = -R / L;
  a_[0][1] = -K / L;
  a_[1][0] = K / J;
  a_[1][1] = -b / J;
  // Steady state: R i + K w = v, K i - b w = tau_rotor.
  const double det = R * b + K * K;
  ss_ = {(v * b + K * tau_rotor) / det, (K * v - R * tau_rotor) / det};
  d0_ = {i0 - ss_[0], w0 - ss_[1]};
}

std::array<double, 2> MotorStepResponse::at(double t) const {
  using C = std::complex<double>;
  const double tr = a_[0][0] + a_[1][1];
  const double det = a_[0][0] * a_[1][1] - a_[0][1] * a_[1][0];
  const C disc = std::sqrt(C(tr * tr - 4 * det));
  const C l1 = (tr + disc) / 2.0, l2 = (tr - disc) / 2.0;
  double e[2][2];
  if (std::abs(l1 - l2) > 1e-9 * std::abs(l1)) {
    // Sylvester: exp(At) = (e^{l1 t}(A - l2 I) - e^{l2 t}(A - l1 I)) / (l1 - l2).
    const C e1 = std::exp(l1 * t), e2 = std::exp(l2 * t);
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) {
        const double id = r == c ? 1.0 : 0.0;
        e[r][c] = ((e1 * (a_[r][c] - l2 * id) - e2 * (a_[r][c] - l1 * id)) / (l1 - l2)).real();
      }
  } else {
    const double l = l1.real(), el = std::exp(l * t);
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) {
        const double id = r == c ? 1.0 : 0.0;
        e[r][c] = el * (id + (a_[r][c] - l * id) * t);
      }
  }
  return {ss_[0] + e[0][0] * d0_[0] + e[0][1] * d0_[1],
          ss_[1] + e[1][0] * d0_[0] + e[1][1] * d0_[1]};
}

}  // namespace gremlins::robot
