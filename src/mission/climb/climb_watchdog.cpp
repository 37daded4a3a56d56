#include "mission/climb/climb_watchdog.hpp"

#include <algorithm>
#include <cmath>

#include "robot/body.hpp"

namespace gremlins::mission::climb_detail {

namespace {

using robot::ChainPlant;
using Field = ChainPlant::Field;

struct Bound {
  const ChainPlant& plant;
  std::span<const double> y;
  const ClimbParams& p;
  const std::vector<robot::MotorParams>& slowest;

  // The fights of robot k with its front (c = k - 1) and rear (c = k) neighbours.
  template <class Fn>
  void each_fight(std::size_t k, Fn fn) const {
    const auto& fights = plant.mode().fights;
    for (std::size_t c = k > 0 ? k - 1 : 0; c <= k && c < fights.size(); ++c)
      if (fights[c].active) fn(c);
  }

  // Robot k's move under the weight its lift carries in the present mode, the fights
  // included (with the coupling's slip force if the fight is on), or without them (free).
  double move_s(std::size_t k, bool free, bool full_pack) const {
    const int dir = plant.mode().robots[k].lift_cmd;
    if (dir == 0) return 0;
    double w = plant.lift_load_n(y, k);
    each_fight(k, [&](std::size_t) {
      w += free ? -p.opposed_motion_load_n
                : (p.coupling_stiffness_n_per_m > 0 ? p.coupling_slip_force_n : 0.0);
    });
    const auto& b = plant.body(k);
    const double q = full_pack ? 0.0 : y[ChainPlant::at(k, Field::charge_drawn)];
    const double v0 =
        std::max(0.0, b.battery.terminal_v(q, b.electronics_current_a) - b.hbridge_drop_v);
    double i = b.electronics_current_a, lift_stall = 0;
    for (const auto& m : slowest) lift_stall = std::max(lift_stall, v0 / m.resistance_ohm);
    i += lift_stall;
    if (plant.mode().forward) i += v0 / p.body.drive_motor.resistance_ohm;
    const double v = std::max(0.0, b.battery.terminal_v(q, i) - b.hbridge_drop_v);
    const double u = y[ChainPlant::at(k, Field::nut_travel)];
    double t = 0;
    for (const auto& m : slowest) t = std::max(t, robot::lift_move_time_s(b.lift, m, u, dir, w, v));
    return t;
  }

  double opposed_s(std::size_t k, bool full_pack) const {
    bool opposed = false;
    double neighbours = 0;
    each_fight(k, [&](std::size_t c) {
      opposed = true;
      neighbours = std::max(neighbours, move_s(c == k ? k + 1 : c, false, full_pack));
    });
    const double against = move_s(k, false, full_pack);
    if (!opposed) return against;
    return std::min(against, neighbours + move_s(k, true, full_pack));
  }
};

}  // namespace

double nominal_lift_move_s(ChainPlant& plant, std::span<const double> y, const ClimbParams& p,
                           const std::vector<robot::MotorParams>& slowest, std::size_t k) {
  const int dir = plant.mode().robots[k].lift_cmd;
  if (dir == 0) return 0;
  plant.refresh(y);  // the new mode's load shares and fights
  const Bound bound{plant, y, p, slowest};
  double t = bound.opposed_s(k, false);
  if (std::isfinite(t)) return t;
  t = bound.opposed_s(k, true);
  if (std::isfinite(t)) return t;
  // No healthy lift could make this move (a load beyond the design): the lift's move with
  // nothing on it, at a full pack.
  const auto& b = plant.body(k);
  const double v = b.battery.terminal_v(0.0, b.electronics_current_a) - b.hbridge_drop_v;
  double worst = 0;
  for (const auto& m : slowest)
    worst = std::max(worst, robot::lift_move_time_s(
                                b.lift, m, y[ChainPlant::at(k, Field::nut_travel)], dir, 0.0, v));
  return worst;
}

double nominal_drive_s(const ChainPlant& plant, std::span<const double> y, const ClimbParams& p,
                       double extra_m) {
  const auto& b = p.body;
  const auto& dm = b.drive_motor;
  double v = plant.bus_v(y, 0);
  for (std::size_t k = 1; k < plant.robots(); ++k) v = std::min(v, plant.bus_v(y, k));
  const double tau = b.rolling_coefficient * (b.base_mass_kg + b.top_mass_kg) * 9.81 *
                     b.wheel_radius_m / (dm.gear_ratio * dm.gear_efficiency);
  double w = robot::steady_speed(dm, std::max(0.0, v - b.hbridge_drop_v), tau);
  if (!(w > 0))
    w = robot::steady_speed(
        dm, robot::NimhBattery(b.battery).terminal_v(0.0, 0.0) - b.hbridge_drop_v, tau);
  if (!(w > 0)) return 0;
  const double d = std::max(p.stairs.first_face_m, p.stairs.tread_m) + extra_m;
  return d / (w / dm.gear_ratio * b.wheel_radius_m);
}

}  // namespace gremlins::mission::climb_detail
