#include "mission/sensor_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace gremlins::mission {
namespace {

robot::IrNoiseParams noise(double miss, double false_rate) {
  robot::IrNoiseParams p;
  p.miss_probability = miss;
  p.false_rate_per_s = false_rate;
  return p;
}

TEST(LatchReceivers, WithoutNoiseTheLatchShowsExactlyWhatIsSeen) {
  des::Engine rng(1);
  const auto p = noise(0, 0);
  for (const std::uint8_t seen : {0x00, 0x01, 0x5a, 0xff}) {
    EXPECT_EQ(latch_receivers(seen, 0.05, p, rng), seen & ((1u << robot::IrLatch::kReceivers) - 1));
  }
}

TEST(LatchReceivers, ASeenBeamIsMissedOnlyIfEveryIntervalOfTheWindowMissed) {
  // miss 0.5 per detection interval: a window of k intervals misses with 0.5^k.
  auto p = noise(0.5, 0);
  des::Engine rng(7);
  const int reads = 20000;
  for (const int k : {1, 3}) {
    int missed = 0;
    for (int i = 0; i < reads; ++i)
      missed += (latch_receivers(0x01, k * p.detection_interval_s, p, rng) & 1) == 0;
    const double expect = std::pow(0.5, k);
    const double sd = std::sqrt(expect * (1 - expect) / reads);
    EXPECT_NEAR(missed / static_cast<double>(reads), expect, 5 * sd) << k << " intervals";
  }
}

TEST(LatchReceivers, FalseDetectionsFollowThePoissonRate) {
  const auto p = noise(0, 2.0);  // 2 per second per receiver
  des::Engine rng(3);
  const double window = 0.1;
  const int reads = 20000;
  int latched = 0;
  for (int i = 0; i < reads; ++i) latched += latch_receivers(0x00, window, p, rng) & 1;
  const double expect = 1 - std::exp(-2.0 * window);
  const double sd = std::sqrt(expect * (1 - expect) / reads);
  EXPECT_NEAR(latched / static_cast<double>(reads), expect, 5 * sd);
}

TEST(EstimateLeader, WithoutNoiseItIsTheLeaderInTheRobotsFrame) {
  des::Engine rng(1);
  const world::Pose me{{1, 1}, std::numbers::pi / 2};  // facing +y
  const world::Pose leader{{1, 2}, std::numbers::pi};  // 1 m ahead, facing -x
  const auto r = estimate_leader(me, leader, 0, 0, rng);
  EXPECT_NEAR(r.x, 1, 1e-12);  // ahead
  EXPECT_NEAR(r.y, 0, 1e-12);
  EXPECT_NEAR(r.theta, std::numbers::pi / 2, 1e-12);
}

TEST(EstimateLeader, ThePositionNoiseHasTheConfiguredSpread) {
  des::Engine rng(11);
  const world::Pose me{{0, 0}, 0}, leader{{1, 0}, 0};
  const int n = 20000;
  double sx = 0, sxx = 0;
  for (int i = 0; i < n; ++i) {
    const double x = estimate_leader(me, leader, 0.01, 0.02, rng).x - 1;
    sx += x;
    sxx += x * x;
  }
  const double mean = sx / n, sd = std::sqrt(sxx / n - mean * mean);
  EXPECT_NEAR(mean, 0, 5 * 0.01 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.01, 0.0005);
}

TEST(WrapAngle, StaysWithinHalfATurn) {
  for (const double a : {-7.0, -3.2, 0.0, 3.2, 7.0, 100.0}) {
    const double w = wrap_angle(a);
    EXPECT_LE(std::abs(w), std::numbers::pi + 1e-12);
    EXPECT_NEAR(std::remainder(w - a, 2 * std::numbers::pi), 0, 1e-9);
  }
}

}  // namespace
}  // namespace gremlins::mission
