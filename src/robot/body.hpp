#pragma once
// One Gremlin's body for the climbing model (thesis 6.2, 6.3): the nominal constants
// (BodyParams), the robot-to-robot spread (VariationParams) and the constants of each
// robot after that spread is drawn (RobotBody, what robot::ChainPlant integrates).

#include <span>
#include <string>
#include <vector>

#include "des/random_streams.hpp"
#include "robot/dc_motor.hpp"
#include "robot/distribution.hpp"
#include "robot/nimh_battery.hpp"
#include "robot/scissor_lift.hpp"

namespace gremlins::robot {

struct BodyParams {
  MotorParams lift_motor{};
  MotorParams drive_motor{};
  LiftParams lift{};
  BatteryParams battery{};
  double base_mass_kg = 0.25;  // base tier: battery, drive motors, PCB
  double top_mass_kg = 0.35;   // lift, support and top tiers
  double wheel_radius_m = 0.015;
  double rolling_coefficient = 0.05;    // rolling resistance / weight
  double electronics_current_a = 0.12;  // ATmega8515 + ATtiny2313 + XC9532 + LEDs + radio
  double hbridge_drop_v = 1.5;          // L293-class bridge, two transistor drops
  double brownout_v = 5.5;              // bus voltage at which the logic supply drops out
  double speed_epsilon = 1.0;           // [rad/s, rotor] smoothing of friction direction
};

struct VariationParams {
  Distribution initial_dod = Distribution::uniform(0.65, 0.93);  // q0 / Q per robot
  Distribution resistance_factor = Distribution::normal(1, 0.05, 0.8, 1.2);
  Distribution torque_constant_factor = Distribution::normal(1, 0.03, 0.9, 1.1);
  // Per-robot factor f on the lift motor's no-load speed at the same stall torque (K / f,
  // R / f: a winding variant), so the lifts run at different speeds (thesis 7.3).
  // 1 = every lift alike.
  Distribution lift_speed_factor = Distribution::fixed(1);
};

// One robot's physical constants after per-robot variation.
struct RobotBody {
  MotorParams lift_motor;
  MotorParams drive_motor;
  ScissorLift lift;
  NimhBattery battery;
  double base_mass_kg;
  double top_mass_kg;
  double electronics_current_a;
  double hbridge_drop_v;
  double brownout_v;
};

// The bodies of robots 1..`robots`: robot k draws from the stream
// "<prefix>robot/<k>/variation", in this order: its initial depth of discharge, the lift
// motor's resistance and torque-constant factors, the drive motor's, then the lift speed
// factor. randomize = false: every draw is the distribution's mean instead. The depth of
// discharge of each robot is appended to `dod`; start_dod[k - 1], where given, replaces
// robot k's (the draw is still made, so the other draws do not move).
std::vector<RobotBody> make_bodies(int robots, const BodyParams& body,
                                   const VariationParams& variation, bool randomize,
                                   std::span<const double> start_dod,
                                   const des::RandomStreams& streams, const std::string& prefix,
                                   std::vector<double>& dod);

// Time [s] a lift move takes from nut travel `u_from` to the limit in `direction` (+1 the
// extended one, -1 the retracted one) at the motor's steady speed under a constant carried
// weight `w_n` [N], at motor voltage `v_motor`, in 64 steps of the travel. The electrical
// and mechanical transients (about 50 ms) are neglected. Infinity if the motor cannot move
// the load somewhere on the way.
double lift_move_time_s(const ScissorLift& lift, const MotorParams& m, double u_from, int direction,
                        double w_n, double v_motor);

// The slowest lift motors the variation allows: the nominal motor at the lowest lift speed
// factor of `v`'s support, at each corner of the supports of the resistance and
// torque-constant factors (4 motors; which corner is slowest depends on the load).
std::vector<MotorParams> slowest_lift_motors(const MotorParams& nominal, const VariationParams& v);

}  // namespace gremlins::robot
