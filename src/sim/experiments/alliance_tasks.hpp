#pragma once
// Kind "alliance-tasks": Parker's setting for plain ALLIANCE, the scenario of
// mission/alliance/alliance_tasks.hpp (N robots allocate M independent tasks, robots may
// die). This file's kind adds the schema: the medium and ALLIANCE parameters are those of
// every ALLIANCE experiment (alliance_params.hpp, alliance_world.hpp); the
// per-(robot, task) rates and times default to null, derived from the durations
// (mission::derive_task_defaults and the README give the rule).
// Metrics: makespan_s (all tasks done; null if not by duration_s), tasks_done, idle_s
// (robot-seconds with no active task before the makespan, or the end; dead robots
// excluded from their death on), redundant_work_s (time spent on a task by robots other
// than the one that completed it), reallocations (activations of a task that another
// robot had already worked on), activations, acquiescences, optimal_makespan_s (exact
// optimum without failures for up to 4 robots x 8 tasks, null beyond), ratio_to_optimal.

#include <memory>

#include "sim/experiment.hpp"

namespace gremlins::sim {

std::unique_ptr<ExperimentKind> make_alliance_tasks_experiment();

}  // namespace gremlins::sim
