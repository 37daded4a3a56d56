#include "world/motion_segment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace gremlins::world {
namespace {

// Fourth-order Runge-Kutta of x' = v cos th, y' = v sin th, th' = omega.
Pose integrate(Pose p, double v, double w, double T, int n) {
  const double h = T / n;
  auto f = [&](const Pose& q) { return Pose{{v * std::cos(q.theta), v * std::sin(q.theta)}, w}; };
  auto add = [](const Pose& a, const Pose& d, double s) {
    return Pose{a.p + d.p * s, a.theta + d.theta * s};
  };
  for (int i = 0; i < n; ++i) {
    const Pose k1 = f(p), k2 = f(add(p, k1, h / 2)), k3 = f(add(p, k2, h / 2)),
               k4 = f(add(p, k3, h));
    p = Pose{p.p + (k1.p + k2.p * 2 + k3.p * 2 + k4.p) * (h / 6),
             p.theta + (k1.theta + 2 * k2.theta + 2 * k3.theta + k4.theta) * (h / 6)};
  }
  return p;
}

TEST(MotionSegment, ArcMatchesNumericalIntegration) {
  const double cases[][2] = {{0.15, 0.0}, {0.15, 0.7}, {-0.1, -2.0}, {0.0, 3.4}, {0.1, 1e-8}};
  for (const auto& c : cases) {
    const MotionSegment s{{{0.3, 0.4}, 0.8}, 2.0, c[0], c[1]};
    for (double T : {0.1, 1.0, 7.5}) {
      const Pose a = s.pose_at(2.0 + T);
      const Pose b = integrate(s.start, c[0], c[1], T, 20000);
      EXPECT_NEAR(a.p.x, b.p.x, 1e-9) << c[0] << " " << c[1] << " " << T;
      EXPECT_NEAR(a.p.y, b.p.y, 1e-9);
      EXPECT_NEAR(wrap_angle(a.theta - b.theta), 0, 1e-9);
    }
  }
}

TEST(MotionSegment, TurnInPlaceKeepsPosition) {
  const MotionSegment s{{{1, 1}, 0}, 0, 0, 2.0};
  const Pose p = s.pose_at(std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(p.p.x, 1);
  EXPECT_DOUBLE_EQ(p.p.y, 1);
  EXPECT_NEAR(p.theta, std::numbers::pi / 2, 1e-12);
}

TEST(MotionSegment, AccurateOnBothSidesOfTheSeriesSwitch) {
  // omega s / 2 = 1e-4 is where sinc switches to its series; compare with the arc formula
  // in long double (its cancellation costs ~1e-16 relative there, not 1e-12 as in double).
  for (double w : {1.9999e-4, 2.0001e-4, 3e-9}) {
    const MotionSegment s{{{0, 0}, 0.3}, 0, 0.2, w};
    const long double r = 0.2L / w, th0 = 0.3L, th1 = 0.3L + w;
    const long double x = r * (sinl(th1) - sinl(th0)), y = r * (cosl(th0) - cosl(th1));
    EXPECT_NEAR(s.pose_at(1).p.x, static_cast<double>(x), w > 1e-6 ? 1e-15 : 1e-9) << w;
    EXPECT_NEAR(s.pose_at(1).p.y, static_cast<double>(y), w > 1e-6 ? 1e-15 : 1e-9) << w;
  }
}

TEST(MotionSegment, PointVelocityMatchesFiniteDifference) {
  const MotionSegment s{{{0, 0}, 0.2}, 0, 0.12, 1.3};
  const Vec2 local{0.06, 0.05};
  const double t = 0.7, h = 1e-6;
  const Vec2 d = (s.pose_at(t + h).to_world(local) - s.pose_at(t - h).to_world(local)) * (0.5 / h);
  const Vec2 v = s.point_velocity(t, local);
  EXPECT_NEAR(v.x, d.x, 1e-7);
  EXPECT_NEAR(v.y, d.y, 1e-7);
  EXPECT_LE(norm(v), s.speed_bound(norm(local)) + 1e-12);
}

TEST(MotionSegment, ARestingSegmentKeepsItsStartPoseWrapped) {
  // The shortcut at rest gives what the closed form gives: the start, heading wrapped.
  const MotionSegment s{{{0.3, 0.4}, 3 * std::numbers::pi / 2}, 1, 0, 0};
  ASSERT_FALSE(s.moving());
  const Pose p = s.pose_at(7.5);
  EXPECT_EQ(p.p.x, 0.3);
  EXPECT_EQ(p.p.y, 0.4);
  EXPECT_NEAR(p.theta, -std::numbers::pi / 2, 1e-12);
  const MotionSegment moving{s.start, 1, 0, 1e-9};
  EXPECT_NEAR(moving.pose_at(7.5).theta, p.theta, 1e-8);
}

}  // namespace
}  // namespace gremlins::world
