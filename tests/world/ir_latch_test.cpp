#include "robot/ir_latch.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gremlins::robot {
namespace {

des::Engine rng(int k) {
  return des::RandomStreams(1, 0).stream("latch/" + std::to_string(k));
}

TEST(IrLatch, SetsOnDetectionStaysUntilReset) {
  IrLatch l({1e-3, 0.0, 0.0}, rng(0));
  l.set_visible(1.0, 2, true);
  EXPECT_EQ(l.query(1.0), 0u);                 // not within the first interval
  EXPECT_DOUBLE_EQ(l.next_set_time(), 1.001);  // no misses: one interval
  EXPECT_EQ(l.query(1.001), 1u << 2);
  l.set_visible(1.5, 2, false);
  EXPECT_EQ(l.query(2.0), 1u << 2);  // a record of a past detection
  l.reset(2.0);
  EXPECT_EQ(l.query(3.0), 0u);
  EXPECT_TRUE(std::isinf(l.next_set_time()));
}

TEST(IrLatch, ResetWhileVisibleRelatches) {
  IrLatch l({1e-3, 0.0, 0.0}, rng(1));
  l.set_visible(0, 0, true);
  EXPECT_EQ(l.query(0.01), 1u);
  l.reset(0.01);
  EXPECT_EQ(l.query(0.0105), 0u);
  EXPECT_EQ(l.query(0.011), 1u);
}

TEST(IrLatch, ShortGlimpseCanBeMissed) {
  // A beam visible for less than one interval never latches.
  IrLatch l({1e-3, 0.0, 0.0}, rng(2));
  l.set_visible(0, 1, true);
  l.set_visible(0.0005, 1, false);
  EXPECT_EQ(l.query(1), 0u);
}

TEST(IrLatch, MissesDelayDetectionGeometrically) {
  // Mean delay = interval / (1 - miss): 1 ms / 0.5 = 2 ms.
  const int n = 20000;
  double sum = 0;
  IrLatch l({1e-3, 0.5, 0.0}, rng(3));
  for (int i = 0; i < n; ++i) {
    const double t0 = i * 1.0;
    l.set_visible(t0, 0, true);
    sum += l.next_set_time() - t0;
    l.set_visible(t0 + 0.5, 0, false);
    l.reset(t0 + 0.5);
  }
  EXPECT_NEAR(sum / n, 2e-3, 4 * 1e-3 * std::sqrt(2.0) / std::sqrt(double(n)));
}

TEST(IrLatch, FalseDetectionsArePoisson) {
  IrLatch l({1e-3, 0.0, 0.5}, rng(4));
  int hits = 0;
  for (int s = 1; s <= 4000; ++s) {
    if (l.query(s) & 8u) ++hits;
    l.reset(s);
  }
  // P(at least one in 1 s) = 1 - e^-0.5 = 0.3935; sd of the share ~ 0.0077.
  EXPECT_NEAR(hits / 4000.0, 1 - std::exp(-0.5), 0.04);
}

}  // namespace
}  // namespace gremlins::robot
