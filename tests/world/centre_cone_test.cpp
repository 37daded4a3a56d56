#include "world/centre_cone.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "world/motion_segment.hpp"
#include "world/optics.hpp"

namespace gremlins::world {
namespace {

constexpr double kPi = std::numbers::pi;

// The element's own cone test (optics.hpp's linear edge margins, occlusion and range aside).
bool in_cone(const Pose& body, const OpticalElement& el, Vec2 p) {
  const Frame f(body);
  const Vec2 d = p - f.to_world(el.p);
  return dot(d, f.rot(el.n1)) > 0 && dot(d, f.rot(el.n2)) > 0;
}

TEST(CentreCone, SignIsConeMembershipOnRandomPoints) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  const OpticalArray a;
  const double rho = a.params().ring_radius_m;
  int inside = 0;
  for (int i = 0; i < 20000; ++i) {
    const Pose body{{u(rng), u(rng)}, 2 * kPi * (u(rng) - 0.5)};
    const int which = static_cast<int>(u(rng) * 21);
    const OpticalElement& el = which < 16   ? a.led(which)
                               : which < 20 ? a.receiver(which - 16)
                                            : a.fine_led();
    const ConeShape cone(el.half_angle, rho);
    const Vec2 p = body.p + unit(2 * kPi * u(rng)) * (0.05 + 1.5 * u(rng));
    const CentreCone c = centre_cone(body, el.axis, cone, p);
    ASSERT_TRUE(c.regular);
    const bool member = in_cone(body, el, p);
    if (std::abs(c.margin) > 1e-12) {
      ASSERT_EQ(c.margin > 0, member) << i;
    }
    inside += member;
  }
  EXPECT_GT(inside, 1000);
}

TEST(CentreCone, HalfAngleFromTheCentreByTheLawOfSines) {
  // rho = 0.04, h = 45 deg, D = 0.5: beta* = 45 deg - asin(0.04 sin 45 deg / 0.5).
  const ConeShape cone(kPi / 4, 0.04);
  EXPECT_NEAR(centre_half_angle(0.5, cone), kPi / 4 - std::asin(0.04 * std::sin(kPi / 4) / 0.5),
              1e-15);
  // The edge point at that bearing lies on the element's cone edge.
  const double b = centre_half_angle(0.5, cone);
  const Vec2 p = unit(b) * 0.5 - Vec2{0.04, 0};
  EXPECT_NEAR(std::atan2(p.y, p.x), kPi / 4, 1e-12);
}

// The margin may not change sign before its safe time, for random motions of both bodies.
TEST(CentreCone, SafeTimeIsALowerBoundAlongRandomMotions) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  const OpticalArray a;
  const double rho = a.params().ring_radius_m;
  int binding = 0;
  for (int i = 0; i < 3000; ++i) {
    const OpticalElement& el = i % 3 == 0 ? a.receiver(i % 4) : a.led(i % 16);
    const ConeShape cone(el.half_angle, rho);
    const MotionSegment x{
        {{0.5, 0.5}, 2 * kPi * u(rng)}, 0, i % 2 ? 0.0 : 0.16 * u(rng), 4 * (u(rng) - 0.5)};
    // P on another body's ring, that body moving too (or at rest).
    const bool rest = i % 5 == 0;
    const MotionSegment y{{{0.5 + 1.2 * (u(rng) - 0.5), 0.5 + 1.2 * (u(rng) - 0.5)}, 0},
                          0,
                          rest ? 0.0 : 0.16 * u(rng),
                          rest ? 0.0 : 4 * (u(rng) - 0.5)};
    const Vec2 local = unit(2 * kPi * u(rng)) * rho;
    const Pose y0 = y.pose_at(0);
    if (norm(y0.p - x.start.p) < 0.12) continue;
    const CentreCone c0 = centre_cone(x.start, el.axis, cone, y0.to_world(local));
    const double rel = x.speed_bound(0) + y.speed_bound(rho);
    const double safe = centre_cone_safe_time(c0, cone, std::abs(x.omega), rel, -x.omega);
    const double end = std::min(safe, 3.0);
    for (double t = 0; t <= end * (1 - 1e-9); t += end / 400) {
      const Pose xt = x.pose_at(t), yt = y.pose_at(t);
      const CentreCone ct = centre_cone(xt, el.axis, cone, yt.to_world(local));
      ASSERT_EQ(ct.margin > 0, c0.margin > 0) << "case " << i << " at " << t << " of " << safe;
    }
    binding += safe < 3.0;
  }
  EXPECT_GT(binding, 500);
}

TEST(CentreCone, TurnInPlaceAgainstARestingPointIsExact) {
  // Receiver (45 deg) turning in place at 2 rad/s; the point at rest 0.8 m away. The safe
  // time is the crossing time itself, in each of the four cases.
  const OpticalArray a;
  const ConeShape cone(a.receiver(0).half_angle, a.params().ring_radius_m);
  const Vec2 p{1.3, 0.5};
  for (double omega : {2.0, -2.0})
    for (double theta0 : {0.1, 0.6, 2.0, -1.0}) {
      const MotionSegment x{{{0.5, 0.5}, theta0}, 0, 0, omega};
      const CentreCone c0 = centre_cone(x.start, 0, cone, p);
      const double safe = centre_cone_safe_time(c0, cone, 2.0, 0, -omega);
      // Brute force: first sign change sampled every 10 us.
      double bf = 0;
      for (double t = 1e-5; t < 4; t += 1e-5)
        if ((centre_cone(x.pose_at(t), 0, cone, p).margin > 0) != (c0.margin > 0)) {
          bf = t;
          break;
        }
      EXPECT_NEAR(safe, bf, 1e-5) << omega << " " << theta0;
      EXPECT_LE(safe, bf);
    }
}

}  // namespace
}  // namespace gremlins::world
