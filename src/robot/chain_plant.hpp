#pragma once
// The continuous part of a climbing chain as an OdeSystem (see
// mission/climb/climb_trial.hpp for the model). The discrete mode (commands, levels,
// contacts) is held in `Mode` and changes only between integrations, at kernel events;
// within a mode the right-hand side and the root functions are smooth.

#include <cstddef>
#include <span>
#include <vector>

#include "robot/body.hpp"
#include "robot/ode_system.hpp"
#include "world/staircase.hpp"

namespace gremlins::robot {

class ChainPlant final : public OdeSystem {
 public:
  // State layout: per robot k the kPerRobot fields below at at(k, field), from
  // kPerRobot k on; then the common drive rotor speed and the chain position x.
  enum class Field : std::size_t {
    lift_current,   // lift motor armature current [A]
    lift_speed,     // lift motor rotor speed [rad/s]
    nut_travel,     // u, the lift nut's travel from the retracted end [m]
    drive_current,  // drive motor armature current [A]
    charge_drawn,   // q, charge drawn from the pack [Ah]
  };
  static constexpr std::size_t kPerRobot = static_cast<std::size_t>(Field::charge_drawn) + 1;
  enum Root : std::size_t { limit, touchdown, clearance, face, brownout, jam, kRootsPerRobot };

  struct RobotMode {
    int lift_cmd = 0;          // +1 extend, -1 retract, 0 off (lift held by the screw)
    bool lift_frozen = false;  // jammed or at an end stop after a missed opto: stalls
    double jam_u = -1;         // nut travel at which a pending jam strikes (-1: none)
    int level = 0;             // n_k: level the base stands on
    int front_level = 0;       // l_k: level under the base front (>= level)
    double offset = 0;         // o_k
    bool grounded = true;      // base resting on its level
    bool contact = false;      // front pressed against riser front_level + 1
    bool snagged = false;      // bumper caught: contact cannot clear
  };
  // Two coupled neighbours (k, k + 1) whose lifts move in opposite directions fight
  // through the coupling (thesis 7.3: the lifts stalled "when one robot was extending
  // while another was retracting", because the lifts' speeds differ). From the moment the
  // opposition begins, each lift's progress is its extension change in its own direction;
  // the coupling is a spring of stiffness `coupling_stiffness_n_per_m` that loads the
  // lift that is ahead by k_c times the difference in progress, up to the force at which
  // the coupling slips (`coupling_slip_force_n`); the one behind is not helped (the screws
  // are self-locking). The faster lift therefore runs slower and nearer its stall current,
  // which drains its pack.
  struct Fight {
    bool active = false;
    double e0_front = 0, e0_back = 0;  // extensions when the opposition began [m]
  };
  struct Mode {
    std::vector<RobotMode> robots;
    std::vector<Fight> fights;  // per coupling k: between robot k and k + 1 (0-based)
    // Derived at refresh(): robots grounded, and the mass they share [kg].
    int grounded = 0;
    double suspended_kg = 0;
    bool forward = false;
    double else_x = -1;  // x at which the else-branch distance is reached (-1: not armed)
    bool blocked() const {
      for (const auto& r : robots)
        if (r.contact) return true;
      return false;
    }
  };

  ChainPlant(std::vector<RobotBody> bodies, const world::Staircase& stairs, double pitch_m,
             double wheel_radius_m, double rolling_coefficient, double opposed_motion_load_n,
             double speed_epsilon, double coupling_stiffness_n_per_m = 0,
             double coupling_slip_force_n = 0);

  // Derives what the mode implies (load shares, which couplings fight and from which
  // extensions) at state y. Call after every change of mode(), before integrating.
  void refresh(std::span<const double> y);

  std::size_t robots() const { return bodies_.size(); }
  std::size_t size() const override { return kPerRobot * bodies_.size() + 2; }
  void derivatives(double t, std::span<const double> y, std::span<double> dydt) override;
  std::size_t root_count() const override { return kRootsPerRobot * bodies_.size() + 1; }
  void roots(double t, std::span<const double> y, std::span<double> g) override;

  // Sparse Jacobian for the KLU solver. Robots couple only through the common drive
  // speed (every drive current feeds its equation, and it feeds every drive current), so
  // and their lifts through the coupling fight (a nut travel loads the neighbours' lifts),
  // there are at most 19 non-zeros per robot plus 3: O(N) instead of the dense O(N^2).
  // The values are forward differences taken in 8 groups of columns that share no row
  // (one state field of every robot at once, the nut travel in three interleaved sets,
  // then the drive speed), whatever N; the one row the drive-current group would mix,
  // the drive speed's, is filled in closed form (d(dw/dt)/d(i_k) = K_k / J, linear).
  bool has_sparse_jacobian() const override { return true; }
  SparsePattern sparse_pattern() const override;
  void sparse_jacobian(double t, std::span<const double> y, std::span<const double> fy,
                       std::span<double> values) override;

  Mode& mode() { return mode_; }
  const Mode& mode() const { return mode_; }
  const RobotBody& body(std::size_t k) const { return bodies_[k]; }
  const world::Staircase& stairs() const { return stairs_; }
  double pitch() const { return pitch_; }

  // Algebraic outputs.
  static std::size_t at(std::size_t k, Field f) {
    return kPerRobot * k + static_cast<std::size_t>(f);
  }
  std::size_t drive_speed_index() const { return kPerRobot * bodies_.size(); }
  std::size_t x_index() const { return kPerRobot * bodies_.size() + 1; }
  double front_x(std::span<const double> y, std::size_t k) const;
  double base_z(std::span<const double> y, std::size_t k) const;
  double battery_current(std::span<const double> y, std::size_t k) const;
  double bus_v(std::span<const double> y, std::size_t k) const;
  // Weight [N] carried by robot k's lift at state y, the coupling fight included.
  double lift_load_n(std::span<const double> y, std::size_t k) const;

 private:
  std::vector<RobotBody> bodies_;
  world::Staircase stairs_;
  double pitch_;
  double wheel_radius_;
  double rolling_torque_;  // at the wheels, whole chain [N m]
  double chain_mass_;
  double opposed_load_;
  double coupling_stiffness_;
  double coupling_slip_;
  double eps_;
  Mode mode_;
  SparsePattern pattern_;
  std::vector<double> y_work_, f_work_;
};

}  // namespace gremlins::robot
