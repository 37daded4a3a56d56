#include "mission/class_occupancy.hpp"

#include <gtest/gtest.h>

namespace gremlins::mission {
namespace {

des::Time at(double s) {
  return des::Time::from_seconds(s);
}

TEST(ClassOccupancy, CountsRobotsInTheClassAndTheMostAtOnce) {
  ClassOccupancy c;
  EXPECT_EQ(c.in_class(), 0);
  EXPECT_EQ(c.max_in_class(), 0);
  c.enter(at(1));
  c.enter(at(2));
  c.enter(at(3));
  EXPECT_EQ(c.in_class(), 3);
  c.leave(at(4));
  c.leave(at(5));
  c.enter(at(6));
  EXPECT_EQ(c.in_class(), 2);
  EXPECT_EQ(c.max_in_class(), 3);
}

TEST(ClassOccupancy, OneRobotAloneIsNoOverlap) {
  ClassOccupancy c;
  c.enter(at(1));
  c.leave(at(9));
  c.enter(at(10));
  c.finish(at(20));
  EXPECT_EQ(c.overlap(), des::Time::zero());
  EXPECT_EQ(c.max_overlap_s(), 0);
  EXPECT_EQ(c.max_in_class(), 1);
}

TEST(ClassOccupancy, OverlapRunsFromTheSecondEntryUntilBelowTwo) {
  ClassOccupancy c;
  c.enter(at(1));
  c.enter(at(2));  // overlap opens
  c.enter(at(3));  // still the same stretch
  c.leave(at(4));
  c.leave(at(6));   // closes: 4 s
  c.enter(at(10));  // opens again
  c.leave(at(11));  // closes: 1 s
  c.leave(at(12));
  EXPECT_EQ(c.in_class(), 0);
  EXPECT_EQ(c.overlap(), at(5));
  EXPECT_DOUBLE_EQ(c.max_overlap_s(), 4);
}

TEST(ClassOccupancy, FinishCountsAnOpenOverlapUpToTheEnd) {
  ClassOccupancy c;
  c.enter(at(0));
  c.enter(at(1.5));
  c.finish(at(4));
  EXPECT_EQ(c.overlap(), at(2.5));
  EXPECT_DOUBLE_EQ(c.max_overlap_s(), 2.5);
  ClassOccupancy closed;
  closed.enter(at(0));
  closed.enter(at(1));
  closed.leave(at(2));
  closed.finish(at(10));  // one robot left: nothing more
  EXPECT_EQ(closed.overlap(), at(1));
}

TEST(ClassOccupancy, TheLongestStretchIsTheDifferenceOfItsEndsInSeconds) {
  // The total is summed in nanoseconds; the longest stretch is end.to_seconds() minus
  // start.to_seconds(), as the mission's docking log has always computed it.
  ClassOccupancy c;
  const des::Time a = des::Time::ns(123'456'789'123), b = des::Time::ns(987'654'321'987);
  c.enter(a - des::Time::s(1));
  c.enter(a);
  c.leave(b);
  EXPECT_EQ(c.overlap(), b - a);
  EXPECT_EQ(c.max_overlap_s(), b.to_seconds() - a.to_seconds());
}

}  // namespace
}  // namespace gremlins::mission
