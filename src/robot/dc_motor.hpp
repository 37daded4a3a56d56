#pragma once
// Brushed DC gear motor (thesis section 6.2: "small gear motors", Solarbotics GM12 class).
//
//   L di/dt = V - R i - K w                       (armature circuit)
//   J dw/dt = K i - b w - tau_out / (N * eta)     (rotor, motor side of the gearbox)
//   w_out = w / N                                  (output shaft)
//
// i armature current [A], w rotor speed [rad/s], V terminal voltage [V], tau_out the load
// torque on the output shaft [N m], N the gear ratio and eta the gearbox efficiency (the
// load is reflected to the rotor as tau_out / (N eta), for power flowing motor -> load).
//
// Defaults: a 6 V N20-size 298:1 micro metal gear motor, the class of the Solarbotics GM12
// (datasheet figures of the Pololu #1095 298:1 Micro Metal Gearmotor, same motor and
// gearbox size: 6 V, no-load 100 rpm at 40 mA, stall 0.36 A). R = 6 V / 0.36 A;
// K = (6 V - R * 40 mA) / (100 rpm * 298); b from the no-load torque K * 40 mA;
// L and J are typical of this motor size (not on the datasheet); eta for a 5-stage spur
// train. See docs/robot.md for the derivation.

#include <array>

namespace gremlins::robot {

struct MotorParams {
  double resistance_ohm = 16.7;       // R
  double inductance_h = 1.0e-3;       // L
  double torque_constant = 1.709e-3;  // K [N m/A] = back-EMF constant [V s/rad]
  double rotor_inertia = 1.0e-8;      // J [kg m^2], rotor and first gear stage
  double viscous_friction = 2.19e-8;  // b [N m s/rad], motor side
  double gear_ratio = 298.0;          // N
  double gear_efficiency = 0.65;      // eta
};

// dy/dt for y = {i, w} at terminal voltage v and output load torque tau_out.
std::array<double, 2> motor_derivatives(const MotorParams& m, double v, double tau_out, double i,
                                        double w);

// Steady-state rotor speed [rad/s] at terminal voltage v and load torque tau_rotor on the
// rotor (the output torque reflected through the gearbox): R i + K w = v, K i - b w = tau.
double steady_speed(const MotorParams& m, double v, double tau_rotor);

// Closed-form response of the linear motor to a voltage step v (with constant output load
// torque tau_out) from the state {i0, w0} at t = 0: y(t) = y_ss + exp(A t) (y0 - y_ss),
// with exp(A t) for the 2x2 system matrix in closed form (distinct real, complex or
// repeated eigenvalues).
class MotorStepResponse {
 public:
  MotorStepResponse(const MotorParams& m, double v, double tau_out, double i0 = 0, double w0 = 0);
  std::array<double, 2> at(double t) const;
  std::array<double, 2> steady_state() const { return ss_; }

 private:
  double a_[2][2];
  std::array<double, 2> ss_;
  std::array<double, 2> d0_;
};

}  // namespace gremlins::robot
