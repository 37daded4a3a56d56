#include "behavior/task_table.hpp"

#include <gtest/gtest.h>

namespace gremlins::behavior {
namespace {

TEST(TaskTable, ClassesComeFirstThenSingleSetTasks) {
  const TaskTable t(6, {{"dock", {2, 3, 4}}});
  EXPECT_EQ(t.task_count(), 4);  // the class, then sets 1, 5, 6
  EXPECT_EQ(t.task_of(2), 1);
  EXPECT_EQ(t.task_of(4), 1);
  EXPECT_EQ(t.task_of(1), 2);
  EXPECT_EQ(t.task_of(5), 3);
  EXPECT_EQ(t.task_of(6), 4);
  EXPECT_EQ(t.task_of(kIdle), 0);
  EXPECT_EQ(t.entry(1), 2);
  EXPECT_EQ(t.entry(2), 1);
  EXPECT_EQ(t.class_of(3), 0);
  EXPECT_EQ(t.class_of(5), -1);
  EXPECT_EQ(t.position(4), 2);
  EXPECT_EQ(t.next_in_class(2), 3);
  EXPECT_EQ(t.next_in_class(4), kIdle);
  EXPECT_EQ(t.next_in_class(5), kIdle);
  EXPECT_EQ(t.class_of_task(1), 0);
  EXPECT_EQ(t.class_of_task(3), -1);
}

TEST(TaskTable, RejectsMalformedClasses) {
  EXPECT_THROW(TaskTable(3, {{"empty", {}}}), std::invalid_argument);
  EXPECT_THROW(TaskTable(3, {{"a", {1, 2}}, {"b", {2, 3}}}), std::invalid_argument);
  EXPECT_THROW(TaskTable(3, {{"a", {4}}}), std::invalid_argument);
  EXPECT_THROW(TaskTable(9, {{"big", {1, 2, 3, 4, 5, 6, 7, 8, 9}}}), std::invalid_argument);
  EXPECT_THROW(TaskTable(0, {}), std::invalid_argument);
}

TEST(TaskTable, NamesDefaultAndIdleIsNamed) {
  const TaskTable t(2, {}, {"leader"});
  EXPECT_EQ(t.set_name(kIdle), "idle");
  EXPECT_EQ(t.set_name(1), "leader");
  EXPECT_EQ(t.set_name(2), "set 2");
}

}  // namespace
}  // namespace gremlins::behavior
