#include "world/staircase.hpp"

#include <gtest/gtest.h>

namespace gremlins::world {
namespace {

TEST(Staircase, ThesisGeometryByDefault) {
  const Staircase s;
  EXPECT_EQ(s.count(), 3);
  EXPECT_DOUBLE_EQ(s.face_x(1), 0.10);
  EXPECT_DOUBLE_EQ(s.face_x(3), 0.50);
  EXPECT_DOUBLE_EQ(s.level_z(0), 0.0);
  EXPECT_DOUBLE_EQ(s.level_z(3), 0.60);
}

TEST(Staircase, PointOnAFaceIsStillInFrontOfIt) {
  const Staircase s;
  EXPECT_EQ(s.level_under(0.0), 0);
  EXPECT_EQ(s.level_under(0.10), 0);
  EXPECT_EQ(s.level_under(0.1001), 1);
  EXPECT_EQ(s.level_under(0.35), 2);
  EXPECT_EQ(s.level_under(5.0), 3);  // the top tread extends forever
}

TEST(Staircase, CustomFlight) {
  const Staircase s({.count = 5, .rise_m = 0.1, .tread_m = 0.3, .first_face_m = 0.5});
  EXPECT_DOUBLE_EQ(s.face_x(2), 0.8);
  EXPECT_DOUBLE_EQ(s.level_z(5), 0.5);
  EXPECT_EQ(s.level_under(0.81), 2);
}

}  // namespace
}  // namespace gremlins::world
