#include "robot/drive_plant.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace gremlins::robot {

DrivePlant::DrivePlant(DriveParams p, des::Engine rng, double q0_ah, double t0)
    : p_(p), battery_(p.battery), rng_(std::move(rng)), t_(t0), q_(q0_ah) {
  resolve();
}

void DrivePlant::advance(double t) {
  const double dt = t - t_;
  q_ += current_ * dt / 3600.0;
  for (int w = 0; w < 2; ++w) revs_[w] += rate_[w] * dt;
  t_ = t;
}

double DrivePlant::draw_slip() {
  if (p_.slip_sd <= 0) return 0;
  std::normal_distribution<double> n(0, p_.slip_sd);
  for (;;) {
    const double s = n(rng_);
    if (std::abs(s) <= p_.slip_limit) return s;
  }
}

void DrivePlant::resolve() {
  const MotorParams& m = p_.motor;
  const double det = m.resistance_ohm * m.viscous_friction + m.torque_constant * m.torque_constant;
  const double load = p_.rolling_coefficient * p_.mass_kg * 9.81 * p_.wheel_radius_m / 2 /
                      (m.gear_ratio * m.gear_efficiency);
  double* w_motor = w_;
  double v_bus = battery_.open_circuit_v(q_);
  for (int it = 0; it < 50; ++it) {
    double total = p_.electronics_current_a + aux_;
    for (int w = 0; w < 2; ++w) {
      const double v = duty_[w] * std::max(0.0, v_bus - p_.hbridge_drop_v);
      if (stalled_ || v == 0) {
        w_motor[w] = 0;
        i_[w] = v / m.resistance_ohm;
      } else {
        const double tau = std::copysign(load, v);
        w_motor[w] = (m.torque_constant * v - m.resistance_ohm * tau) / det;
        i_[w] = (m.viscous_friction * v + m.torque_constant * tau) / det;
        // Too weak to overcome rolling resistance: the wheel stays, the motor stalls.
        if (w_motor[w] * v < 0) {
          w_motor[w] = 0;
          i_[w] = v / m.resistance_ohm;
        }
      }
      total += v > 0 ? i_[w] : (v < 0 ? -i_[w] : 0);  // sign(V) i
    }
    current_ = total;
    const double v_new = battery_.terminal_v(q_, total);
    if (std::abs(v_new - v_bus) < 1e-12) break;
    v_bus = v_new;
  }
  bus_v_ = v_bus;
  double ground[2];
  for (int w = 0; w < 2; ++w) {
    const double wheel = w_motor[w] / m.gear_ratio;  // rad/s
    rate_[w] = std::abs(wheel) / (2 * std::numbers::pi);
    ground[w] = wheel * p_.wheel_radius_m * (1 + slip_[w]);
  }
  motion_ = {(ground[0] + ground[1]) / 2, (ground[1] - ground[0]) / p_.track_m};
}

double DrivePlant::time_constant_s() const {
  const MotorParams& m = p_.motor;
  return m.resistance_ohm * m.rotor_inertia /
         (m.resistance_ohm * m.viscous_friction + m.torque_constant * m.torque_constant);
}

BodyMotion DrivePlant::command(double t, double duty_left, double duty_right) {
  advance(t);
  const double i_old[2] = {i_[0], i_[1]}, w_old[2] = {w_[0], w_[1]};
  duty_[0] = std::clamp(duty_left, -1.0, 1.0);
  duty_[1] = std::clamp(duty_right, -1.0, 1.0);
  for (int w = 0; w < 2; ++w) slip_[w] = duty_[w] != 0 ? draw_slip() : 0;
  stalled_ = false;
  resolve();
  // The transients' extra charge, in closed form (see the header).
  const MotorParams& m = p_.motor;
  const double det = m.resistance_ohm * m.viscous_friction + m.torque_constant * m.torque_constant;
  for (int w = 0; w < 2; ++w) {
    if (duty_[w] == 0) continue;
    const double excess = (m.inductance_h * m.viscous_friction * (i_old[w] - i_[w]) -
                           m.rotor_inertia * m.torque_constant * (w_old[w] - w_[w])) /
                          det;
    q_ += (duty_[w] > 0 ? excess : -excess) / 3600.0;
  }
  return motion_;
}

BodyMotion DrivePlant::set_stalled(double t, bool stalled) {
  advance(t);
  stalled_ = stalled;
  resolve();
  return motion_;
}

void DrivePlant::set_auxiliary_current(double t, double amps) {
  advance(t);
  aux_ = amps;
  resolve();
}

double DrivePlant::charge_drawn_ah(double t) const {
  return q_ + current_ * (t - t_) / 3600.0;
}

double DrivePlant::wheel_revs(int wheel, double t) const {
  return revs_[wheel] + rate_[wheel] * (t - t_);
}

std::int64_t DrivePlant::encoder_count(int wheel, double t) const {
  return static_cast<std::int64_t>(std::floor(wheel_revs(wheel, t) * p_.counts_per_rev));
}

double DrivePlant::time_of_count(int wheel, std::int64_t count, double t) const {
  if (encoder_count(wheel, t) >= count) return t;
  if (rate_[wheel] <= 0) return std::numeric_limits<double>::infinity();
  return t_ + (static_cast<double>(count) / p_.counts_per_rev - revs_[wheel]) / rate_[wheel];
}

double DrivePlant::time_of_bus_voltage(double volts, double t) const {
  auto bus = [&](double q) { return battery_.terminal_v(q, current_); };
  const double q0 = charge_drawn_ah(t);
  if (bus(q0) <= volts) return t;
  const double qmax = 0.999 * p_.battery.capacity_ah;
  if (current_ <= 0 || bus(qmax) > volts) return std::numeric_limits<double>::infinity();
  double lo = q0, hi = qmax;  // the terminal voltage falls with q
  for (int i = 0; i < 100 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (bus(mid) > volts ? lo : hi) = mid;
  }
  return t + (hi - q0) * 3600.0 / current_;
}

}  // namespace gremlins::robot
