#include "mission/table.hpp"

namespace gremlins::mission {

behavior::TaskTable mission_table() {
  return behavior::TaskTable(
      kSets, {{"docking", {kDetermine, kNavigate, kApproach, kAlign, kPerform}}},
      {"leader", "find-leader-methodical", "find-leader-wander", "determine-relative-position",
       "navigate-to-rear", "docking-approach", "docking-align", "perform-dock"});
}

}  // namespace gremlins::mission
