#pragma once
// Scissor-jack lift driven by a threaded rod (thesis section 6.2.1, figures 6.4-6.5).
//
// `stages` crossed pairs of arms of length `arm_m`; the threaded rod pulls the arms' lower
// ends together. With theta the arm angle to the horizontal:
//   height h = stages * arm_m * sin(theta),   span s = arm_m * cos(theta)
// The nut has travelled u = s(theta_min) - s(theta) from the retracted end, so
//   dh/du = stages * cot(theta)        (large when flat: the hard start of a scissor jack)
// A weight W [N] carried by the lift needs the nut force F = W dh/du (virtual work), and
// the rod torque tau_g = F * lead / (2 pi). With screw efficiency eta_s (< 0.5: the rod is
// self-locking) the load torque on the rod is
//   tau = tau_g + tau_g (1/eta_s - 1) * sgn(w)
// i.e. tau_g / eta_s when raising and tau_g (2 - 1/eta_s) (< 0: still opposing) when
// lowering; sgn is smoothed as tanh(w / w_eps) so the right-hand side stays smooth.
// The two opto-interrupter limit switches sit at u = 0 (retracted) and u = travel().

namespace gremlins::robot {

struct LiftParams {
  int stages = 3;                  // crossed arm pairs
  double arm_m = 0.10;             // arm length
  double theta_min_deg = 10.0;     // retracted limit switch (arms nearly flat)
  double theta_max_deg = 65.0;     // extended limit switch
  double lead_m = 0.0019;          // rod advance per revolution (calibrated: climb time)
  double screw_efficiency = 0.35;  // eta_s, Acme/metric thread, steel on brass
};

class ScissorLift {
 public:
  explicit ScissorLift(LiftParams p = {});
  const LiftParams& params() const { return p_; }
  // Nut travel between the limit switches [m].
  double travel() const { return travel_; }
  double theta(double u) const;
  // Height above the retracted height: e(0) = 0, e(travel) = stroke().
  double extension(double u) const;
  double stroke() const { return extension(travel_); }
  // dh/du at nut travel u.
  double mechanical_advantage(double u) const;
  // Gravity torque on the rod [N m] for a carried weight w_n [N] (tau_g above).
  double gravity_torque(double u, double w_n) const;
  // Rod load torque at rod speed w_rod [rad/s] (positive = extending), smoothed.
  double load_torque(double u, double w_n, double w_rod, double w_eps) const;
  // Static rod torque [N m] a drive must deliver, in the direction of motion, to move the
  // nut at u in `direction` (> 0 extending, else retracting) with the weight w_n [N] on
  // the lift: tau_g / eta_s raising, tau_g (1/eta_s - 2) lowering (load_torque() once the
  // smoothing has saturated, signed along the motion; <= 0: gravity alone suffices).
  double static_torque(double u, double w_n, int direction) const;
  // u' = lead / (2 pi) * w_rod.
  double nut_speed(double w_rod) const;

 private:
  LiftParams p_;
  double s0_;
  double travel_;
  double cosine(double u) const;  // cos(theta(u))
  double sine(double u) const;    // sin(theta(u)), without the angle
  double sin_min_;                // sin(theta(0)), so that extension(0) == 0 exactly
};

}  // namespace gremlins::robot
