#include "behavior/navigate_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "mission_fakes.hpp"

namespace gremlins::behavior {
namespace {

using testing::Harness;
constexpr double kPi = std::numbers::pi;

double wrap(double a) {
  return std::remainder(a, 2 * kPi);
}
double deg(double d) {
  return d * kPi / 180;
}

// A kinematic stand-in for the world around the fake: the leader sits at the origin facing
// +x; the robot moves as the set commands it (0.1 m/s, 1 rad/s), its encoders read the
// path with a scale error (slip), and the receivers see the leader by the cones of
// world_params.hpp (quadrants +-48.75 deg, fine LED +-10 deg and 0.6 m, receivers
// +-45 deg, ring LEDs 1.2 m). A 1 ms ticker updates the fake's fields.
struct Kinematics {
  Kinematics(Harness& harness, double x0, double y0, double th0)
      : h(harness), x(x0), y(y0), th(th0) {}
  Harness& h;
  double x, y, th;
  double odo_scale = 1.02;
  std::uint8_t lit = kAllQuadrants;
  bool fine = false;
  double v = 0, w = 0, left = 0;  // current motion and what is left of it [m or rad]
  bool open = false;              // forward(): no target
  std::size_t seen = 0;           // log entries processed
  double path = 0;
  std::string trace;  // the commands with the pose, for failure messages

  std::uint8_t visible() const {
    const double d = std::hypot(x, y), phi = std::atan2(y, x);
    bool on = false;
    if (fine) {
      on = d <= 0.6 && std::abs(wrap(phi - kPi)) < deg(10);
    } else if (d <= 1.2) {
      const double q = deg(48.75);
      on = ((lit & kFront) && std::abs(phi) < q) ||
           ((lit & kRear) && std::abs(wrap(phi - kPi)) < q) ||
           ((lit & kPort) && std::abs(wrap(phi - kPi / 2)) < q) ||
           ((lit & kStarboard) && std::abs(wrap(phi + kPi / 2)) < q);
    }
    if (!on) return 0;
    const double psi = wrap(std::atan2(-y, -x) - th);  // the leader in the robot's frame
    std::uint8_t m = 0;
    const double axes[4] = {0, kPi, kPi / 2, -kPi / 2};
    for (int r = 0; r < 4; ++r)
      if (std::abs(wrap(psi - axes[r])) < deg(45)) m |= static_cast<std::uint8_t>(1 << r);
    return m;
  }

  void tick() {
    auto& log = h.world.log;
    for (; seen < log.size(); ++seen) {
      const auto& c = log[seen];
      trace += std::string(1, c.what) + "(" + std::to_string(c.amount) + "," +
               std::to_string(c.arg) + ")@" + std::to_string(h.sim.now().to_seconds()) + "[" +
               std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(th) + "] ";
      switch (c.what) {
        case 'd':
          v = c.amount >= 0 ? 0.1 : -0.1, w = 0, left = std::abs(c.amount), open = false;
          break;
        case 't':
          w = c.amount >= 0 ? 1.0 : -1.0, v = 0, left = std::abs(c.amount), open = false;
          break;
        case 'f':
          v = 0.1, w = 0, open = true;
          break;
        case 'h':
          v = w = 0, open = false;
          break;
        case 'r':
          if (c.req == MissionRequest::quadrants)
            lit = static_cast<std::uint8_t>(c.arg), fine = false;
          if (c.req == MissionRequest::fine_led) lit = 0, fine = true;
          if (c.req == MissionRequest::abort) lit = kAllQuadrants, fine = false;
          break;
        default:
          break;
      }
    }
    const double dt = 1e-3;
    if (v != 0 || w != 0) {
      double step = (v != 0 ? std::abs(v) : std::abs(w)) * dt;
      bool done = false;
      if (!open && step >= left) step = left, done = true;
      if (!open) left -= step;
      if (v != 0) {
        const double s = v > 0 ? step : -step;
        x += s * std::cos(th), y += s * std::sin(th);
        path += step;
      } else {
        th = wrap(th + (w > 0 ? step : -step));
        path += step * h.world.track / 2;
      }
      if (done) {
        v = w = 0;
        h.set->motion_done();
      }
    }
    h.world.odometer = path * odo_scale;
    h.world.visible = visible();
    if (!h.end) h.sim.schedule(des::Time::from_seconds(1e-3), [this] { tick(); });
  }

  // Runs the set to its end (or limit_s); false if it did not end.
  bool run(double limit_s) {
    while (!h.end && h.sim.now() < des::Time::from_seconds(limit_s) && h.sim.step()) {
    }
    return h.end.has_value();
  }
};

struct Case {
  std::uint8_t side;
  double x, y, th;
};

class NavigateSweepFrom : public ::testing::TestWithParam<Case> {};

TEST_P(NavigateSweepFrom, EndsBehindTheLeaderOnItsCentreLineFacingIt) {
  const Case c = GetParam();
  Harness h(static_cast<NavigateSweep*>(nullptr));
  h.mem.side = c.side;
  Kinematics k{h, c.x, c.y, c.th};
  k.tick();
  h.start();
  ASSERT_TRUE(k.run(300)) << "did not end";
  EXPECT_EQ(*h.end, EndCause::completed) << k.trace;
  // The approach start: behind the leader, within the 2 cm taper of its centre line,
  // facing it within the fine beam, the fine LED lit.
  EXPECT_LT(k.x, -0.1);
  EXPECT_LT(std::abs(k.y), 0.02) << "x " << k.x;
  EXPECT_LT(std::abs(wrap(k.th)), deg(5));
  EXPECT_TRUE(k.fine);
  EXPECT_EQ(h.world.requests().back().req, MissionRequest::fine_led);
}

INSTANTIATE_TEST_SUITE_P(
    Sides, NavigateSweepFrom,
    ::testing::Values(Case{kStarboard, 0.05, -0.4, 2.0}, Case{kStarboard, -0.15, -0.3, 0.3},
                      Case{kPort, 0.1, 0.35, -1.0}, Case{kPort, -0.1, 0.5, 3.0},
                      Case{kRear, -0.5, 0.1, 0.5}, Case{kRear, -0.35, -0.2, -2.5},
                      Case{kFront, 0.4, 0.05, 1.0}, Case{kFront, 0.5, -0.2, -2.0}),
    [](const ::testing::TestParamInfo<Case>& i) {
      const char* n = i.param.side == kFront  ? "front"
                      : i.param.side == kRear ? "rear"
                      : i.param.side == kPort ? "port"
                                              : "starboard";
      return std::string(n) + std::to_string(i.index);
    });

TEST(NavigateSweep, ThePortSideIsTheStarboardProcedureMirrored) {
  Harness h(static_cast<NavigateSweep*>(nullptr));
  h.mem.side = kPort;
  Kinematics k{h, 0.0, 0.4, 0.0};
  k.tick();
  h.start();
  ASSERT_TRUE(k.run(300));
  ASSERT_EQ(*h.end, EndCause::completed);
  // The first request lights the port quadrant, the turn into the sweep is to the left.
  const auto r = h.world.requests();
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].req, MissionRequest::quadrants);
  EXPECT_EQ(r[0].arg, kPort);
  EXPECT_EQ(r[1].req, MissionRequest::fine_led);
  bool left_turn = false;
  for (const auto& c : h.world.log)
    if (c.what == 't' && std::abs(c.amount - kPi / 2) < 1e-9) left_turn = true;
  EXPECT_TRUE(left_turn);
}

TEST(NavigateSweep, SolveRecoversDistanceAndHeadingFromTheChord) {
  const double beta = deg(48.75);
  // Square on: the chord 0.3 m behind the leader, the robot turned a quarter to face it.
  auto r = NavigateSweep::solve(2 * 0.3 * std::tan(beta), kPi / 2, kRear, beta);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->x, 0.3, 1e-6);
  EXPECT_NEAR(r->theta, 0, 1e-6);
  // Seen in its starboard quadrant instead: the starboard axis points back at the robot,
  // so the leader heads a quarter turn to the robot's right.
  r = NavigateSweep::solve(2 * 0.3 * std::tan(beta), kPi / 2, kStarboard, beta);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->theta, -kPi / 2, 1e-6);
  // An impossible chord (seen under more than 2 beta from any distance) has no solution.
  EXPECT_FALSE(NavigateSweep::solve(0, kPi / 2, kRear, beta));
}

TEST(NavigateSweep, AMissedBeamFailsTheSetAndReleasesTheLeader) {
  Harness h(static_cast<NavigateSweep*>(nullptr));
  h.mem.side = kStarboard;
  // Out of every cone's range: the face spin ends without an arc.
  Kinematics k{h, 0.0, -2.0, 0.0};
  k.tick();
  h.start();
  ASSERT_TRUE(k.run(300));
  EXPECT_EQ(*h.end, EndCause::failed);
  EXPECT_EQ(h.world.requests().back().req, MissionRequest::abort);
}

TEST(NavigateSweep, AContactFailsTheSet) {
  Harness h(static_cast<NavigateSweep*>(nullptr));
  h.mem.side = kRear;
  Kinematics k{h, -0.4, 0.0, 0.0};
  k.tick();
  h.start();
  while (h.sim.step() && h.sim.now() < des::Time::from_seconds(1)) {
  }
  ASSERT_FALSE(h.end);
  h.set->contact();
  ASSERT_TRUE(h.end);
  EXPECT_EQ(*h.end, EndCause::failed);
  EXPECT_EQ(h.world.requests().back().req, MissionRequest::abort);
}

}  // namespace
}  // namespace gremlins::behavior
