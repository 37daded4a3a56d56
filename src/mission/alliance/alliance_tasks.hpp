#pragma once
// Parker's setting for plain ALLIANCE (the experiment kind "alliance-tasks"): N robots, M
// independent tasks, durations_s[i][j] the time robot i needs for task j (none: it cannot
// do it); optional robot failures at given times. Every task is a behaviour set of its own
// (no classes); robot i's sensory feedback for task j is "j is not done and i can do it".
// A robot works on a task for its duration unless it gives it up (its progress is then
// lost: simplification) or dies. The per-(robot, task) rates and times the configuration
// leaves to be derived follow derive_task_defaults (the rule is given there).
// Random streams: "alliance/update-phase" and the medium's.
// The schema of TasksConfig, with its defaults' reasons, and the result as metrics are in
// sim/experiments/alliance_tasks.cpp.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "behavior/alliance_team.hpp"
#include "mission/alliance/scenario_observer.hpp"
#include "mission/medium.hpp"

namespace gremlins::des {
class ProgressLine;
}

namespace gremlins::mission {

// durations_s[robot][task] [s]; none: the robot cannot do the task.
using DurationMatrix = std::vector<std::vector<std::optional<double>>>;

// A robot that dies (stops working and broadcasting) at time_s.
struct TaskFailure {
  std::int64_t robot = 0;
  double time_s = 0;
};

struct TasksConfig : MediumConfig {
  DurationMatrix durations_s = {{30.0, 60.0, std::nullopt, 45.0, 20.0},
                                {40.0, 30.0, 50.0, std::nullopt, 25.0},
                                {std::nullopt, 45.0, 35.0, 40.0, 30.0}};
  std::vector<TaskFailure> failures;
  double fast_wait_s = 1;
  double slow_factor = 1.5;
  double lambda_factor = 2;
  double duration_s = 3600;
  // As the experiment kind's defaults: the per-(robot, task) rates and times are left to
  // derive_task_defaults.
  behavior::AllianceConfig alliance = [] {
    behavior::AllianceConfig a;
    a.delta_fast = a.delta_slow = a.phi_s = a.psi_s = a.lambda_s = {};
    return a;
  }();
};

struct TasksResult {
  std::optional<double> makespan_s;  // all tasks done; none if not by duration_s
  int tasks_done = 0;
  // Robot-seconds with no active task before the makespan, or the end; dead robots
  // excluded from their death on.
  double idle_s = 0;
  // Time spent on a task by robots other than the one that completed it.
  double redundant_work_s = 0;
  // Activations of a task that another robot had already worked on.
  std::uint64_t reallocations = 0;
  std::uint64_t activations = 0, acquiescences = 0;
  // optimal_makespan of the durations (none beyond its size limit), and makespan_s over it.
  std::optional<double> optimal_makespan_s, ratio_to_optimal;
  // Robots whose controller ran the event-driven path to the end (AllianceParams::
  // event_driven, where the medium and sensing say when inputs change); the others ran
  // every update, the reference path (0 when event_driven is false).
  std::uint64_t event_driven_robots = 0;
  MediumStats medium;
  std::uint64_t kernel_events = 0;
  double simulated_s = 0;
};

// Runs the scenario; `observer` (may be null) hears it as it happens; `progress` (may
// be null) shows the simulated time on a terminal (des/progress.hpp).
TasksResult run_alliance_tasks(const TasksConfig& cfg, std::uint64_t seed, std::uint64_t run,
                               ScenarioObserver* observer = nullptr,
                               des::ProgressLine* progress = nullptr);

// The documented default rule for the per-(robot, task) parameters of `robot` that the
// configuration leaves to be derived (cfg.alliance's per-set values left at their
// default), written into p.sets[0..tasks):
//   delta_fast_ij = theta_ij / (fast_wait_s x d_ij / dmin_j)   the fastest capable robot
//                   becomes impatient after fast_wait_s, a robot k times slower after k x;
//   phi_ij        = slow_factor x dmax_j                       patience with any performer:
//                   a little longer than the slowest capable robot needs;
//   delta_slow_ij = theta_ij / phi_ij                          so a stalled performer is
//                   taken over about phi after it started;
//   psi_ij        = d_ij                                        defend the task for as long
//                   as it should take;
//   lambda_ij     = lambda_factor x d_ij                        give up at twice that.
// (dmin_j, dmax_j: fastest and slowest capable robot on task j.) Robots that cannot do
// a task get the same values (they never use them). The derived rates are multiplied by
// `rate_factor` (the robot's alliance.rate_spread factor, behavior::rate_factor_of).
void derive_task_defaults(const TasksConfig& c, std::size_t robot, std::size_t tasks,
                          behavior::AllianceParams& p, double rate_factor = 1.0);

// The exact minimum makespan of assigning every task to one robot that can do it (each
// robot works its tasks one after another), by exhaustive search; nullopt if some task
// cannot be done or the instance is larger than `max_robots` x `max_tasks`.
std::optional<double> optimal_makespan(const DurationMatrix& d, std::size_t max_robots = 4,
                                       std::size_t max_tasks = 8);

}  // namespace gremlins::mission
