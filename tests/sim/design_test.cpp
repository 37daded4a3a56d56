#include "sim/design.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace gremlins::sim {
namespace {

TEST(Design, SobolIsBoostSequenceWithoutTheZeroPoint) {
  // Boost.Random documents the start of its 2-d sequence: (0.5, 0.5), (0.75, 0.25),
  // (0.25, 0.75), (0.375, 0.375), (0.875, 0.875).
  const auto p = unit_points(DesignMethod::kSobol, Scramble::kNone, 5, 2, 1);
  const double want[] = {0.5, 0.5, 0.75, 0.25, 0.25, 0.75, 0.375, 0.375, 0.875, 0.875};
  for (std::size_t i = 0; i < 10; ++i) EXPECT_DOUBLE_EQ(p[i], want[i]) << i;
}

TEST(Design, UnscrambledSobolIgnoresTheSeed) {
  EXPECT_EQ(unit_points(DesignMethod::kSobol, Scramble::kNone, 64, 3, 1),
            unit_points(DesignMethod::kSobol, Scramble::kNone, 64, 3, 99));
}

TEST(Design, SobolFirstPowerOfTwoPointsAreStratifiedInEveryDimension) {
  // Any 2^m consecutive points of a Sobol' sequence (here 1..16 then 0 is skipped, so
  // take points 0..15 of 16 aligned to the skipped zero: 15 of them plus the zero) fill
  // each dyadic interval of width 1/16 exactly once per dimension.
  const auto p = unit_points(DesignMethod::kSobol, Scramble::kNone, 15, 4, 1);
  for (std::size_t j = 0; j < 4; ++j) {
    std::set<int> strata{0};  // the skipped zero point
    for (std::size_t k = 0; k < 15; ++k) strata.insert(static_cast<int>(p[k * 4 + j] * 16));
    EXPECT_EQ(strata.size(), 16u) << "dimension " << j;
  }
}

TEST(Design, DigitalShiftKeepsStratificationAndDependsOnTheSeed) {
  const auto a = unit_points(DesignMethod::kSobol, Scramble::kDigitalShift, 15, 2, 1);
  const auto b = unit_points(DesignMethod::kSobol, Scramble::kDigitalShift, 15, 2, 2);
  EXPECT_NE(a, b);
  EXPECT_EQ(a, unit_points(DesignMethod::kSobol, Scramble::kDigitalShift, 15, 2, 1));
  // XOR with a constant permutes the dyadic intervals: the 15 points and the shifted zero
  // still occupy 16 distinct strata.
  for (std::size_t j = 0; j < 2; ++j) {
    std::set<int> strata;
    for (std::size_t k = 0; k < 15; ++k) strata.insert(static_cast<int>(a[k * 2 + j] * 16));
    EXPECT_EQ(strata.size(), 15u);
  }
}

TEST(Design, RandomShiftStaysInTheUnitInterval) {
  const auto p = unit_points(DesignMethod::kSobol, Scramble::kRandomShift, 256, 3, 5);
  EXPECT_NE(p, unit_points(DesignMethod::kSobol, Scramble::kNone, 256, 3, 5));
  for (const double u : p) {
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(Design, LatinHypercubeHasOnePointPerStratumInEveryDimension) {
  const std::size_t n = 50, d = 4;
  const auto p = unit_points(DesignMethod::kLhs, Scramble::kNone, n, d, 3);
  for (std::size_t j = 0; j < d; ++j) {
    std::set<std::size_t> strata;
    for (std::size_t k = 0; k < n; ++k) {
      const double u = p[k * d + j];
      ASSERT_GE(u, 0.0);
      ASSERT_LT(u, 1.0);
      strata.insert(static_cast<std::size_t>(u * n));
    }
    EXPECT_EQ(strata.size(), n) << "dimension " << j;
  }
  EXPECT_EQ(p, unit_points(DesignMethod::kLhs, Scramble::kNone, n, d, 3));
  EXPECT_NE(p, unit_points(DesignMethod::kLhs, Scramble::kNone, n, d, 4));
}

TEST(Design, RandomPointsAreUniformAndSeeded) {
  const auto p = unit_points(DesignMethod::kRandom, Scramble::kNone, 20000, 1, 8);
  double sum = 0;
  for (const double u : p) sum += u;
  EXPECT_NEAR(sum / 20000, 0.5, 0.01);  // sd of the mean 0.002
  EXPECT_NE(p, unit_points(DesignMethod::kRandom, Scramble::kNone, 20000, 1, 9));
}

TEST(Design, SaltelliRowsAreABAndAWithOneColumnFromB) {
  const std::size_t d = 3;
  // Two samples of 2d coordinates: A_0 = (1,2,3), B_0 = (4,5,6); A_1 = (7,8,9), B_1 = (10,11,12)
  const std::vector<double> pts{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  double row[3];
  const std::vector<std::vector<double>> want{{1, 2, 3},  {4, 5, 6}, {4, 2, 3},    {1, 5, 3},
                                              {1, 2, 6},  {7, 8, 9}, {10, 11, 12}, {10, 8, 9},
                                              {7, 11, 9}, {7, 8, 12}};
  for (std::size_t r = 0; r < want.size(); ++r) {
    saltelli_row(pts, d, r, row);
    EXPECT_EQ(std::vector<double>(row, row + 3), want[r]) << "row " << r;
  }
}

TEST(RangeAxis, MapsLinearLogChoicesIntegersAndPerSetKeys) {
  RangeAxis lin;
  lin.lo = -2;
  lin.hi = 6;
  EXPECT_DOUBLE_EQ(lin.value(0.25).get<double>(), 0.0);

  RangeAxis lg;
  lg.lo = 0.01;
  lg.hi = 100;
  lg.log = true;
  EXPECT_NEAR(lg.value(0.5).get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(lg.value(0.75).get<double>(), 10.0, 1e-12);

  RangeAxis ch;
  ch.choices = {Json("ring"), Json("line"), Json("grid")};
  EXPECT_EQ(ch.value(0.0), "ring");
  EXPECT_EQ(ch.value(0.34), "line");
  EXPECT_EQ(ch.value(0.999), "grid");

  RangeAxis in;
  in.lo = 1;
  in.hi = 10;
  in.integer = true;
  EXPECT_TRUE(in.value(0.5).is_number_integer());
  EXPECT_EQ(in.value(0.5).get<std::int64_t>(), 6);  // 5.5 rounds half away from zero
  EXPECT_EQ(in.value(0.0).get<std::int64_t>(), 1);
  EXPECT_EQ(in.value(0.9999).get<std::int64_t>(), 10);

  RangeAxis set = lin;
  set.per_set = 3;
  EXPECT_EQ(set.value(0.25), Json::parse("[0.0, 0.0, 0.0]"));
  // "sets": only those elements (1-based) take the value; the others keep the base's.
  set.sets = {2, 3};
  set.base = Json::parse("[100000, 7, 7]");
  EXPECT_EQ(set.value(0.25), Json::parse("[100000, 0.0, 0.0]"));
  EXPECT_EQ(set.to_json()["sets"], Json::parse("[2, 3]"));
}

}  // namespace
}  // namespace gremlins::sim
