#include "world/geometry.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace gremlins::world {
namespace {

TEST(Geometry, ComposeAndRelativeAreInverse) {
  const Pose parent{{1, 2}, 0.7}, child{{-0.1, 0.05}, -2.9};
  const Pose w = compose(parent, child);
  const Pose back = relative(parent, w);
  EXPECT_NEAR(back.p.x, child.p.x, 1e-12);
  EXPECT_NEAR(back.p.y, child.p.y, 1e-12);
  EXPECT_NEAR(back.theta, child.theta, 1e-12);
}

TEST(Geometry, WrapAngleIsInHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(-std::numbers::pi), std::numbers::pi);
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-12);
}

TEST(Geometry, SegmentsIntersectAndDistance) {
  EXPECT_TRUE(segments_intersect({0, 0}, {1, 1}, {0, 1}, {1, 0}));
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 0}, {0, 1}, {1, 1}));
  EXPECT_DOUBLE_EQ(segment_segment_distance({0, 0}, {1, 0}, {0, 1}, {1, 1}), 1);
  EXPECT_DOUBLE_EQ(point_segment_distance({2, 1}, {0, 0}, {1, 0}), std::sqrt(2.0));
}

}  // namespace
}  // namespace gremlins::world
