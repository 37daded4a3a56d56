#include "sim/sensitivity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/design.hpp"
#include "sim/experiments/ishigami.hpp"

namespace gremlins::sim {
namespace {

// Outputs of the Ishigami function over a Saltelli scheme of n Sobol' samples on
// [-pi, pi]^3.
std::vector<double> ishigami_outputs(std::size_t n, Scramble scramble, std::uint64_t seed) {
  const std::size_t d = 3;
  const auto pts = unit_points(DesignMethod::kSobol, scramble, n, 2 * d, seed);
  std::vector<double> y(n * (d + 2));
  double u[3];
  for (std::size_t r = 0; r < y.size(); ++r) {
    saltelli_row(pts, d, r, u);
    IshigamiConfig c;
    c.x1 = -std::numbers::pi + 2 * std::numbers::pi * u[0];
    c.x2 = -std::numbers::pi + 2 * std::numbers::pi * u[1];
    c.x3 = -std::numbers::pi + 2 * std::numbers::pi * u[2];
    y[r] = ishigami(c);
  }
  return y;
}

constexpr double kFirst[] = {0.3139, 0.4424, 0.0};
constexpr double kTotal[] = {0.5576, 0.4424, 0.2437};

TEST(Sensitivity, IshigamiIndicesAt4096SamplesWithinThreeHundredths) {
  const auto y = ishigami_outputs(4096, Scramble::kNone, 1);
  const SobolEstimate e = sobol_indices(y, 3);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(e.first[i], kFirst[i], 0.03) << "x" << i + 1;
    EXPECT_NEAR(e.total[i], kTotal[i], 0.03) << "x" << i + 1;
  }
  // Var(y) = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2 = 13.84
  EXPECT_NEAR(e.variance, 13.845, 0.5);
}

TEST(Sensitivity, ScrambledDesignsAlsoRecoverTheIndices) {
  for (const Scramble s : {Scramble::kDigitalShift, Scramble::kRandomShift}) {
    const SobolEstimate e = sobol_indices(ishigami_outputs(4096, s, 7), 3);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(e.first[i], kFirst[i], 0.03) << to_string(s) << " x" << i + 1;
      EXPECT_NEAR(e.total[i], kTotal[i], 0.03) << to_string(s) << " x" << i + 1;
    }
  }
}

TEST(Sensitivity, BootstrapIntervalsBracketTheEstimateAndShrinkWithSamples) {
  const auto small = analyse_sobol(ishigami_outputs(256, Scramble::kNone, 1), 3, 300, 1);
  const auto large = analyse_sobol(ishigami_outputs(4096, Scramble::kNone, 1), 3, 300, 1);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_LE(large.first_ci95[i][0], large.estimate.first[i]);
    EXPECT_GE(large.first_ci95[i][1], large.estimate.first[i]);
    EXPECT_LE(large.total_ci95[i][0], large.estimate.total[i]);
    EXPECT_GE(large.total_ci95[i][1], large.estimate.total[i]);
    EXPECT_LT(large.total_ci95[i][1] - large.total_ci95[i][0],
              small.total_ci95[i][1] - small.total_ci95[i][0]);
  }
  // The same seed gives the same resamples.
  const auto again = analyse_sobol(ishigami_outputs(256, Scramble::kNone, 1), 3, 300, 1);
  EXPECT_EQ(again.first_ci95, small.first_ci95);
}

TEST(Sensitivity, ConstantOutputHasUndefinedIndices) {
  const std::vector<double> y(10 * 4, 3.0);
  const auto a = analyse_sobol(y, 2, 20, 1);
  EXPECT_TRUE(std::isnan(a.estimate.first[0]));
  EXPECT_TRUE(std::isnan(a.estimate.total[1]));
  const Json j = to_json(a, {"p", "q"});
  EXPECT_TRUE(j["p"]["first"].is_null());
  EXPECT_TRUE(j["q"]["total_ci95"][0].is_null());
}

TEST(Sensitivity, AdditiveModelMatchesItsClosedForm) {
  // y = 2 u1 + u2 with u uniform: Var = 4/12 + 1/12, S1 = T1 = 0.8, S2 = T2 = 0.2.
  const std::size_t n = 2048, d = 2;
  const auto pts = unit_points(DesignMethod::kSobol, Scramble::kNone, n, 2 * d, 1);
  std::vector<double> y(n * (d + 2));
  double u[2];
  for (std::size_t r = 0; r < y.size(); ++r) {
    saltelli_row(pts, d, r, u);
    y[r] = 2 * u[0] + u[1];
  }
  const SobolEstimate e = sobol_indices(y, d);
  EXPECT_NEAR(e.first[0], 0.8, 0.01);
  EXPECT_NEAR(e.total[0], 0.8, 0.01);
  EXPECT_NEAR(e.first[1], 0.2, 0.01);
  EXPECT_NEAR(e.total[1], 0.2, 0.01);
}

}  // namespace
}  // namespace gremlins::sim
