#pragma once
// One stair-climbing trial of a coupled Gremlin chain (thesis sections 5.3.4, 7.2, 7.3;
// appendix C): the continuous plant (every robot's lift motor, drive motor, battery and
// the chain's motion, integrated by CVODE) coupled to the event kernel, a gait-control-table
// executor on top, and fault hazards.
//
// Plant state per robot k (robot::ChainPlant::Field): lift motor current and rotor speed,
// lift nut travel u, drive motor current, charge drawn q; for the chain: the common drive
// rotor speed (the robots' wheels are rigidly coupled through the chain) and the chain
// position x (front of the leading robot's base). Robot k's front is at
// x_k = x - (k - 1) pitch.
//
// Chain kinematics (a side-view abstraction; docs/robot.md "Chain model"):
// - A robot whose lift extends is carried by its coupled neighbours and its base rises by
//   the lift's extension above the level it stands on: b_k = z(n_k) + max(0, e(u_k) - o_k).
//   This is how table 5.1's "1 = extended" robots step.
// - The front of a base that reaches a riser below the riser's top is stopped: the whole
//   chain is blocked (drive motors stall) until that robot's base rises above the riser
//   top; a base that reaches a riser above its top passes over the edge.
// - A raised base whose front is over a higher tread lands on it when its lift retracts
//   through that height (n_k becomes that level; o_k keeps the base on the tread for the
//   rest of the retraction).
// Sensors: F_k (front kicking-plate bumper) = the base front is pressed against a riser;
// S_k (base-tier stair switch) = the base front is over a tread higher than the level the
// robot stands on (set when it clears a riser edge, reset when it lands).
//
// Faults: mission/climb/climb_faults.hpp (the hazards and their draws); outcomes of a
// stopped gait: mission/climb/climb_outcome.hpp.
//
// Plant events are CVODE root functions (limit switches, landing, riser contact and
// clearance, brown-out, jam point, the else-branch distance); each found root becomes a
// kernel event at its time, and the solver is re-initialised after every discontinuity.
// Between kernel events nothing is integrated twice unless a non-plant event (watchdog,
// coupling fault) interrupts an integrated-ahead interval, which is then re-integrated
// from the last synchronised state.
//
// Outcomes (appendix C classes), each set from its cause in the model, never by
// elimination (`ClimbResult::mechanism` names the cause):
// - "success": the done state reached with every robot on the top tread;
// - "power": "brown-out" (a bus below the brown-out threshold: at the start, at a mode
//   change or as a CVODE root) or "low-voltage-lift" (a lift that did not reach its limit
//   in time and whose motor cannot, at the present bus voltage, deliver the static torque
//   the lift's load needs);
// - "mechanical": "lift-jam", "shaft-coupling", "bumper-snag" (injected faults);
// - "sensor": "opto-miss", "switch-stuck", "coupling-disengaged" (injected faults);
// - "stalled": none of these causes is present and the gait cannot proceed ("lift-slow",
//   "no-progress", "done-below-top", "time-limit", "gait-loop", "solver-failure").
//
// Layering: the trial lives in mission because it wires a robot-layer plant to a
// behavior-layer executor (neither of those layers depends on the other).
//
// Kernel: a trial runs on a des::Simulator passed in by reference, from the time it is
// started; it schedules only its own events and cancels the pending ones when it ends, so
// the kernel can be shared with other activities. The gait executor (behavior/gait_executor.hpp)
// sees the chain only through the GaitPlant interface the trial implements.

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "behavior/gait_executor.hpp"
#include "behavior/gait_table.hpp"
#include "des/random_streams.hpp"
#include "mission/climb/climb_faults.hpp"
#include "robot/body.hpp"
#include "robot/chain_plant.hpp"
#include "robot/dc_motor.hpp"
#include "robot/distribution.hpp"
#include "robot/nimh_battery.hpp"
#include "robot/ode_solver.hpp"
#include "robot/scissor_lift.hpp"
#include "world/staircase.hpp"

namespace gremlins::mission {

struct ClimbParams {
  int robots = 3;
  double pitch_m = 0.10;               // front-to-front distance of coupled robots
  double opposed_motion_load_n = 2.0;  // extra lift load while a neighbour moves opposite
  // Spring of the coupling between neighbours whose lifts move in opposite directions
  // (robot::ChainPlant::Fight) [N/m]; 0 = no fight beyond opposed_motion_load_n.
  double coupling_stiffness_n_per_m = 0;
  double coupling_slip_force_n = 0;  // the fight's force saturates here (the coupling slips)
  robot::BodyParams body{};
  robot::VariationParams variation{};
  FaultParams faults{};
  behavior::ExecutorParams executor{};
  // The trial's tolerances, looser than SolverOptions' defaults; every other option as
  // SolverOptions has it.
  robot::SolverOptions solver{.relative_tolerance = 1e-4, .absolute_tolerance = 1e-6};
  world::StairsParams stairs{};
  behavior::GaitTable gait = behavior::table_5_1();
  double trace_dt_s = 0;  // > 0: record a trace sample at least this often
  // false: the samples are taken (the same kernel events and states) but not kept in the
  // result's trace, for a caller that reads none of them (the mission without a trace).
  bool keep_trace = true;
  // Depth of discharge of robot k + 1 at the start, overriding the draw from
  // variation.initial_dod (which is still drawn, so the other draws do not move); empty:
  // every robot draws. The mission passes the charge left after docking.
  std::vector<double> start_dod;
  bool randomize = true;  // false: every robot at the distributions' means, no faults
  bool record_segments = false;
};

struct TraceSample {
  double t = 0;
  int state = 0;
  double x = 0;
  std::vector<double> base_z, lift_ext, lift_current, drive_current, bus_v;
  std::vector<double> charge_ah;  // [Ah] drawn since start(), per robot
};

// One gait state entered (recorded with log_events): the lifts' motion just after the
// state's commands (+1 extending, -1 retracting, 0 at rest), robot 1 first.
struct GaitStep {
  double t = 0;  // [s] since start()
  int state = 0;
  double x = 0;  // [m] chain position (front of robot 1)
  std::vector<int> lifts;
  // The watchdogs armed on entering the state (GaitExecutor::lift_limit_s, state_limit_s).
  double lift_watchdog_s = 0, state_watchdog_s = 0;
};

struct PlantEvent {
  std::int64_t kernel_ns = 0;
  double plant_t = 0;
  std::string what;
  int robot = 0;          // 1-based, 0 for the chain
  long solver_steps = 0;  // CVODE steps taken so far in the trial
};

// One interval of constant plant mode (between two re-initialisations), for replaying the
// same climb with other integrators (bench/odeint_compare.cpp).
struct PlantSegment {
  double t0 = 0, t1 = 0;
  std::vector<double> y0, y1;
  robot::ChainPlant::Mode mode;
};

// The outcome classes of the list above; dead_robot: a robot of the chain died and its
// owner stopped the trial (ClimbTrial::fail, the mission). outcome_name gives the emitted
// string ("success", "power", "mechanical", "sensor", "stalled", "dead_robot").
enum class ClimbOutcome { success, power, mechanical, sensor, stalled, dead_robot };
const char* outcome_name(ClimbOutcome o);

struct ClimbResult {
  ClimbOutcome outcome = ClimbOutcome::stalled;
  std::string cause;      // human-readable, with the robot and the numbers
  std::string mechanism;  // the cause as a fixed name (see the list above)
  // The robot (1-based, robot 1 at the front) where the cause was found; 0: the chain as a
  // whole (success, a disengaged coupling, a time limit, a stop from outside).
  int failed_robot = 0;
  ClimbExposure exposure{};  // the hazards' opportunities in this climb
  int stair_reached = 0;
  double time_s = 0;
  int final_state = 0;
  int transitions = 0;
  std::vector<double> initial_dod, charge_used_ah;
  // Per robot: the lowest bus voltage [V] of the initial state and of every state the
  // trial synchronised to (a plant event or the integration horizon).
  std::vector<double> min_bus_v;
  robot::SolverCounters solver{};
  std::uint64_t kernel_events = 0;
  std::vector<PlantEvent> events;
  std::vector<GaitStep> steps;  // only with log_events
  std::vector<TraceSample> trace;
  std::vector<PlantSegment> segments;    // only if record_segments
  std::vector<robot::RobotBody> bodies;  // the robots' constants after variation
};

// What a run of many trials on one thread can carry from one trial to the next: the CVODE
// and KLU memory (robot::OdeSolver::rebind), kept while the chain's size and the solver
// options stay the same. A trial with a workspace gives the results of one without (the
// solver re-initialises and sets up its linear solver from scratch either way); it only
// saves the allocations and the set-up. Not thread-safe: one workspace per thread.
struct ClimbWorkspace {
  std::unique_ptr<robot::OdeSolver> solver;
};

// One trial on a kernel owned by the caller. Random draws come from `streams` under names
// prefixed by `prefix` ("<prefix>robot/<k>/variation", "<prefix>robot/<k>/faults",
// "<prefix>chain/faults"). Times in the result are relative to start(). The parameters
// (and the workspace, if one is given) must outlive the trial.
class ClimbTrial {
 public:
  ClimbTrial(des::Simulator& sim, const ClimbParams& p, const des::RandomStreams& streams,
             const std::string& prefix = "", bool log_events = false,
             ClimbWorkspace* workspace = nullptr);
  ~ClimbTrial();
  ClimbTrial(const ClimbTrial&) = delete;
  ClimbTrial& operator=(const ClimbTrial&) = delete;

  // Schedules the trial's first events at sim.now(). Call once.
  void start();
  bool finished() const;
  // Ends a running trial from outside (e.g. a robot of the chain died): the result gets
  // this outcome, mechanism and cause, and the trial's pending events are cancelled.
  void fail(ClimbOutcome outcome, const std::string& mechanism, const std::string& cause);
  // The result; complete once finished().
  const ClimbResult& result() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// Starts a trial on `sim` and steps the kernel until the trial has finished (other
// activities' events on the same kernel run as they fall due).
ClimbResult run_climb_trial(des::Simulator& sim, const ClimbParams& p,
                            const des::RandomStreams& streams, const std::string& prefix = "",
                            bool log_events = false, ClimbWorkspace* workspace = nullptr);

}  // namespace gremlins::mission
