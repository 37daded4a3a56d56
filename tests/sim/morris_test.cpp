// Morris screening numerics (analysis/morris.hpp) on functions with known effects, and the
// replications' noise share (analysis/statistics.hpp).
#include "analysis/morris.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <numbers>

#include "analysis/statistics.hpp"
#include "sim/experiments/ishigami.hpp"

namespace gremlins::analysis {
namespace {

using Fn = std::function<double(const double*)>;

std::vector<double> outputs(const std::vector<double>& unit, std::size_t d, const Fn& f) {
  std::vector<double> y(unit.size() / d);
  for (std::size_t k = 0; k < y.size(); ++k) y[k] = f(unit.data() + k * d);
  return y;
}

double ishigami_unit(const double* u) {
  sim::IshigamiConfig c;
  c.x1 = -std::numbers::pi + 2 * std::numbers::pi * u[0];
  c.x2 = -std::numbers::pi + 2 * std::numbers::pi * u[1];
  c.x3 = -std::numbers::pi + 2 * std::numbers::pi * u[2];
  return sim::ishigami(c);
}

TEST(Morris, TrajectoriesStepOneKeyByDeltaOnTheGridAndRepeatPerSeed) {
  const std::size_t r = 600, d = 5, p = 6;
  const auto unit = morris_trajectories(r, d, p, 11);
  ASSERT_EQ(unit.size(), r * (d + 1) * d);
  const double delta = morris_delta(p);
  EXPECT_DOUBLE_EQ(delta, 0.6);
  std::map<long, std::size_t> level_count;
  for (std::size_t t = 0; t < r; ++t) {
    std::vector<int> changed(d, 0);
    for (std::size_t j = 0; j <= d; ++j) {
      const double* row = unit.data() + (t * (d + 1) + j) * d;
      for (std::size_t i = 0; i < d; ++i) {
        const double level = row[i] * (p - 1);
        ASSERT_NEAR(level, std::round(level), 1e-12);
        if (j == 0) {
          ++level_count[std::lround(level)];
          continue;
        }
        const double before = row[i - d];
        if (row[i] != before) {
          EXPECT_NEAR(std::abs(row[i] - before), delta, 1e-12);
          ++changed[i];
        }
      }
    }
    for (std::size_t i = 0; i < d; ++i) EXPECT_EQ(changed[i], 1) << "t " << t << " key " << i;
  }
  // Every one of the p levels is equally likely at the start (and, by symmetry, after each
  // step): 600 x 5 = 3000 independent start values, 500 per level (sd 20).
  ASSERT_EQ(level_count.size(), p);
  for (const auto& [level, n] : level_count) EXPECT_NEAR(double(n), 500.0, 80.0) << level;
  EXPECT_EQ(morris_trajectories(r, d, p, 11), unit);
  EXPECT_NE(morris_trajectories(r, d, p, 12), unit);
}

TEST(Morris, ALinearFunctionHasItsCoefficientsAsEveryEffect) {
  const std::size_t d = 3;
  const auto unit = morris_trajectories(10, d, 4, 1);
  const auto y = outputs(unit, d, [](const double* u) { return 2 * u[0] - 3 * u[1] + 1; });
  const auto a = analyse_morris(unit, y, d, 100, 1);
  const MorrisEstimate& e = a.estimate;
  EXPECT_NEAR(e.mu[0], 2, 1e-12);
  EXPECT_NEAR(e.mu_star[0], 2, 1e-12);
  EXPECT_NEAR(e.mu[1], -3, 1e-12);
  EXPECT_NEAR(e.mu_star[1], 3, 1e-12);
  EXPECT_EQ(e.mu_star[2], 0.0);  // no effect at all: exactly 0
  for (std::size_t i = 0; i < d; ++i) EXPECT_NEAR(e.sigma[i], 0, 1e-12);
  EXPECT_NEAR(a.mu_ci95[1][0], -3, 1e-12);
  EXPECT_NEAR(a.mu_ci95[1][1], -3, 1e-12);
}

// Under the p = 4 design the Ishigami effects take few values (levels -pi, -pi/3, pi/3, pi,
// Delta = 2/3): x1's is 1.5 sin(pi/3) (1 + 0.1 x3^4) with x3^4 = pi^4 or (pi/3)^4, x2's is
// +-7 * 0.75 * 1.5, x3's is +-1.5 * 0.1 (pi^4 - (pi/3)^4) sin x1 with sin x1 = 0 or
// +-sin(pi/3), each case equally likely: the exact mu, mu* and sigma (population) below.
TEST(Morris, IshigamiMeasuresMatchTheirExactValuesAndRankTheInteraction) {
  const double s = std::sin(std::numbers::pi / 3), pi4 = std::pow(std::numbers::pi, 4);
  const double ee1_hi = 1.5 * s * (1 + 0.1 * pi4), ee1_lo = 1.5 * s * (1 + 0.1 * pi4 / 81);
  const double ee3 = 1.5 * 0.1 * (pi4 - pi4 / 81) * s;
  const double mu_star[] = {(ee1_hi + ee1_lo) / 2, 7.875, ee3 / 2};
  const double sigma[] = {(ee1_hi - ee1_lo) / 2, 7.875, ee3 / std::sqrt(2.0)};
  const double mu[] = {mu_star[0], 0, 0};
  EXPECT_NEAR(mu_star[0], 7.704, 1e-3);
  EXPECT_NEAR(sigma[2], 8.837, 1e-3);

  const std::size_t r = 4000, d = 3;
  const auto unit = morris_trajectories(r, d, 4, 5);
  const auto y = outputs(unit, d, ishigami_unit);
  const MorrisEstimate e = morris_measures(elementary_effects(unit, y, d), d);
  for (std::size_t i = 0; i < d; ++i) {
    // Standard errors at r = 4000 are at most 8.9 / sqrt(4000) = 0.14.
    EXPECT_NEAR(e.mu_star[i], mu_star[i], 0.45) << "x" << i + 1;
    EXPECT_NEAR(e.sigma[i], sigma[i], 0.45) << "x" << i + 1;
    EXPECT_NEAR(e.mu[i], mu[i], 0.45) << "x" << i + 1;
  }
  // The screening reading: x1 monotone (mu = mu*), x2 and x3 non-monotone (mu near 0), x3
  // the least important by mu* and the most interacting (sigma well above its mu*).
  EXPECT_LT(e.mu_star[2], e.mu_star[0]);
  EXPECT_LT(e.mu_star[2], e.mu_star[1]);
  EXPECT_GT(e.sigma[2] / e.mu_star[2], 1.3);
  EXPECT_LT(e.sigma[0] / e.mu_star[0], 0.9);
}

TEST(Morris, BootstrapIntervalsBracketTheEstimatesShrinkWithTrajectoriesAndRepeat) {
  const std::size_t d = 3;
  const auto small_unit = morris_trajectories(20, d, 4, 3);
  const auto large_unit = morris_trajectories(320, d, 4, 3);
  const auto small = analyse_morris(small_unit, outputs(small_unit, d, ishigami_unit), d, 400, 3);
  const auto large = analyse_morris(large_unit, outputs(large_unit, d, ishigami_unit), d, 400, 3);
  for (std::size_t i = 0; i < d; ++i) {
    EXPECT_LE(large.mu_star_ci95[i][0], large.estimate.mu_star[i]);
    EXPECT_GE(large.mu_star_ci95[i][1], large.estimate.mu_star[i]);
    EXPECT_LE(large.sigma_ci95[i][0], large.estimate.sigma[i]);
    EXPECT_GE(large.sigma_ci95[i][1], large.estimate.sigma[i]);
    EXPECT_LT(large.mu_ci95[i][1] - large.mu_ci95[i][0], small.mu_ci95[i][1] - small.mu_ci95[i][0]);
  }
  const auto again = analyse_morris(small_unit, outputs(small_unit, d, ishigami_unit), d, 400, 3);
  EXPECT_EQ(again.mu_star_ci95, small.mu_star_ci95);
  const auto none = analyse_morris(small_unit, outputs(small_unit, d, ishigami_unit), d, 0, 3);
  EXPECT_TRUE(std::isnan(none.sigma_ci95[0][0]));
}

TEST(ReplicationNoise, PooledWithinVarianceAndSharesByHand) {
  // Two rows of three replications: means 2 and 5, within squares 2 + 2, total variance of
  // {1, 2, 3, 4, 5, 6} = 3.5, row means' variance 4.5.
  const std::vector<double> v{1, 2, 3, 4, 5, 6};
  const ReplicationNoise n = replication_noise(v, 2, 3);
  EXPECT_DOUBLE_EQ(n.within_variance, 1.0);
  EXPECT_DOUBLE_EQ(n.total_variance, 3.5);
  EXPECT_DOUBLE_EQ(n.share, 1.0 / 3.5);
  EXPECT_DOUBLE_EQ(n.share_of_means, (1.0 / 3) / 4.5);
  // No noise: both shares exactly 0; no variance at all: undefined.
  const ReplicationNoise quiet = replication_noise(std::vector<double>{1, 1, 4, 4}, 2, 2);
  EXPECT_EQ(quiet.share, 0.0);
  EXPECT_EQ(quiet.share_of_means, 0.0);
  EXPECT_TRUE(std::isnan(replication_noise(std::vector<double>(4, 2.0), 2, 2).share));
}

}  // namespace
}  // namespace gremlins::analysis
