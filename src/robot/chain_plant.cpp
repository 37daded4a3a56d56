#include "robot/chain_plant.hpp"

#include <algorithm>
#include <cmath>

namespace gremlins::robot {

namespace {
constexpr double kG = 9.81;
}

ChainPlant::ChainPlant(std::vector<RobotBody> bodies, const world::Staircase& stairs,
                       double pitch_m, double wheel_radius_m, double rolling_coefficient,
                       double opposed_motion_load_n, double speed_epsilon)
    : bodies_(std::move(bodies)),
      stairs_(stairs),
      pitch_(pitch_m),
      wheel_radius_(wheel_radius_m),
      opposed_load_(opposed_motion_load_n),
      eps_(speed_epsilon) {
  chain_mass_ = 0;
  for (const auto& b : bodies_) chain_mass_ += b.base_mass_kg + b.top_mass_kg;
  rolling_torque_ = rolling_coefficient * chain_mass_ * kG * wheel_radius_;
  mode_.robots.resize(bodies_.size());
}

double ChainPlant::front_x(std::span<const double> y, std::size_t k) const {
  return y[x_index()] - static_cast<double>(k) * pitch_;
}

double ChainPlant::base_z(std::span<const double> y, std::size_t k) const {
  const auto& m = mode_.robots[k];
  const double e = bodies_[k].lift.extension(y[at(k, 2)]);
  return stairs_.level_z(m.level) + std::max(0.0, e - m.offset);
}

double ChainPlant::battery_current(std::span<const double> y, std::size_t k) const {
  const auto& m = mode_.robots[k];
  double i = bodies_[k].electronics_current_a;
  if (m.lift_cmd != 0) i += m.lift_cmd * y[at(k, 0)];
  if (mode_.forward) i += y[at(k, 3)];
  return i;
}

double ChainPlant::bus_v(std::span<const double> y, std::size_t k) const {
  return bodies_[k].battery.terminal_v(y[at(k, 4)], battery_current(y, k));
}

double ChainPlant::lift_load_n(std::size_t k) const {
  const auto& m = mode_.robots[k];
  double w = 0;
  if (!m.grounded) {
    w = bodies_[k].base_mass_kg * kG;
  } else {
    // A grounded robot's lift carries its own top and a share of the suspended robots.
    double suspended = 0;
    int grounded = 0;
    for (std::size_t j = 0; j < bodies_.size(); ++j) {
      if (mode_.robots[j].grounded) {
        ++grounded;
      } else {
        suspended += bodies_[j].base_mass_kg + bodies_[j].top_mass_kg;
      }
    }
    w = (bodies_[k].top_mass_kg + suspended / std::max(1, grounded)) * kG;
  }
  for (std::size_t j = 0; j < bodies_.size(); ++j) {
    if (j + 1 == k || j == k + 1) {
      if (mode_.robots[j].lift_cmd != 0 && mode_.robots[j].lift_cmd == -m.lift_cmd)
        w += opposed_load_;
    }
  }
  return w;
}

void ChainPlant::derivatives(double, std::span<const double> y, std::span<double> dydt) {
  const std::size_t n = bodies_.size();
  double drive_torque = 0;
  double drive_inertia = 0;
  double drive_friction = 0;
  const double wd = y[drive_speed_index()];
  for (std::size_t k = 0; k < n; ++k) {
    const auto& b = bodies_[k];
    const auto& m = mode_.robots[k];
    const double v_motor = std::max(0.0, bus_v(y, k) - b.hbridge_drop_v);
    const double il = y[at(k, 0)], wl = y[at(k, 1)], u = y[at(k, 2)];
    if (m.lift_cmd == 0) {
      dydt[at(k, 0)] = dydt[at(k, 1)] = dydt[at(k, 2)] = 0;
    } else {
      const auto& lm = b.lift_motor;
      const double w_rod = wl / lm.gear_ratio;
      const double tau = b.lift.load_torque(u, lift_load_n(k), w_rod, eps_ / lm.gear_ratio);
      const auto d = motor_derivatives(lm, m.lift_cmd * v_motor, tau, il, wl);
      dydt[at(k, 0)] = d[0];
      if (m.lift_frozen) {
        dydt[at(k, 1)] = 0;
        dydt[at(k, 2)] = 0;
      } else {
        dydt[at(k, 1)] = d[1];
        dydt[at(k, 2)] = b.lift.nut_speed(w_rod);
      }
    }
    const auto& dm = b.drive_motor;
    if (mode_.forward) {
      dydt[at(k, 3)] =
          (v_motor - dm.resistance_ohm * y[at(k, 3)] - dm.torque_constant * wd) / dm.inductance_h;
      drive_torque += dm.torque_constant * y[at(k, 3)];
    } else {
      dydt[at(k, 3)] = 0;
    }
    drive_inertia += dm.rotor_inertia;
    drive_friction += dm.viscous_friction;
    dydt[at(k, 4)] = battery_current(y, k) / 3600.0;
  }
  const auto& dm0 = bodies_[0].drive_motor;
  const double ratio = dm0.gear_ratio;
  if (mode_.blocked()) {
    dydt[drive_speed_index()] = 0;
    dydt[x_index()] = 0;
  } else {
    const double j_total =
        drive_inertia + chain_mass_ * wheel_radius_ * wheel_radius_ / (ratio * ratio);
    const double roll = rolling_torque_ / (ratio * dm0.gear_efficiency) * std::tanh(wd / eps_);
    dydt[drive_speed_index()] = (drive_torque - drive_friction * wd - roll) / j_total;
    dydt[x_index()] = wd / ratio * wheel_radius_;
  }
}

void ChainPlant::roots(double, std::span<const double> y, std::span<double> g) {
  const std::size_t n = bodies_.size();
  const bool blocked = mode_.blocked();
  for (std::size_t k = 0; k < n; ++k) {
    const auto& b = bodies_[k];
    const auto& m = mode_.robots[k];
    double* r = &g[kRootsPerRobot * k];
    const double u = y[at(k, 2)];
    const double e = b.lift.extension(u);
    r[limit] = m.lift_cmd > 0 ? u - b.lift.travel() : (m.lift_cmd < 0 ? u : 1.0);
    r[touchdown] = (m.lift_cmd < 0 && !m.grounded)
                       ? stairs_.level_z(m.level) + (e - m.offset) - stairs_.level_z(m.front_level)
                       : 1.0;
    const int next = m.front_level + 1;
    r[clearance] = (m.contact && !m.snagged) ? base_z(y, k) - stairs_.level_z(next) : -1.0;
    r[face] = (!blocked && mode_.forward && !m.contact && next <= stairs_.count())
                  ? front_x(y, k) - stairs_.face_x(next)
                  : -1.0;
    r[brownout] = bus_v(y, k) - b.brownout_v;
    r[jam] = (m.jam_u >= 0 && m.lift_cmd != 0) ? (u - m.jam_u) * m.lift_cmd : -1.0;
  }
  g[kRootsPerRobot * n] = mode_.else_x >= 0 ? y[x_index()] - mode_.else_x : -1.0;
}

}  // namespace gremlins::robot
