#include "robot/chain_plant.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gremlins::robot {

namespace {
constexpr double kG = 9.81;
}

ChainPlant::ChainPlant(std::vector<RobotBody> bodies, const world::Staircase& stairs,
                       double pitch_m, double wheel_radius_m, double rolling_coefficient,
                       double opposed_motion_load_n, double speed_epsilon,
                       double coupling_stiffness_n_per_m, double coupling_slip_force_n)
    : bodies_(std::move(bodies)),
      stairs_(stairs),
      pitch_(pitch_m),
      wheel_radius_(wheel_radius_m),
      opposed_load_(opposed_motion_load_n),
      coupling_stiffness_(coupling_stiffness_n_per_m),
      coupling_slip_(coupling_slip_force_n),
      eps_(speed_epsilon) {
  chain_mass_ = 0;
  for (const auto& b : bodies_) chain_mass_ += b.base_mass_kg + b.top_mass_kg;
  rolling_torque_ = rolling_coefficient * chain_mass_ * kG * wheel_radius_;
  mode_.robots.resize(bodies_.size());
  mode_.fights.resize(bodies_.empty() ? 0 : bodies_.size() - 1);
  // Column by column (ascending rows): see the header for the couplings.
  const std::size_t n = bodies_.size();
  const auto wd = static_cast<std::int64_t>(drive_speed_index());
  const auto xi = static_cast<std::int64_t>(x_index());
  auto col = [&](std::vector<std::int64_t> rows) {
    for (auto r : rows) pattern_.rows.push_back(r);
    pattern_.col_start.push_back(static_cast<std::int64_t>(pattern_.rows.size()));
  };
  pattern_.col_start.push_back(0);
  for (std::size_t k = 0; k < n; ++k) {
    auto a = [&](Field f) { return static_cast<std::int64_t>(at(k, f)); };
    col({a(Field::lift_current), a(Field::lift_speed), a(Field::drive_current),
         a(Field::charge_drawn)});  // lift current: back-EMF, torque, bus sag, charge
    col({a(Field::lift_current), a(Field::lift_speed),
         a(Field::nut_travel)});  // lift speed: back-EMF, friction, nut speed
    // nut travel: own and neighbours' load torque (coupling fight), and the diagonal
    std::vector<std::int64_t> u_rows;
    if (k > 0) u_rows.push_back(static_cast<std::int64_t>(at(k - 1, Field::lift_speed)));
    u_rows.push_back(a(Field::lift_speed));
    u_rows.push_back(a(Field::nut_travel));
    if (k + 1 < n) u_rows.push_back(static_cast<std::int64_t>(at(k + 1, Field::lift_speed)));
    col(u_rows);
    col({a(Field::lift_current), a(Field::drive_current), a(Field::charge_drawn),
         wd});  // drive current: bus sag, charge, drive torque
    col({a(Field::lift_current), a(Field::drive_current),
         a(Field::charge_drawn)});  // charge drawn: open-circuit voltage
  }
  std::vector<std::int64_t> wd_rows;
  for (std::size_t k = 0; k < n; ++k)
    wd_rows.push_back(static_cast<std::int64_t>(at(k, Field::drive_current)));
  wd_rows.push_back(wd);
  wd_rows.push_back(xi);
  col(wd_rows);  // drive speed: every back-EMF, friction, odometry
  col({xi});     // position: nothing depends on it (the diagonal)
  y_work_.resize(size());
  f_work_.resize(size());
}

OdeSystem::SparsePattern ChainPlant::sparse_pattern() const {
  return pattern_;
}

void ChainPlant::sparse_jacobian(double t, std::span<const double> y, std::span<const double> fy,
                                 std::span<double> values) {
  const std::size_t n = bodies_.size();
  // Typical magnitudes of the fields, so that the difference step is relative to them.
  constexpr double scale[kPerRobot] = {0.1, 100.0, 0.01, 0.1, 0.01};
  const double h_rel = 1.5e-8;  // about sqrt(machine epsilon)
  std::copy(y.begin(), y.end(), y_work_.begin());
  auto column_values = [&](std::size_t c, double h) {
    for (auto i = pattern_.col_start[c]; i < pattern_.col_start[c + 1]; ++i) {
      const auto r = static_cast<std::size_t>(pattern_.rows[static_cast<std::size_t>(i)]);
      values[static_cast<std::size_t>(i)] = (f_work_[r] - fy[r]) / h;
    }
  };
  std::vector<double> h(n);
  for (std::size_t f = 0; f < kPerRobot; ++f) {
    const auto field = static_cast<Field>(f);
    // The nut travel reaches the neighbours' rows: robots k, k + 3, ... at once.
    const std::size_t stride = field == Field::nut_travel ? 3 : 1;
    for (std::size_t first = 0; first < stride && first < n; ++first) {
      for (std::size_t k = first; k < n; k += stride) {
        const std::size_t j = at(k, field);
        h[k] = h_rel * std::max(std::abs(y[j]), scale[f]);
        y_work_[j] = y[j] + h[k];
      }
      derivatives(t, y_work_, f_work_);
      for (std::size_t k = first; k < n; k += stride) {
        const std::size_t j = at(k, field);
        column_values(j, h[k]);
        y_work_[j] = y[j];
      }
    }
  }
  // The drive-current group perturbed every robot at once, which the drive speed's row
  // mixes: fill that entry (the last of each drive-current column) in closed form.
  const bool blocked = mode_.blocked();
  const auto& dm0 = bodies_[0].drive_motor;
  double j_total = chain_mass_ * wheel_radius_ * wheel_radius_ / (dm0.gear_ratio * dm0.gear_ratio);
  for (const auto& b : bodies_) j_total += b.drive_motor.rotor_inertia;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t c = at(k, Field::drive_current);
    const auto last = static_cast<std::size_t>(pattern_.col_start[c + 1] - 1);
    values[last] =
        (blocked || !mode_.forward) ? 0.0 : bodies_[k].drive_motor.torque_constant / j_total;
  }
  // Drive speed, then position, one column each.
  const std::size_t jw = drive_speed_index();
  const double hw = h_rel * std::max(std::abs(y[jw]), 100.0);
  y_work_[jw] = y[jw] + hw;
  derivatives(t, y_work_, f_work_);
  column_values(jw, hw);
  y_work_[jw] = y[jw];
  const std::size_t jx = x_index();
  values[static_cast<std::size_t>(pattern_.col_start[jx])] = 0.0;
}

double ChainPlant::front_x(std::span<const double> y, std::size_t k) const {
  return y[x_index()] - static_cast<double>(k) * pitch_;
}

double ChainPlant::base_z(std::span<const double> y, std::size_t k) const {
  const auto& m = mode_.robots[k];
  const double e = bodies_[k].lift.extension(y[at(k, Field::nut_travel)]);
  return stairs_.level_z(m.level) + std::max(0.0, e - m.offset);
}

double ChainPlant::battery_current(std::span<const double> y, std::size_t k) const {
  const auto& m = mode_.robots[k];
  double i = bodies_[k].electronics_current_a;
  if (m.lift_cmd != 0) i += m.lift_cmd * y[at(k, Field::lift_current)];
  if (mode_.forward) i += y[at(k, Field::drive_current)];
  return i;
}

double ChainPlant::bus_v(std::span<const double> y, std::size_t k) const {
  return bodies_[k].battery.terminal_v(y[at(k, Field::charge_drawn)], battery_current(y, k));
}

void ChainPlant::refresh(std::span<const double> y) {
  mode_.grounded = 0;
  mode_.suspended_kg = 0;
  for (std::size_t j = 0; j < bodies_.size(); ++j) {
    if (mode_.robots[j].grounded) {
      ++mode_.grounded;
    } else {
      mode_.suspended_kg += bodies_[j].base_mass_kg + bodies_[j].top_mass_kg;
    }
  }
  for (std::size_t c = 0; c < mode_.fights.size(); ++c) {
    const auto& f = mode_.robots[c];
    const auto& b = mode_.robots[c + 1];
    const bool opposed = f.lift_cmd != 0 && b.lift_cmd == -f.lift_cmd;
    auto& fight = mode_.fights[c];
    if (opposed && !fight.active) {
      fight.active = true;
      fight.e0_front = bodies_[c].lift.extension(y[at(c, Field::nut_travel)]);
      fight.e0_back = bodies_[c + 1].lift.extension(y[at(c + 1, Field::nut_travel)]);
    } else if (!opposed) {
      fight.active = false;
    }
  }
}

double ChainPlant::lift_load_n(std::span<const double> y, std::size_t k) const {
  const auto& m = mode_.robots[k];
  double w = 0;
  if (!m.grounded) {
    w = bodies_[k].base_mass_kg * kG;
  } else {
    // A grounded robot's lift carries its own top and a share of the suspended robots.
    w = (bodies_[k].top_mass_kg + mode_.suspended_kg / std::max(1, mode_.grounded)) * kG;
  }
  // Coupling fights with the front (c = k - 1) and rear (c = k) neighbours.
  for (std::size_t c = k > 0 ? k - 1 : 0; c <= k && c < mode_.fights.size(); ++c) {
    const auto& fight = mode_.fights[c];
    if (!fight.active) continue;
    w += opposed_load_;
    const double pf = mode_.robots[c].lift_cmd *
                      (bodies_[c].lift.extension(y[at(c, Field::nut_travel)]) - fight.e0_front);
    const double pb =
        mode_.robots[c + 1].lift_cmd *
        (bodies_[c + 1].lift.extension(y[at(c + 1, Field::nut_travel)]) - fight.e0_back);
    const double ahead = c == k ? pf - pb : pb - pf;  // how far robot k is ahead
    // The spring force grows with the difference until the coupling slips.
    if (ahead > 0) w += std::min(coupling_stiffness_ * ahead, coupling_slip_);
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
    const double il = y[at(k, Field::lift_current)], wl = y[at(k, Field::lift_speed)],
                 u = y[at(k, Field::nut_travel)];
    if (m.lift_cmd == 0) {
      dydt[at(k, Field::lift_current)] = dydt[at(k, Field::lift_speed)] =
          dydt[at(k, Field::nut_travel)] = 0;
    } else {
      const auto& lm = b.lift_motor;
      const double w_rod = wl / lm.gear_ratio;
      const double tau = b.lift.load_torque(u, lift_load_n(y, k), w_rod, eps_ / lm.gear_ratio);
      const auto d = motor_derivatives(lm, m.lift_cmd * v_motor, tau, il, wl);
      dydt[at(k, Field::lift_current)] = d[0];
      if (m.lift_frozen) {
        dydt[at(k, Field::lift_speed)] = 0;
        dydt[at(k, Field::nut_travel)] = 0;
      } else {
        dydt[at(k, Field::lift_speed)] = d[1];
        dydt[at(k, Field::nut_travel)] = b.lift.nut_speed(w_rod);
      }
    }
    const auto& dm = b.drive_motor;
    if (mode_.forward) {
      dydt[at(k, Field::drive_current)] =
          (v_motor - dm.resistance_ohm * y[at(k, Field::drive_current)] - dm.torque_constant * wd) /
          dm.inductance_h;
      drive_torque += dm.torque_constant * y[at(k, Field::drive_current)];
    } else {
      dydt[at(k, Field::drive_current)] = 0;
    }
    drive_inertia += dm.rotor_inertia;
    drive_friction += dm.viscous_friction;
    dydt[at(k, Field::charge_drawn)] = battery_current(y, k) / 3600.0;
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
    const double u = y[at(k, Field::nut_travel)];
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
