// The slicer track's loop (data_slicer.cpp) is written for speed; this keeps the model's
// plain per-cell loop as the reference and checks that both give the same threshold,
// margins and block minima bit for bit, on random cells, first cells, arriving
// thresholds and time constants.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "phy/data_slicer.hpp"
#include "phy/framing.hpp"
#include "phy/transmission.hpp"

namespace gremlins::phy {
namespace {

// The model's plain per-cell pass: every threshold and margin stored.
struct ReferenceTrack {
  std::int64_t start_cell = 0;
  std::vector<float> theta;  // at the start of cell (index - start_cell), and at the end
  std::vector<std::uint8_t> q, block_qmin, tail_qmin;
};

ReferenceTrack reference_track(const BitVector& clean, std::int64_t start_cell, double theta0,
                               const SlicerCoefficients& k) {
  ReferenceTrack t;
  const auto n = static_cast<std::int64_t>(clean.size());
  t.start_cell = start_cell;
  t.theta.resize(static_cast<std::size_t>(std::max<std::int64_t>(n - start_cell, 0) + 1));
  t.q.assign(static_cast<std::size_t>(n), 255);
  t.block_qmin.assign(static_cast<std::size_t>((n + kBlock - 1) / kBlock), 255);
  double th = theta0;
  for (std::int64_t c = start_cell; c < n; ++c) {
    t.theta[static_cast<std::size_t>(c - start_cell)] = static_cast<float>(th);
    const double x = clean.get(static_cast<std::size_t>(c)) ? 1.0 : 0.0;
    double m = 0.5;
    if (k.rc) {
      const double mid = th + k.alpha_half * (x - th);
      m = x > 0 ? 1.0 - mid : mid;
      th += k.alpha * (x - th);
    }
    const int qi = std::clamp(static_cast<int>(std::lround(m * 256.0)), 0, 255);
    const auto q = static_cast<std::uint8_t>(qi);
    t.q[static_cast<std::size_t>(c)] = q;
    auto& b = t.block_qmin[static_cast<std::size_t>(c / kBlock)];
    b = std::min(b, q);
  }
  t.theta.back() = static_cast<float>(th);
  t.tail_qmin = t.block_qmin;
  for (std::size_t b = t.tail_qmin.size(); b-- > 1;)
    t.tail_qmin[b - 1] = std::min(t.tail_qmin[b - 1], t.tail_qmin[b]);
  return t;
}

// Every threshold and margin of a (lazily computed) track against the reference. Odd
// calls read the margins from the last cell back and the thresholds in a scrambled
// order: a block's margins are computed once, whichever cell is read first.
void expect_same(const SlicerTrack& a, const ReferenceTrack& b) {
  static int calls = 0;
  const bool backwards = calls++ % 2 == 1;
  ASSERT_EQ(a.start_cell, b.start_cell);
  const auto n = static_cast<std::int64_t>(b.q.size());
  ASSERT_EQ(a.end_cell(), n);
  ASSERT_EQ(a.block_qmin, b.block_qmin);
  ASSERT_EQ(a.tail_qmin, b.tail_qmin);
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t c = backwards ? n - 1 - i : i;
    ASSERT_EQ(a.q(c), b.q[static_cast<std::size_t>(c)]) << "cell " << c;
  }
  const auto m = static_cast<std::int64_t>(b.theta.size());
  for (std::int64_t i = 0; i < m; ++i) {
    const std::int64_t j = backwards ? (i * 7919) % m : i;
    const double got = a.theta_at(a.start_cell + j);
    ASSERT_EQ(got, static_cast<double>(b.theta[static_cast<std::size_t>(j)])) << "cell " << j;
  }
}

void expect_same(const SlicerTrack& a, const SlicerTrack& b) {
  ASSERT_EQ(a.start_cell, b.start_cell);
  ASSERT_EQ(a.end_cell(), b.end_cell());
  ASSERT_EQ(a.block_qmin, b.block_qmin);
  ASSERT_EQ(a.tail_qmin, b.tail_qmin);
  for (std::int64_t c = 0; c < a.end_cell(); ++c) ASSERT_EQ(a.q(c), b.q(c)) << "cell " << c;
  for (std::int64_t c = a.start_cell; c <= a.end_cell(); ++c)
    ASSERT_EQ(a.theta_at(c), b.theta_at(c)) << "cell " << c;
}

TEST(SlicerTrack, FastLoopEqualsThePerCellReferenceBitForBit) {
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int cases = 0;
  for (int i = 0; i < 3000; ++i) {
    const auto n = static_cast<std::int64_t>(rng() % 700);
    BitVector v;
    const int style = static_cast<int>(rng() % 3);
    for (std::int64_t c = 0; c < n; ++c) {
      // random cells, UART-like frames, long runs
      bool bit = (rng() & 1u) != 0;
      if (style == 1) bit = c % 10 == 0 ? false : (c % 10 == 9 ? true : bit);
      if (style == 2) bit = (c / (1 + static_cast<std::int64_t>(rng() % 40))) % 2 == 0;
      v.push_back(bit);
    }
    const std::int64_t start = n > 0 && rng() % 2 ? static_cast<std::int64_t>(rng() % n) : 0;
    const double tau = std::vector<double>{4e-3, 1e-3, 2e-4, 5e-2, 0.0}[rng() % 5];
    const bool rc = rng() % 8 != 0;
    const auto k = SlicerCoefficients::make(1.0 / 2400, tau, rc);
    // Thresholds a receiver arrives with: 0, tiny relaxed values, settled ones, floats,
    // and exact quantisation boundaries of the first cell's margin.
    double theta0 = unit(rng);
    switch (rng() % 6) {
      case 0:
        theta0 = 0;
        break;
      case 1:
        theta0 = std::exp(-unit(rng) * 40);
        break;
      case 2:
        theta0 = static_cast<float>(theta0);
        break;
      case 3:
        theta0 = (static_cast<double>(rng() % 512) + 0.5) / 512.0;
        break;
      default:
        theta0 = unit(rng) * 3 - 1;
        break;  // outside [0, 1]: clamped margins
    }
    expect_same(make_slicer_track(v, start, theta0, k), reference_track(v, start, theta0, k));
    ++cases;
  }
  EXPECT_EQ(cases, 3000);
}

TEST(SlicerTrack, SideBySideTracksEqualTheReferenceForEveryLaneCount) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 300; ++i) {
    const auto n = static_cast<std::int64_t>(1 + rng() % 500);
    BitVector v;
    for (std::int64_t c = 0; c < n; ++c) v.push_back((rng() & 1u) != 0);
    const std::int64_t start = static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(n));
    const auto k = SlicerCoefficients::make(1.0 / 2400, i % 7 == 0 ? 1e-3 : 4e-3, i % 11 != 0);
    std::vector<double> theta0(1 + rng() % 9);
    for (auto& t : theta0) t = rng() % 3 == 0 ? 0.0 : std::exp(-unit(rng) * 30);
    std::vector<SlicerTrack> got(theta0.size());
    std::vector<SlicerTrack*> out;
    for (auto& g : got) out.push_back(&g);
    make_slicer_tracks(v, start, theta0, k, out);
    for (std::size_t j = 0; j < theta0.size(); ++j)
      expect_same(got[j], reference_track(v, start, theta0[j], k));
  }
}

TEST(SlicerTrack, QuantisationRoundsHalvesUpLikeLround) {
  // Margins exactly on a half step: an ideal slicer has m = 1/2 -> 128; a cell whose
  // margin is k + 1/2 steps is rounded up, as std::lround does.
  const auto ideal = SlicerCoefficients::make(1.0 / 2400, 4e-3, false);
  BitVector v;
  v.append(0b1011, 4);
  expect_same(make_slicer_track(v, 0, 0.25, ideal), reference_track(v, 0, 0.25, ideal));
  SlicerCoefficients k;  // the first cell (a 1) has m * 256 = 128 (1 - theta0)
  k.alpha = 0.5;
  k.alpha_half = 0.5;
  for (int j = 0; j <= 1024; ++j) {
    const double theta0 = static_cast<double>(j) / 1024.0;  // j = 4 mod 8: a half step
    for (const double t : {theta0, std::nextafter(theta0, 0.0), std::nextafter(theta0, 1.0)})
      expect_same(make_slicer_track(v, 0, t, k), reference_track(v, 0, t, k));
  }
}

TEST(SlicerTrack, ARecycledTransmissionDerivesWhatAFreshOneDoes) {
  // The channel reuses ended transmissions for their storage: tracks and tails from the
  // packet before must never be found again, and reused (larger or smaller) buffers must
  // hold exactly what a new transmission builds.
  std::mt19937_64 rng(4);
  FramingParams f;
  f.escaping = true;  // as the MAC sends them: random data never ends a packet early
  f.crc = true;
  const auto k = SlicerCoefficients::make(1.0 / 2400, 4e-3, true);
  Transmission reused;
  for (int i = 0; i < 60; ++i) {
    std::vector<std::uint8_t> data(rng() % 40);
    for (auto& b : data) b = static_cast<std::uint8_t>(rng());
    const std::vector<std::uint8_t> wire = encode_packet(f, 7, data);
    Transmission fresh;
    uart_line_bits_into(wire, fresh.cells);
    uart_line_bits_into(wire, reused.cells);
    fresh.cells.words().push_back(0);  // the channel's padding word for two-word reads
    reused.cells.words().push_back(0);
    ASSERT_EQ(fresh.cells.words(), reused.cells.words());
    // The same thresholds as the packet before (0 and 0.25 every time), one new one.
    const std::vector<double> theta0{0.0, 0.25, std::ldexp(1.0, -(i % 20))};
    fresh.prepare_tracks(0, theta0, k);
    reused.prepare_tracks(0, theta0, k);
    for (const double th : theta0) expect_same(reused.track(0, th, k), fresh.track(0, th, k));
    const std::int64_t start = static_cast<std::int64_t>(rng() % fresh.cells.size());
    expect_same(reused.track(start, 0.5, k), fresh.track(start, 0.5, k));
    const auto som = static_cast<std::int64_t>(10 * som_index(f));
    const CleanTail& a = reused.clean_tail(som, f);
    const CleanTail& b = fresh.clean_tail(som, f);
    ASSERT_EQ(a.frames.size(), b.frames.size()) << i;
    for (std::size_t j = 0; j < a.frames.size(); ++j) {
      ASSERT_EQ(a.frames[j].cell, b.frames[j].cell);
      ASSERT_EQ(a.frames[j].value, b.frames[j].value);
    }
    ASSERT_EQ(a.errors_before, b.errors_before);
    ASSERT_EQ(a.completions.size(), b.completions.size());
    ASSERT_EQ(a.completions.size(), 1u) << i;  // the packet itself
    ASSERT_EQ(a.completions[0].packet.length, b.completions[0].packet.length);
    ASSERT_EQ(a.completions[0].packet.length, static_cast<int>(data.size())) << i;
    reused.recycle();
  }
}

}  // namespace
}  // namespace gremlins::phy
