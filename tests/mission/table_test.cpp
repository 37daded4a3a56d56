#include "mission/table.hpp"

#include <gtest/gtest.h>

#include "mission/result.hpp"

namespace gremlins::mission {
namespace {

TEST(MissionTable, TheDockingClassHoldsTheFiveSetsInOrderAsTaskOne) {
  const behavior::TaskTable t = mission_table();
  EXPECT_EQ(t.set_count(), kSets);
  for (behavior::SetId s = kDetermine; s <= kPerform; ++s) {
    EXPECT_TRUE(in_docking_class(s));
    EXPECT_EQ(t.task_of(s), kDockingTask) << int(s);
  }
  for (const behavior::SetId s : {kLeaderSet, kMethodical, kWander}) {
    EXPECT_FALSE(in_docking_class(s));
    EXPECT_NE(t.task_of(s), kDockingTask);
  }
  EXPECT_EQ(t.class_of_task(kDockingTask), 0);
  EXPECT_EQ(t.entry(kDockingTask), kDetermine);
}

TEST(FaultEvents, EveryKindHasItsDocumentedName) {
  EXPECT_STREQ(fault_event_name(FaultEventKind::died), "died");
  EXPECT_STREQ(fault_event_name(FaultEventKind::brown_out), "brown-out");
  EXPECT_STREQ(fault_event_name(FaultEventKind::deaf), "deaf");
  EXPECT_STREQ(fault_event_name(FaultEventKind::hearing), "hearing");
  EXPECT_STREQ(fault_event_name(FaultEventKind::not_applied), "not_applied");
  EXPECT_STREQ(fault_event_name(FaultEventKind::new_docking_leader), "new_docking_leader");
  EXPECT_STREQ(fault_event_name(FaultEventKind::rear_blocked), "rear_blocked");
}

}  // namespace
}  // namespace gremlins::mission
