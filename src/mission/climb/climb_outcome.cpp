#include "mission/climb/climb_outcome.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

namespace gremlins::mission::climb_detail {

namespace {

using robot::ChainPlant;
using Field = ChainPlant::Field;
using Stop = behavior::GaitExecutor::Stop;

const ChainPlant::RobotMode& rm(const StoppedChain& c, std::size_t k) {
  return c.plant.mode().robots[k];
}

// Static torque [N m, rotor side] the lift motor of robot k must deliver to move its
// lift in the commanded direction at the present load (<= 0: gravity alone suffices).
double lift_torque_needed(const StoppedChain& c, std::size_t k) {
  const auto& b = c.plant.body(k);
  const auto& lm = b.lift_motor;
  const double rod = b.lift.static_torque(c.y[ChainPlant::at(k, Field::nut_travel)],
                                          c.plant.lift_load_n(c.y, k), rm(c, k).lift_cmd);
  return rod / (lm.gear_ratio * lm.gear_efficiency);
}

// Time [s] a whole move of robot k's lift in its commanded direction takes at motor
// voltage v, at the motor's steady speed under the present load.
double move_time_s(const StoppedChain& c, std::size_t k, double v) {
  const auto& b = c.plant.body(k);
  const int dir = rm(c, k).lift_cmd;
  return robot::lift_move_time_s(b.lift, b.lift_motor, dir > 0 ? 0.0 : b.lift.travel(), dir,
                                 c.plant.lift_load_n(c.y, k), v);
}

// A state's lifts did not settle in time. An injected fault on a moving lift is the
// cause if there is one; otherwise the physics is asked whether the lift's motor can
// move its load at the present bus voltage.
Outcome classify_lift_timeout(const StoppedChain& c) {
  const std::size_t n = c.plant.robots();
  for (std::size_t k = 0; k < n; ++k) {
    if (rm(c, k).lift_cmd == 0) continue;
    const std::string r = "robot " + std::to_string(k + 1) + " ";
    const int id = static_cast<int>(k + 1);
    if (c.jammed[k] && rm(c, k).lift_frozen)
      return c.jammed[k] == 1
                 ? Outcome{ClimbOutcome::mechanical, "lift-jam", r + "lifting mechanism jammed", id}
                 : Outcome{ClimbOutcome::mechanical, "shaft-coupling", r + "shaft coupling failed",
                           id};
    if (c.opto_missed[k])
      return {ClimbOutcome::sensor, "opto-miss",
              r + (c.opto_missed[k] > 0 ? "extended" : "retracted") + " opto did not trigger", id};
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (rm(c, k).lift_cmd == 0) continue;
    const auto& b = c.plant.body(k);
    const auto& lm = b.lift_motor;
    const double v_motor = std::max(0.0, c.plant.bus_v(c.y, k) - b.hbridge_drop_v);
    const double available = lm.torque_constant * v_motor / lm.resistance_ohm;
    const double needed = lift_torque_needed(c, k);
    if (available < needed) {
      const double v_needed = needed * lm.resistance_ohm / lm.torque_constant;
      return {ClimbOutcome::power, "low-voltage-lift",
              "robot " + std::to_string(k + 1) + " insufficient power for lifting (" +
                  fixed2(v_motor) + " V at the motor, " + fixed2(v_needed) + " V needed)",
              static_cast<int>(k + 1)};
    }
    // Moving, but too slowly: the voltage is the cause if a full pack would have made
    // the whole move within the watchdog's time and the present voltage does not.
    const double v_full = std::max(
        0.0, b.battery.terminal_v(0.0, c.plant.battery_current(c.y, k)) - b.hbridge_drop_v);
    const double t_now = move_time_s(c, k, v_motor), t_full = move_time_s(c, k, v_full);
    if (t_full <= c.lift_timeout_s && t_now > c.lift_timeout_s)
      return {ClimbOutcome::power, "low-voltage-lift",
              "robot " + std::to_string(k + 1) + " insufficient power for lifting (" +
                  fixed2(v_motor) + " V at the motor: the move takes " + fixed2(t_now) + " s, " +
                  fixed2(t_full) + " s with a full pack)",
              static_cast<int>(k + 1)};
  }
  for (std::size_t k = 0; k < n; ++k)
    if (rm(c, k).lift_cmd != 0)
      return {ClimbOutcome::stalled, "lift-slow",
              "robot " + std::to_string(k + 1) +
                  " lift did not reach its limit within its watchdog (" + fixed2(c.lift_timeout_s) +
                  " s; no fault; too slow even with a full pack)",
              static_cast<int>(k + 1)};
  return {ClimbOutcome::stalled, "lift-slow", "lift watchdog"};
}

}  // namespace

Outcome classify_stop(Stop why, const StoppedChain& c) {
  const std::size_t n = c.plant.robots();
  const int count = c.plant.stairs().count();
  switch (why) {
    case Stop::done: {
      bool top = true;
      for (std::size_t k = 0; k < n; ++k) top = top && rm(c, k).level == count;
      if (top) return {ClimbOutcome::success, "success", "successful ascension"};
      if (const auto k = std::find(c.stuck.begin(), c.stuck.end(), 1); k != c.stuck.end())
        return {ClimbOutcome::sensor, "switch-stuck",
                "robot " + std::to_string(k - c.stuck.begin() + 1) + " stair sensor disengaged",
                static_cast<int>(k - c.stuck.begin() + 1)};
      return {ClimbOutcome::stalled, "done-below-top", "done state reached below the top"};
    }
    case Stop::lift_timeout:
      return classify_lift_timeout(c);
    case Stop::state_timeout:
      for (std::size_t k = 0; k < n; ++k) {
        const std::string r = "robot " + std::to_string(k + 1) + " ";
        const int id = static_cast<int>(k + 1);
        if (rm(c, k).snagged)
          return {ClimbOutcome::mechanical, "bumper-snag", r + "bumper caught on stair", id};
        if (c.stuck[k])
          return {ClimbOutcome::sensor, "switch-stuck", r + "stair sensor disengaged", id};
      }
      return {ClimbOutcome::stalled, "no-progress", "no gait progress"};
    case Stop::time_limit:
      return {ClimbOutcome::stalled, "time-limit", "time limit reached"};
    case Stop::loop:
      break;
  }
  return {ClimbOutcome::stalled, "gait-loop", "gait table loops without time passing"};
}

std::string fixed2(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace gremlins::mission::climb_detail
