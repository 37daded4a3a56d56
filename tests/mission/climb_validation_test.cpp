// The goodness-of-fit tests used to compare the climbing model with table C.1.

#include "mission/climb/climb_validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace gremlins::mission {
namespace {

TEST(ClimbValidation, ExactMultinomialMatchesHandComputedCases) {
  // Two fair cells, 0 of 5 in the first: P = 1/32 each for (0,5) and (5,0), nothing else
  // as improbable: p = 1/16.
  const std::vector<std::int64_t> obs{0, 5};
  const std::vector<double> fair{0.5, 0.5};
  EXPECT_NEAR(exact_multinomial_p(obs, fair), 2.0 / 32, 1e-12);
  // The most probable outcome has p = 1.
  const std::vector<std::int64_t> mid{2, 2};
  EXPECT_NEAR(exact_multinomial_p(mid, fair), 1.0, 1e-12);
  // Three cells (1/3 each), n = 3, observed (3,0,0): outcomes at most as probable are the
  // three permutations of (3,0,0), each 1/27.
  const std::vector<std::int64_t> o3{3, 0, 0};
  const std::vector<double> third{1.0 / 3, 1.0 / 3, 1.0 / 3};
  EXPECT_NEAR(exact_multinomial_p(o3, third), 3.0 / 27, 1e-12);
  // What the model calls impossible has p = 0.
  const std::vector<double> never{1.0, 0.0};
  const std::vector<std::int64_t> o{3, 1};
  EXPECT_EQ(exact_multinomial_p(o, never), 0.0);
}

TEST(ClimbValidation, KsStatisticHandlesTies) {
  const std::vector<double> model{1, 2, 2, 3};
  EXPECT_DOUBLE_EQ(ks_statistic({1, 2, 2, 3}, model), 0.0);
  EXPECT_DOUBLE_EQ(ks_statistic({3, 3}, model), 0.75);  // F_obs(2) = 0 against 0.75
  EXPECT_DOUBLE_EQ(ks_statistic({0}, model), 1.0);
}

TEST(ClimbValidation, KsBootstrapSeparatesSameAndShiftedDistributions) {
  std::mt19937_64 gen(5), rng(9);
  std::normal_distribution<double> n(300, 30);
  std::vector<double> model;
  for (int i = 0; i < 2000; ++i) model.push_back(n(gen));
  std::vector<double> same, shifted;
  for (int i = 0; i < 10; ++i) {
    same.push_back(to_grid(n(gen), 15));
    shifted.push_back(to_grid(n(gen) + 90, 15));
  }
  EXPECT_GT(ks_bootstrap_p(same, model, 15, 2000, rng), 0.05);
  EXPECT_LT(ks_bootstrap_p(shifted, model, 15, 2000, rng), 0.01);
  EXPECT_EQ(ks_bootstrap_p({}, model, 15, 10, rng), 1.0);
}

TEST(ClimbValidation, KsBootstrapIsCalibratedUnderTheNull) {
  // Under H0 about 5 % of tests reject at 5 %; with 200 tests, between 2 and 22.
  std::mt19937_64 gen(11), rng(12);
  std::uniform_real_distribution<double> u(0, 600);
  std::vector<double> model;
  for (int i = 0; i < 1000; ++i) model.push_back(u(gen));
  int rejected = 0;
  for (int t = 0; t < 200; ++t) {
    std::vector<double> obs;
    for (int i = 0; i < 8; ++i) obs.push_back(to_grid(model[gen() % model.size()], 15));
    if (ks_bootstrap_p(obs, model, 15, 400, rng) < 0.05) ++rejected;
  }
  EXPECT_GE(rejected, 2);
  EXPECT_LE(rejected, 22);
}

TEST(ClimbValidation, HolmAdjustment) {
  const std::vector<double> p{0.01, 0.04, 0.03, 0.5};
  const auto a = holm_adjust(p);
  EXPECT_NEAR(a[0], 0.04, 1e-12);  // 4 x 0.01
  EXPECT_NEAR(a[2], 0.09, 1e-12);  // 3 x 0.03
  EXPECT_NEAR(a[1], 0.09, 1e-12);  // max(2 x 0.04, 0.09)
  EXPECT_NEAR(a[3], 0.5, 1e-12);
}

}  // namespace
}  // namespace gremlins::mission
