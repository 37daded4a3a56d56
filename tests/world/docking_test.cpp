#include "world/docking.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gremlins::world {
namespace {

struct Dock : ::testing::Test {
  Footprint fp;
  Pose leader{{1, 1}, 0};
  // Follower whose front centre is `gap` behind the rear face and `offset` to port.
  Pose follower(double gap, double offset, double heading = 0) const {
    const Vec2 front = leader.to_world({-0.06 - gap, offset});
    return {front - unit(heading) * 0.06, heading};
  }
};

TEST_F(Dock, AlignedWithinTwoCentimetres) {
  for (double off : {0.0, 0.01, -0.0199, 0.02}) {
    const Alignment a = alignment(fp, follower(5e-4, off), leader);
    EXPECT_TRUE(a.aligned) << off << " " << a.reason;
    EXPECT_NEAR(a.lateral_offset_m, off, 1e-12);
  }
}

TEST_F(Dock, NotAlignedBeyondTwoCentimetres) {
  for (double off : {0.0201, -0.025, 0.04}) {
    const Alignment a = alignment(fp, follower(5e-4, off), leader);
    EXPECT_FALSE(a.aligned) << off;
  }
}

TEST_F(Dock, OneSwitchOnlyWhenTurned) {
  // 5 degrees, front-right corner touching: the far (left) switch is 8 cm * sin 5 deg +
  // 0.5 mm = 7.5 mm behind the plate (> 3 mm travel), the near one 2.2 mm.
  const double h = 5 * M_PI / 180;
  Pose f = follower(0, 0, h);
  // Move back so the nearest front corner just touches.
  f.p = f.p - unit(0) * (0.05 * std::sin(h) + 5e-4);
  const Alignment a = alignment(fp, f, leader);
  EXPECT_FALSE(a.aligned);
  EXPECT_EQ(a.reason, "switches");
  EXPECT_NE(a.left_touching, a.right_touching);
  // 1.5 degrees: the far switch is 8 cm * sin 1.5 deg + 0.5 mm = 2.6 mm behind (< 3 mm).
  const double h2 = 1.5 * M_PI / 180;
  Pose g = follower(0, 0, h2);
  g.p = g.p - unit(0) * (0.05 * std::sin(h2) + 5e-4);
  EXPECT_TRUE(alignment(fp, g, leader).aligned);
}

TEST_F(Dock, TooFarBehind) {
  const Alignment a = alignment(fp, follower(0.01, 0), leader);
  EXPECT_FALSE(a.aligned);
  EXPECT_EQ(a.reason, "switches");
}

}  // namespace
}  // namespace gremlins::world
