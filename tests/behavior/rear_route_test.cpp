#include "behavior/rear_route.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace gremlins::behavior {
namespace {

struct End {
  double x = 0, y = 0, heading = 0;
  double min_side = 1e9;  // smallest |y| in the leader's frame while ahead of its rear
};

// Drives the legs from the origin and reports the end pose and the clearance kept.
End drive(const std::vector<RouteLeg>& legs, const RelativePose& est, double standoff) {
  End e;
  const double c = std::cos(est.theta), s = std::sin(est.theta);
  for (const auto& l : legs) {
    if (l.turn) {
      e.heading += l.amount;
      continue;
    }
    for (int k = 1; k <= 100; ++k) {  // sample the straight leg
      const double px = e.x + l.amount * k / 100 * std::cos(e.heading);
      const double py = e.y + l.amount * k / 100 * std::sin(e.heading);
      const double lx = c * (px - est.x) + s * (py - est.y);
      const double ly = -s * (px - est.x) + c * (py - est.y);
      if (lx > -standoff + 0.06) e.min_side = std::min(e.min_side, std::abs(ly));
    }
    e.x += l.amount * std::cos(e.heading);
    e.y += l.amount * std::sin(e.heading);
  }
  return e;
}

TEST(RearRoute, EndsOnTheCentreLineBehindTheLeaderFacingIt) {
  const double standoff = 0.25, clear = 0.25;
  for (const RelativePose est : {RelativePose{0.6, 0.2, 0.0}, RelativePose{-0.5, 0.1, 3.0},
                                 RelativePose{0.1, -0.7, 1.2}, RelativePose{0.4, 0.0, -2.0}}) {
    const auto legs = rear_route(est, standoff, clear, 0);
    const End e = drive(legs, est, standoff);
    const double c = std::cos(est.theta), s = std::sin(est.theta);
    EXPECT_NEAR(e.x, est.x - c * standoff, 1e-9);
    EXPECT_NEAR(e.y, est.y - s * standoff, 1e-9);
    EXPECT_NEAR(std::remainder(e.heading - est.theta, 2 * std::numbers::pi), 0, 1e-9);
    // Ahead of the leader's rear the route keeps clear of the leader's centre line.
    EXPECT_GE(e.min_side, 0.05) << est.x << " " << est.y;
  }
}

TEST(RearRoute, PassesOnTheSideItIsToldTo) {
  const RelativePose est{-0.6, 0.3, 0.0};
  // The leader 0.6 m behind the robot and 0.3 m to its port, facing the same way: the
  // robot is ahead of the leader, off its starboard side.
  for (const int side : {1, -1}) {
    const auto legs = rear_route(est, 0.25, 0.25, side);
    ASSERT_GE(legs.size(), 4u);
    // The first waypoint is level with the approach point, clearance_m to the chosen side
    // of the leader's centre line (leader frame (-standoff, side x clearance)).
    const double h = legs[0].amount, d = legs[1].amount;
    const double wx = d * std::cos(h), wy = d * std::sin(h);
    EXPECT_NEAR(wx - est.x, -0.25, 1e-9) << side;
    EXPECT_NEAR(wy - est.y, side * 0.25, 1e-9) << side;
  }
}

}  // namespace
}  // namespace gremlins::behavior
