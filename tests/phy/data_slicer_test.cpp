#include "phy/data_slicer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <vector>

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
  EXPECT_LT(t.q(0), 10);  // the first 0 meets theta ~ 0: no margin
  EXPECT_NEAR(t.theta_at(50), 0.5, 0.06);
  EXPECT_GT(t.q(55), 100);
}

TEST(DataSlicer, LongRunOfOnesDragsTheThresholdAndThinsTheMargin) {
  const auto k = SlicerCoefficients::make(kCellS, 4e-3, true);
  BitVector v = alternating(50);
  for (int i = 0; i < 20; ++i) v.push_back(true);
  const auto t = make_slicer_track(v, 0, 0.0, k);
  EXPECT_GT(t.q(49), t.q(69) + 80);  // margin of the run's last 1 far below a settled 1
  EXPECT_GT(t.theta_at(70), 0.9);
}

TEST(DataSlicer, IdealSlicerHasHalfMarginEverywhere) {
  const auto k = SlicerCoefficients::make(kCellS, 2e-3, false);
  BitVector v;
  v.append(0xFF00FF00, 32);
  const auto t = make_slicer_track(v, 0, 0.0, k);
  for (int i = 0; i < 32; ++i) EXPECT_EQ(t.q(i), 128);
}

TEST(DataSlicer, ErrorTableFollowsTheGaussianTail) {
  const double sigma = sigma_for_snr_db(17.0);
  const ErrorTable e(sigma);
  EXPECT_NEAR(e.p(128), q_function(0.5 / sigma), 1e-12);
  EXPECT_NEAR(e.p(0), 0.5, 0.01);
  EXPECT_EQ(ErrorTable(0.0).p(0), 0.0);
  EXPECT_GT(e.p(64), e.p(128));
}

TEST(DataSlicer, ErrorTableZeroFromIsWhereEveryLargerMarginCannotErr) {
  // apply() skips a block whose least margin is at or above zero_from() without reading
  // the table: every p from there on must be 0, and the margin below it must not be.
  for (const double snr_db : {-5.0, 3.0, 10.0, 20.0, 30.0, 45.0, 60.0, 90.0}) {
    const ErrorTable e(sigma_for_snr_db(snr_db));
    const int z = e.zero_from();
    ASSERT_GE(z, 0);
    ASSERT_LE(z, 256);
    for (int q = z; q < 256; ++q) EXPECT_EQ(e.p(static_cast<std::uint8_t>(q)), 0.0) << snr_db;
    if (z > 0) {
      EXPECT_GT(e.p(static_cast<std::uint8_t>(z - 1)), 0.0) << snr_db;
    }
  }
  EXPECT_EQ(ErrorTable(0.0).zero_from(), 0);                       // noiseless: nothing can err
  EXPECT_EQ(ErrorTable(sigma_for_snr_db(-5.0)).zero_from(), 256);  // every margin can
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
  for (std::size_t c = 0; c < v.size(); ++c) expected += e.p(track.q(static_cast<std::int64_t>(c)));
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

// Two-sample chi-square statistic over histograms a and b (equal totals), bins with no
// count in either skipped; *df gets the degrees of freedom.
double chi_square_two_sample(const std::vector<double>& a, const std::vector<double>& b, int* df) {
  double x = 0;
  *df = -1;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] + b[i] <= 0) continue;
    x += (a[i] - b[i]) * (a[i] - b[i]) / (a[i] + b[i]);
    ++*df;
  }
  return x;
}
// Upper 0.1 % point of chi-square with df degrees of freedom (Wilson-Hilferty).
double chi_square_999(int df) {
  const double k = df, z = 3.09;
  return k * std::pow(1 - 2 / (9 * k) + z * std::sqrt(2 / (9 * k)), 3);
}

TEST(DataSlicer, PerPacketDrawsMatchPerBlockDrawsInDistribution) {
  // A real packet from a discharged slicer (the preamble's first 0 bits are coin tosses,
  // the settled body rarely errs) at 13 dB effective SNR: the number of errors per packet
  // and where they fall agree between the two paths (chi-square, 0.1 %), and both match
  // the sum of the cells' probabilities.
  FramingParams f;
  f.crc = true;
  std::vector<std::uint8_t> data(40);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i * 53 + 7);
  BitVector v = uart_line_bits(encode_packet(f, 0x81, data));
  const auto n = static_cast<std::int64_t>(v.size());
  v.words().push_back(0);
  const auto k = SlicerCoefficients::make(kCellS, 4e-3, true);
  const auto track = make_slicer_track(v, 3, 0.0, k);
  const ErrorTable e(sigma_for_snr_db(13.0));
  double expected = 0;
  for (std::int64_t c = 3; c < n; ++c) expected += e.p(track.q(c));
  constexpr int kBins = 16, kCountCap = 24, kReps = 6000;
  std::vector<double> count[2], where[2];
  double total[2] = {0, 0};
  for (int path = 0; path < 2; ++path) {
    count[path].assign(kCountCap + 1, 0);
    where[path].assign(kBins, 0);
    for (int r = 0; r < kReps; ++r) {
      std::vector<std::uint64_t> w = v.words();
      const std::uint64_t key = detail::piece_key(1000 + path, static_cast<std::uint64_t>(r));
      if (path == 0) {
        e.apply(w.data(), 0, track, 3, n, key);
      } else {
        e.apply_packet(w.data(), 0, track, 3, n, key);
      }
      int errors = 0;
      for (std::int64_t c = 0; c < n; ++c) {
        const auto i = static_cast<std::size_t>(c);
        if (((w[i >> 6] ^ v.words()[i >> 6]) >> (i & 63)) & 1u) {
          ASSERT_GE(c, 3);  // nothing before `from`
          ++errors;
          where[path][static_cast<std::size_t>(c * kBins / n)] += 1;
        }
      }
      count[path][static_cast<std::size_t>(std::min(errors, kCountCap))] += 1;
      total[path] += errors;
    }
    const double mean = total[path] / kReps;
    EXPECT_NEAR(mean, expected, 5 * std::sqrt(expected / kReps)) << path;
  }
  ASSERT_GT(expected, 2.0);  // informative: several errors per packet
  int df = 0;
  const double xc = chi_square_two_sample(count[0], count[1], &df);
  EXPECT_LT(xc, chi_square_999(df)) << "error counts, df " << df;
  const double xw = chi_square_two_sample(where[0], where[1], &df);
  EXPECT_LT(xw, chi_square_999(df)) << "error positions, df " << df;
}

TEST(DataSlicer, PerPacketDrawsKeepTheBernoulliRateAtRareErrors) {
  // Settled alternating cells at 16 dB: errors are rare (the regime of a 30 dB team),
  // the variate crosses many blocks between candidates.
  const auto k = SlicerCoefficients::make(kCellS, 4e-3, true);
  const auto v = alternating(64 * 64);
  const auto track = make_slicer_track(v, 0, 0.5, k);
  const ErrorTable e(sigma_for_snr_db(16.0));
  double expected = 0;
  for (std::size_t c = 0; c < v.size(); ++c) expected += e.p(track.q(static_cast<std::int64_t>(c)));
  double flips = 0;
  const int reps = 400;
  for (int r = 0; r < reps; ++r) {
    std::vector<std::uint64_t> w = v.words();
    e.apply_packet(w.data(), 0, track, 0, static_cast<std::int64_t>(v.size()),
                   detail::piece_key(77, static_cast<std::uint64_t>(r)));
    for (std::size_t i = 0; i < w.size(); ++i) flips += std::popcount(w[i] ^ v.words()[i]);
  }
  ASSERT_GT(expected * reps, 100);
  ASSERT_LT(expected, 10);
  EXPECT_NEAR(flips / reps, expected, 5 * std::sqrt(expected / reps));
}

}  // namespace
}  // namespace gremlins::phy
