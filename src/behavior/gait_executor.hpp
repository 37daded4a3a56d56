#pragma once
// Executor of a gait control table (thesis section 5.3.4, table 5.1) on an event kernel.
//
// The executor sees the chain only through GaitPlant: switch states in (each robot's front
// bumper F and stair switch S as its controller reads them, and its lift's opto limit
// switches), lift and drive commands out, plus the wheel odometry the else-branch needs. It
// holds no plant model, no random numbers and no fault logic, so it can run any plant
// that offers these signals (the simulated chain of mission/climb/climb_trial.hpp, or
// another robot model) on any des::Simulator, including one shared with other activities.
//
// Semantics: on entering a state every robot's lift is commanded towards its target
// (extended or retracted; it stops at its opto limit switch) and the drive is switched on
// or off. The state is "settled" once every lift reports the limit switch of its target.
// The transitions are evaluated when the state settles and again at every later call of
// evaluate() (the plant calls it after every sensor change); the first true one is taken.
// The else-branch (`else_next`) is taken when, after settling, no transition is true and
// the chain has either driven `else_after_m` further (odometry) or cannot move. A `done`
// state stops the executor once settled.
//
// Watchdogs (kernel events, cancelled when no longer needed), derived from the moves they
// guard: on entering a state the plant is asked for the nominal time of every lift move the
// state makes (GaitPlant::nominal_lift_move_s: the move at the slowest lift the design's
// speed spread allows, at the bus voltage at the start of the move) and of the drive the
// state may need (GaitPlant::nominal_drive_s). With L the longest of the moves and D the
// drive, a state's lifts must settle within margin L and the state may last margin (L + D),
// margin = `watchdog_margin`. A positive `lift_timeout_s` or `state_timeout_s` fixes that
// watchdog instead (the earlier constant ones: 40 s and 50 s). The whole gait may last at
// most `max_time_s`. A watchdog stops the executor and reports why: the executor cannot
// know the cause (a jammed lift, a drained pack), so the caller classifies it.
//
// What a watchdog stands for: the thesis's trials (7.2, appendix C) had no watchdog; an
// observer ended a trial once the chain visibly could not go on. The watchdog is that
// observer's patience, in units of the move being watched: a lift that takes more than
// margin times what the slowest healthy lift needs is taken as failed.

#include <functional>
#include <string>

#include "behavior/gait_table.hpp"
#include "des/simulator.hpp"

namespace gremlins::behavior {

struct ExecutorParams {
  double watchdog_margin = 1.5;  // the derived watchdogs: margin x the nominal move time
  double lift_timeout_s = 0;     // > 0: a fixed lift watchdog instead of the derived one
  double state_timeout_s = 0;    // > 0: a fixed state watchdog instead of the derived one
  double max_time_s = 1800.0;    // watchdog: the whole climb
};

// What the executor needs of a chain. Robots are numbered from 1 at the front.
class GaitPlant {
 public:
  virtual ~GaitPlant() = default;
  virtual int robots() const = 0;
  // Switch `s` of `robot` as its controller reads it (true = actuated).
  virtual bool read_switch(int robot, GaitSensor s) const = 0;
  // The lift's opto limit switches: +1 at the extended one, -1 at the retracted one, 0 if
  // at neither (moving, or stopped between them).
  virtual int lift_limit(int robot) const = 0;
  // Drives the lift towards extended (+1) or retracted (-1) until its opto triggers.
  // Commanding the direction it already moves in, or the limit it is at, does nothing.
  virtual void command_lift(int robot, int direction) = 0;
  virtual void command_drive(bool forward) = 0;
  // Wheel odometry of the chain [m], and whether a powered drive is blocked (the chain
  // cannot move: a bumper is pressed against a riser).
  virtual double odometry_m() const = 0;
  virtual bool drive_blocked() const = 0;
  // Asks the plant to call GaitExecutor::evaluate() when the odometry reaches x_m
  // (x_m < 0: no mark).
  virtual void mark_odometry(double x_m) = 0;
  // The watchdogs' nominal durations [s]: the move robot's lift has just been commanded to
  // make (from where it is to the commanded limit), at the slowest lift the design allows
  // and the bus voltage at the start of the move; and the time the chain needs to drive to
  // its farthest next stair feature plus `extra_m` (the state's else-branch distance).
  virtual double nominal_lift_move_s(int robot) = 0;
  virtual double nominal_drive_s(double extra_m) = 0;
};

class GaitExecutor {
 public:
  enum class Stop { done, lift_timeout, state_timeout, time_limit, loop };
  using StopHandler = std::function<void(Stop)>;
  using Logger = std::function<void(const std::string&)>;

  // `table` must be valid (validate(table) empty) and have plant.robots() columns; the
  // table, the parameters and the plant must outlive the executor.
  GaitExecutor(des::Simulator& sim, const GaitTable& table, const ExecutorParams& p,
               GaitPlant& plant, StopHandler on_stop, Logger log = {});
  ~GaitExecutor();
  GaitExecutor(const GaitExecutor&) = delete;
  GaitExecutor& operator=(const GaitExecutor&) = delete;

  // Enters state 0 at sim.now() and arms the time limit.
  void start();
  // Re-evaluates the current state's transitions (after a plant change).
  void evaluate();
  // Stops issuing commands and cancels the watchdogs (idempotent).
  void halt();

  bool halted() const { return halted_; }
  int state() const { return state_; }
  int transitions() const { return transitions_; }
  bool settled() const;
  // The present state's watchdogs [s] (ExecutorParams), as armed on entering it.
  double lift_limit_s() const { return lift_limit_s_; }
  double state_limit_s() const { return state_limit_s_; }

 private:
  void enter_state(int s);
  void arm_watchdogs(const GaitState& st);
  void stop(Stop why);
  void cancel_watchdogs();

  des::Simulator& sim_;
  const GaitTable& table_;
  const ExecutorParams& p_;
  GaitPlant& plant_;
  StopHandler on_stop_;
  Logger log_;
  int state_ = 0;
  int transitions_ = 0;
  bool halted_ = false;
  bool started_ = false;
  double else_mark_ = -1;
  des::Time last_instant_ = des::Time::ns(-1);
  int transitions_at_instant_ = 0;
  double lift_limit_s_ = 0, state_limit_s_ = 0;
  des::EventId lift_watchdog_{}, state_watchdog_{}, time_limit_{};
  bool lift_armed_ = false, state_armed_ = false, time_armed_ = false;
};

}  // namespace gremlins::behavior
