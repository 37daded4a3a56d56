#pragma once
// The mission's ALLIANCE task table (thesis 5.3.1, figure 5.2): three single-set tasks
// (leader, the two find-leader searches) and the docking class of five sets, run in
// order. Set ids are fixed: the sign-boards, the trace and the tests name them.

#include "behavior/task_table.hpp"

namespace gremlins::mission {

constexpr behavior::SetId kLeaderSet = 1, kMethodical = 2, kWander = 3, kDetermine = 4,
                          kNavigate = 5, kApproach = 6, kAlign = 7, kPerform = 8;
constexpr int kSets = 8;
// The docking class's task (the table's first task: its class is class 0); every new
// docking leader starts a new instance of it.
constexpr behavior::TaskId kDockingTask = 1;

behavior::TaskTable mission_table();

// The set is one of the docking class's five.
constexpr bool in_docking_class(behavior::SetId s) {
  return s >= kDetermine && s <= kPerform;
}

}  // namespace gremlins::mission
