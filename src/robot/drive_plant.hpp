#pragma once
// The drive plant of one Gremlin in the docking world: two drive gear motors (the
// robot/dc_motor.hpp model) on a differential drive, slotted wheel encoders (thesis 6.3.1,
// figure 6.15) with wheel slip so that odometry drifts, and the NiMH pack
// (robot/nimh_battery.hpp) that every motor draws from: the drive motors here, and the
// lift and coupling motors through set_auxiliary_current(), so the charge used while
// docking is the charge a later climb starts with.
//
// Closed form, no ODE step per robot. Between two commands each motor runs at the steady
// state of the linear motor model for its terminal voltage and rolling load: speed
// w_ss = (K V - R tau) / (R b + K^2), current i_ss = (b V + K tau) / (R b + K^2) (motor
// side; tau is the rolling resistance mu m g r / 2 per wheel reflected through N eta).
// The approximation and its error:
// - Motion: the motor's mechanical time constant tau_m = R J / (R b + K^2) is 51 ms with
//   the default constants (time_constant_s()). The real wheel lags the model by
//   integral (w_ss - w) dt = |dw| tau_m after each change, so the pose is off by at most
//   |dv| tau_m (9.0 mm for a start from rest at full speed) while a transient lasts. The
//   offsets telescope (the motor model is linear): after a robot has come back to rest
//   its settled straight-line displacement is exact, so the error does not accumulate.
//   The robot's own inertia reflected to the rotor (about 12% of J) is ignored.
// - Charge: the transient's extra charge integral (i - i_ss) dt =
//   (L b di0 - J K dw0) / (R b + K^2) (di0, dw0: the old steady state minus the new) is
//   added in closed form at each command (16 mA s per motor for a start from rest), so the
//   charge drawn matches the integrated motor model whenever commands are more than a few
//   tau_m apart (tests/world/drive_plant_test.cpp); closer commands start from the
//   previous steady state rather than from the unfinished transient.
//
// Supply: the H-bridge draws sign(V) i from the pack for a motor driven at voltage V != 0
// (negative while the motor regenerates) and nothing at V = 0 (brake: the bridge shorts
// the motor). The bus voltage V = OCV(q) - R_pack I, with I = electronics + the two
// bridge currents + auxiliary, is solved at each
// command and held for the segment (its drift over a segment is the OCV slope times the
// charge drawn, about 1 mV per minute of driving); each motor gets duty * (V - bridge drop).
// The charge drawn q(t) is exact for that constant current.
//
// Slip: at each command each wheel draws a slip factor s ~ N(0, slip_sd) truncated to
// +-slip_limit; the ground speed of the wheel is (1 + s) times its rim speed. The world
// moves with the ground speeds, the encoders count rim revolutions, so dead reckoning from
// the encoders drifts like a random walk over segments. A stalled (blocked) robot's wheels
// do not turn and its motors draw stall current V / R.
//
// Encoders are single-channel (count in either direction, as a slotted disc and one
// interrupter do); counts are floor(revolutions * counts_per_rev).

#include <cstdint>

#include "des/random_streams.hpp"
#include "robot/dc_motor.hpp"
#include "robot/nimh_battery.hpp"

namespace gremlins::robot {

struct DriveParams {
  MotorParams motor{};                  // both drive motors (dc_motor.hpp defaults)
  BatteryParams battery{};              // the robot's pack (nimh_battery.hpp defaults)
  double wheel_radius_m = 0.015;        // as robot::BodyParams (climb model)
  double track_m = 0.09;                // wheel separation (assumption: 10 cm wide base)
  double mass_kg = 0.60;                // base + top tiers of robot::BodyParams
  double rolling_coefficient = 0.05;    // as robot::BodyParams
  double electronics_current_a = 0.12;  // as robot::BodyParams (logic, LEDs, radio)
  double hbridge_drop_v = 1.5;          // as robot::BodyParams (L293-class bridge)
  double counts_per_rev = 16;           // encoder slots per wheel turn (assumption)
  double slip_sd = 0.02;                // sd of a wheel's slip per segment (assumption)
  double slip_limit = 0.2;              // truncation of the slip factor (assumption)
};

// What the world receives for a command: forward speed and turn rate of the body origin.
struct BodyMotion {
  double v = 0;      // m/s
  double omega = 0;  // rad/s
};

class DrivePlant {
 public:
  // A robot at rest at time t0 whose pack has already delivered q0_ah.
  DrivePlant(DriveParams p, des::Engine rng, double q0_ah = 0, double t0 = 0);
  const DriveParams& params() const { return p_; }

  // New wheel duties in [-1, 1] (sign = direction) from time t >= the last change.
  BodyMotion command(double t, double duty_left, double duty_right);
  // The world blocked (true) or released (false) the body at time t.
  BodyMotion set_stalled(double t, bool stalled);
  // Current of the lift, coupling or other motors drawn from the pack from time t [A].
  void set_auxiliary_current(double t, double amps);

  BodyMotion motion() const { return motion_; }
  double charge_drawn_ah(double t) const;
  double current_a() const { return current_; }
  double bus_voltage() const { return bus_v_; }
  double motor_current_a(int wheel) const { return i_[wheel]; }
  // Rim revolutions of a wheel since the start (both directions count) and its count.
  double wheel_revs(int wheel, double t) const;
  std::int64_t encoder_count(int wheel, double t) const;
  // First time >= t at which wheel's count reaches `count` (+inf if it never does on the
  // current segment).
  double time_of_count(int wheel, std::int64_t count, double t) const;
  // First time >= t at which the bus voltage falls to `volts` with the current load
  // (+inf if not before the pack is 99.9% drawn).
  double time_of_bus_voltage(double volts, double t) const;
  // Slip factor of each wheel on the current segment.
  double slip(int wheel) const { return slip_[wheel]; }
  // Mechanical time constant R J / (R b + K^2) of the drive motors [s].
  double time_constant_s() const;

 private:
  void advance(double t);
  void resolve();
  double draw_slip();

  DriveParams p_;
  NimhBattery battery_;
  des::Engine rng_;
  double t_ = 0;  // start of the current segment
  double q_ = 0;  // charge drawn at t_ [Ah]
  double revs_[2] = {0, 0};
  double duty_[2] = {0, 0};
  double rate_[2] = {0, 0};  // rim revolutions per second (>= 0)
  double i_[2] = {0, 0};     // motor currents [A]
  double w_[2] = {0, 0};     // motor (rotor) speeds [rad/s]
  double slip_[2] = {0, 0};
  double aux_ = 0;
  double current_ = 0;
  double bus_v_ = 0;
  bool stalled_ = false;
  BodyMotion motion_{};
};

}  // namespace gremlins::robot
