#include "world/arena.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gremlins::world {
namespace {

constexpr double kPitch = 0.10;  // FootprintParams{}.pitch_m()

TEST(Arena, ThesisSizeForThreeRobotsAndScaledForMore) {
  EXPECT_DOUBLE_EQ(Arena({}, 3, kPitch).side(), 1.524);
  EXPECT_NEAR(Arena({}, 50, kPitch).side(), std::sqrt(38.7096), 1e-12);
  // Same density as the thesis's 3 robots in 5' x 5' where the chain fits.
  EXPECT_NEAR(std::pow(Arena({}, 40, kPitch).side(), 2) / 40, 1.524 * 1.524 / 3, 1e-12);
}

TEST(Arena, DeepEnoughForTheWholeChain) {
  // 100 robots: 8.8 m at the thesis's density, but the chain is 100 x 0.1 m long.
  EXPECT_NEAR(Arena({}, 100, kPitch).side(), 100 * kPitch + 1.0, 1e-12);
  EXPECT_NEAR(Arena({}, 1000, kPitch).side(), 1000 * kPitch + 1.0, 1e-9);
  ArenaParams density_only;
  density_only.chain_margin_m = -1;
  EXPECT_NEAR(Arena(density_only, 100, kPitch).side(), std::sqrt(77.4192), 1e-12);
}

TEST(Arena, WallAndRiserDistances) {
  const Arena a({}, 3, kPitch);
  EXPECT_DOUBLE_EQ(a.wall_distance(Vec2{0.2, 0.7}), 0.2);
  EXPECT_DOUBLE_EQ(a.riser_distance({1.4, 0.762}), 1.524 - 1.4);
  EXPECT_TRUE(a.on_riser({1.5, 0.762}));
  EXPECT_FALSE(a.on_riser({1.5, 0.2}));  // beside the 0.5 m wide staircase
  EXPECT_GT(a.riser_distance({1.5, 0.2}), 0.3);
}

}  // namespace
}  // namespace gremlins::world
