#include "phy/data_slicer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "phy/framing.hpp"
#include "phy/noise.hpp"

namespace gremlins::phy {
namespace {

constexpr double kCellS = 1.0 / 2400;

BitVector alternating(int n) {
  BitVector v;
  for (int i = 0; i < n; ++i) v.push_back(i % 2 == 1);
  return v;
}

TEST(DataSlicer, ThresholdSettlesToHalfOnTransitionsFromADischargedStart) {
  const auto k = SlicerCoefficients::make(kCellS, 4e-3, true);
  const auto v = alternating(60);
  const auto t = make_slicer_track(v, 0, 0.0, k);
  EXPECT_LT(t.q[0], 10);  // the first 0 meets theta ~ 0: no margin
  EXPECT_NEAR(t.theta_at(50), 0.5, 0.06);
  EXPECT_GT(t.q[55], 100);
}

TEST(DataSlicer, LongRunOfOnesDragsTheThresholdAndThinsTheMargin) {
  const auto k = SlicerCoefficients::make(kCellS, 4e-3, true);
  BitVector v = alternating(50);
  for (int i = 0; i < 20; ++i) v.push_back(true);
  const auto t = make_slicer_track(v, 0, 0.0, k);
  EXPECT_GT(t.q[49], t.q[69] + 80);  // margin of the run's last 1 far below a settled 1
  EXPECT_GT(t.theta_at(70), 0.9);
}

TEST(DataSlicer, IdealSlicerHasHalfMarginEverywhere) {
  const auto k = SlicerCoefficients::make(kCellS, 2e-3, false);
  BitVector v;
  v.append(0xFF00FF00, 32);
  const auto t = make_slicer_track(v, 0, 0.0, k);
  for (int i = 0; i < 32; ++i) EXPECT_EQ(t.q[static_cast<std::size_t>(i)], 128);
}

TEST(DataSlicer, ErrorTableFollowsTheGaussianTail) {
  const double sigma = sigma_for_snr_db(17.0);
  const ErrorTable e(sigma);
  EXPECT_NEAR(e.p(128), q_function(0.5 / sigma), 1e-12);
  EXPECT_NEAR(e.p(0), 0.5, 0.01);
  EXPECT_EQ(ErrorTable(0.0).p(0), 0.0);
  EXPECT_GT(e.p(64), e.p(128));
}

TEST(DataSlicer, ThinnedErrorsHaveTheBernoulliRate) {
  // Mixed margins: check the empirical flip rate per margin class against p.
  const auto k = SlicerCoefficients::make(kCellS, 2e-3, true);
  BitVector v;
  for (int i = 0; i < 64 * 64; ++i) v.push_back((i / 7) % 2 == 0);
  v.words().push_back(0);
  const auto track = make_slicer_track(v, 0, 0.5, k);
  const ErrorTable e(sigma_for_snr_db(10.0));
  double expected = 0;
  for (std::size_t c = 0; c < v.size(); ++c) expected += e.p(track.q[c]);
  double flips = 0;
  const int reps = 200;
  for (int r = 0; r < reps; ++r) {
    std::vector<std::uint64_t> w = v.words();
    e.apply(w.data(), 0, track, 0, static_cast<std::int64_t>(v.size()),
            detail::piece_key(99, static_cast<std::uint64_t>(r)));
    for (std::size_t i = 0; i < w.size(); ++i) flips += std::popcount(w[i] ^ v.words()[i]);
  }
  const double mean = flips / reps;
  EXPECT_NEAR(mean, expected, 4 * std::sqrt(expected / reps) + 0.5);
}

TEST(DataSlicer, SameKeySameErrorsWhateverTheRangeApplied) {
  const auto k = SlicerCoefficients::make(kCellS, 2e-3, true);
  const auto v = alternating(1000);
  const auto track = make_slicer_track(v, 0, 0.0, k);
  const ErrorTable e(sigma_for_snr_db(8.0));
  std::vector<std::uint64_t> a = v.words(), b = v.words();
  e.apply(a.data(), 0, track, 0, 1000, 7);
  e.apply(b.data(), 0, track, 0, 500, 7);
  e.apply(b.data(), 0, track, 500, 1000, 7);
  EXPECT_EQ(a, b);
}

TEST(DataSlicer, NoiselessChannelNeverFlips) {
  const auto k = SlicerCoefficients::make(kCellS, 2e-3, true);
  BitVector v = alternating(200);
  for (int i = 0; i < 100; ++i) v.push_back(true);
  const auto track = make_slicer_track(v, 0, 0.0, k);
  const ErrorTable e(0.0);
  std::vector<std::uint64_t> w = v.words();
  e.apply(w.data(), 0, track, 1, static_cast<std::int64_t>(v.size()), 1);
  EXPECT_EQ(w, v.words());
}

}  // namespace
}  // namespace gremlins::phy
