#include "robot/nimh_battery.hpp"

#include <algorithm>
#include <cmath>

namespace gremlins::robot {

double NimhBattery::open_circuit_v(double q) const {
  const double qq = std::min(q, 0.999 * p_.capacity_ah);
  const double e = p_.e0_v - p_.polarization_v * p_.capacity_ah / (p_.capacity_ah - qq) +
                   p_.exp_amplitude_v * std::exp(-p_.exp_rate_per_ah * qq);
  return p_.cells * e;
}

double NimhBattery::terminal_v(double q, double current_a) const {
  return open_circuit_v(q) - pack_resistance_ohm() * current_a;
}

double NimhBattery::constant_current_v(double q0, double current_a, double t_s) const {
  // Written out from the model equations, independently of open_circuit_v/terminal_v, so
  // that it checks them: at constant i the charge drawn is q(t) = q0 + i t / 3600, and
  // V(t) = cells (E0 - K Q / (Q - q(t)) + A exp(-B q0) exp(-B i t / 3600) - R i).
  const double Q = p_.capacity_ah;
  const double q = std::min(q0 + current_a * t_s / 3600.0, 0.999 * Q);
  return p_.cells *
         (p_.e0_v - p_.polarization_v * Q / (Q - q) +
          p_.exp_amplitude_v * std::exp(-p_.exp_rate_per_ah * q) - p_.resistance_ohm * current_a);
}

}  // namespace gremlins::robot
