#include "sim/statistics.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace gremlins::sim {
namespace {

TEST(Statistics, MeanSdAndStudentTInterval) {
  std::vector<double> v{2, 4, 4, 4, 5, 5, 7, 9};
  const Summary s = summarize(v);
  EXPECT_EQ(s.n, 8u);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, 2.138089935, 1e-9);
  // t(0.975, 7) = 2.364624252
  EXPECT_NEAR(s.ci95_high - s.mean, 2.364624252 * 2.138089935 / std::sqrt(8.0), 1e-8);
  EXPECT_NEAR(s.mean - s.ci95_low, s.ci95_high - s.mean, 1e-12);
}

TEST(Statistics, QuantilesInterpolateLikeNumpy) {
  std::vector<double> v{10, 1, 3, 2};  // sorted: 1 2 3 10
  const Summary s = summarize(v);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.max, 10);
  EXPECT_DOUBLE_EQ(s.p50, 2.5);
  EXPECT_DOUBLE_EQ(s.p25, 1.75);
  EXPECT_NEAR(s.p95, 8.95, 1e-12);
}

TEST(Statistics, SingleValueHasNoInterval) {
  std::vector<double> v{3};
  const Json j = to_json(summarize(v));
  EXPECT_EQ(j["n"], 1);
  EXPECT_TRUE(j["ci95_low"].is_null());
  EXPECT_EQ(j["p50"], 3.0);
}

TEST(Statistics, DistributionJsonHasTheCompactFields) {
  std::vector<double> v{1, 2, 3, 4};
  const Json j = distribution_json(v);
  EXPECT_EQ(j["n"], 4);
  EXPECT_DOUBLE_EQ(j["mean"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(j["max"].get<double>(), 4);
}

}  // namespace
}  // namespace gremlins::sim
