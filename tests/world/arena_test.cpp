#include "world/arena.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gremlins::world {
namespace {

TEST(Arena, ThesisSizeForThreeRobotsAndScaledForMore) {
  EXPECT_DOUBLE_EQ(Arena({}, 3).side(), 1.524);
  EXPECT_NEAR(Arena({}, 100).side(), std::sqrt(77.4192), 1e-12);
  EXPECT_NEAR(Arena({}, 1000).side(), std::sqrt(774.192), 1e-12);
  // Same density as the thesis's 3 robots in 5' x 5'.
  EXPECT_NEAR(std::pow(Arena({}, 500).side(), 2) / 500, 1.524 * 1.524 / 3, 1e-12);
}

TEST(Arena, WallAndRiserDistances) {
  const Arena a({}, 3);
  EXPECT_DOUBLE_EQ(a.wall_distance(Vec2{0.2, 0.7}), 0.2);
  EXPECT_DOUBLE_EQ(a.riser_distance({1.4, 0.762}), 1.524 - 1.4);
  EXPECT_TRUE(a.on_riser({1.5, 0.762}));
  EXPECT_FALSE(a.on_riser({1.5, 0.2}));  // beside the 0.5 m wide staircase
  EXPECT_GT(a.riser_distance({1.5, 0.2}), 0.3);
}

}  // namespace
}  // namespace gremlins::world
