#pragma once
// Kind "alliance-tasks": Parker's setting for plain ALLIANCE. N robots, M independent
// tasks, durations_s[i][j] the time robot i needs for task j (null: it cannot do it);
// optional robot failures at given times. Every task is a behaviour set of its own (no
// classes); robot i's sensory feedback for task j is "j is not done and i can do it".
// A robot works on a task for its duration unless it gives it up (its progress is then
// lost: simplification) or dies. The medium and ALLIANCE parameters are those of every
// ALLIANCE experiment (alliance_params.hpp, alliance_world.hpp); the per-(robot, task)
// rates and times default to values derived from the durations (alliance_tasks.cpp,
// derive_defaults, and the README give the rule).
// Metrics: makespan_s (all tasks done; null if not by duration_s), tasks_done, idle_s
// (robot-seconds with no active task before the makespan, or the end; dead robots
// excluded from their death on), redundant_work_s (time spent on a task by robots other
// than the one that completed it), reallocations (activations of a task that another
// robot had already worked on), activations, acquiescences, optimal_makespan_s (exact
// optimum without failures for up to 4 robots x 8 tasks, null beyond), ratio_to_optimal.

#include <memory>
#include <optional>
#include <vector>

#include "sim/experiment.hpp"

namespace gremlins::sim {

std::unique_ptr<ExperimentKind> make_alliance_tasks_experiment();

// The exact minimum makespan of assigning every task to one robot that can do it (each
// robot works its tasks one after another), by exhaustive search; nullopt if some task
// cannot be done or the instance is larger than `max_robots` x `max_tasks`.
std::optional<double> optimal_makespan(const std::vector<std::vector<std::optional<double>>>& d,
                                       std::size_t max_robots = 4, std::size_t max_tasks = 8);

}  // namespace gremlins::sim
