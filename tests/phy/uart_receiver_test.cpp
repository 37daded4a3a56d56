#include "phy/uart_receiver.hpp"

#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

#include "phy/framing.hpp"
#include "phy/sync_analysis.hpp"

namespace gremlins::phy {
namespace {

constexpr Ps kCell = 416'666'667;

struct Decoded {
  std::vector<UartByte> bytes;
};

Decoded decode(const BitVector& cells_in, Ps wake, Ps tick, Ps limit_step = 0) {
  BitVector cells = cells_in;
  cells.words().push_back(0);
  const auto seg = LineSegment::make(0, kCell, cells.words().data(),
                                     static_cast<std::int64_t>(cells.size()), true);
  UartReceiver u(tick);
  u.reset(wake, seg.level_at(wake));
  Decoded d;
  auto sink = [&](const UartByte& b) {
    d.bytes.push_back(b);
    return false;
  };
  if (limit_step <= 0) {
    u.run(seg, seg.end_ps(), sink);
  } else {
    for (Ps lim = limit_step; lim < seg.end_ps() + limit_step; lim += limit_step)
      u.run(seg, std::min(lim, seg.end_ps()), sink);
  }
  return d;
}

// The datasheet's receiver sample by sample (the header's rules, nothing skipped): the
// reference for run()'s fast paths (whole-frame reads, chained frames, cell lookups).
std::vector<UartByte> sample_by_sample(const LineSegment& seg, Ps wake, Ps tick, Ps limit) {
  std::vector<UartByte> out;
  bool prev = seg.level_at(wake);
  for (Ps s = wake; s < limit;) {
    const bool lv = seg.level_at(s);
    if (!(prev && !lv)) {
      prev = lv;
      s += tick;
      continue;
    }
    const Ps start = s;  // sample 1 of a start bit
    std::uint16_t data = 0;
    bool ended = false;
    for (int bit = 0; bit < 10 && !ended; ++bit) {
      int lows = 0;
      bool last = true;
      for (int j = 0; j < 3; ++j) {
        const Ps ts = start + (16 * bit + 7 + j) * tick;
        if (ts >= limit) return out;  // no sample at or after the limit
        last = seg.level_at(ts);
        lows += last ? 0 : 1;
      }
      const bool v = lows < 2;
      const Ps t = start + (16 * bit + 9) * tick;
      if (bit == 0 && v) {  // a spike: hunt again after its sample 10
        prev = last;
        s = t + tick;
        ended = true;
      } else if (bit >= 1 && bit <= 8) {
        data = static_cast<std::uint16_t>(data | (v ? 1u << (bit - 1) : 0u));
      } else if (bit == 9) {
        out.push_back(UartByte{static_cast<std::uint8_t>(data), !v, t, start});
        prev = last;
        s = t + tick;
        ended = true;
      }
    }
  }
  return out;
}

TEST(UartReceiver, RunEqualsSamplingEverySampleOnNoiseAndPackets) {
  // Random lines (fair noise, noise with long runs, packets with glitches), noise cells
  // of one bit and shorter or longer, clock offsets, wake phases and split decodes.
  std::mt19937_64 rng(2412);
  std::size_t bytes = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int kind = trial % 4;
    const std::int64_t n = 64 + static_cast<std::int64_t>(rng() % 2000);
    BitVector cells;
    if (kind == 3) {
      std::vector<std::uint8_t> wire(static_cast<std::size_t>(n / 10));
      for (auto& b : wire) b = static_cast<std::uint8_t>(rng());
      cells = uart_line_bits(wire);
      for (int g = 0; g < 5; ++g) cells.set(rng() % cells.size(), (rng() & 1u) != 0);
    } else {
      bool level = true;
      for (std::int64_t c = 0; c < n; ++c) {
        if (kind == 0) level = (rng() & 1u) != 0;
        if (kind >= 1 && rng() % (kind == 1 ? 12 : 3) == 0) level = !level;
        cells.push_back(level);
      }
    }
    cells.words().push_back(0);
    const Ps cell_ps = trial % 5 == 0   ? Ps{1'000'000}
                       : trial % 5 == 1 ? Ps{kCell / 3}
                       : trial % 5 == 2 ? Ps{2 * kCell + 17}
                                        : kCell;
    const Ps t0 = static_cast<Ps>(rng() % 1'000'000'000);
    const bool before = (rng() & 1u) != 0;
    const auto seg = LineSegment::make(t0, cell_ps, cells.words().data(),
                                       static_cast<std::int64_t>(cells.size()), before);
    const Ps tick = uart_tick_ps(2400, static_cast<double>(rng() % 40001) - 20000.0);
    const Ps wake = t0 - tick * 3 + static_cast<Ps>(rng() % static_cast<std::uint64_t>(50 * tick));
    const Ps end = seg.end_ps();
    const auto want = sample_by_sample(seg, wake, tick, end);
    UartReceiver u(tick);
    u.reset(wake, seg.level_at(wake));
    std::vector<UartByte> got;
    const auto sink = [&](const UartByte& b) {
      got.push_back(b);
      return false;
    };
    if (trial % 3 == 0) {
      u.run(seg, end, sink);
    } else {
      for (Ps lim = wake; lim < end;) {
        lim = std::min(end, lim + 1 +
                                static_cast<Ps>(rng() % static_cast<std::uint64_t>(
                                                            (trial % 3 == 1 ? 3 : 300) * tick)));
        u.run(seg, lim, sink);
      }
    }
    ASSERT_EQ(got.size(), want.size()) << "trial " << trial;
    for (std::size_t i = 0; i < want.size(); ++i) {
      ASSERT_EQ(got[i].value, want[i].value) << "trial " << trial << " byte " << i;
      ASSERT_EQ(got[i].framing_error, want[i].framing_error) << trial << " " << i;
      ASSERT_EQ(got[i].time_ps, want[i].time_ps) << trial << " " << i;
      ASSERT_EQ(got[i].start_ps, want[i].start_ps) << trial << " " << i;
    }
    bytes += want.size();
  }
  EXPECT_GT(bytes, 10000u);
}

TEST(UartReceiver, DecodesBackToBackBytesFromIdleLine) {
  const std::vector<std::uint8_t> bytes = {0x00, 0xFF, 0xA5, 0x5A, 0x01, 0x80};
  const auto d = decode(uart_line_bits(bytes), -kCell, uart_tick_ps(2400, 0));
  ASSERT_EQ(d.bytes.size(), bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    EXPECT_EQ(d.bytes[i].value, bytes[i]);
    EXPECT_FALSE(d.bytes[i].framing_error);
  }
}

TEST(UartReceiver, SplittingTheDecodeAtArbitraryInstantsChangesNothing) {
  std::vector<std::uint8_t> bytes;
  for (int i = 0; i < 40; ++i) bytes.push_back(static_cast<std::uint8_t>(i * 37 + 11));
  const auto cells = uart_line_bits(bytes);
  const auto whole = decode(cells, 3 * kCell + 12345, uart_tick_ps(2400, 300));
  for (Ps step : {Ps{1'000'003}, Ps{26'000'001}, Ps{97'654'321}, kCell * 3 + 7}) {
    const auto split = decode(cells, 3 * kCell + 12345, uart_tick_ps(2400, 300), step);
    ASSERT_EQ(split.bytes.size(), whole.bytes.size()) << step;
    for (std::size_t i = 0; i < whole.bytes.size(); ++i) {
      EXPECT_EQ(split.bytes[i].value, whole.bytes[i].value);
      EXPECT_EQ(split.bytes[i].time_ps, whole.bytes[i].time_ps);
    }
  }
}

TEST(UartReceiver, StopBitReadAsZeroIsAFramingErrorAndTheByteIsStillDelivered) {
  BitVector cells;
  cells.append(0b0'1010'0101'0, 10);  // start, 0xA5 LSB first... stop bit 0
  cells.append(0b1111111111, 10);
  const auto d = decode(cells, -kCell, uart_tick_ps(2400, 0));
  ASSERT_EQ(d.bytes.size(), 1u);
  EXPECT_TRUE(d.bytes[0].framing_error);
  EXPECT_EQ(d.bytes[0].value, 0xA5);
}

TEST(UartReceiver, AfterAFramingErrorTheReceiverWaitsForAHighToLowEdge) {
  // Frame with stop bit 0 followed by more zeros, then a one, then a clean 0x3C frame.
  BitVector cells;
  cells.append(0, 10);  // start + 0x00 + stop 0: framing error
  cells.append(0, 3);   // line stays low: no new start bit here
  cells.append(1, 1);
  cells.append((std::uint64_t{0x3C} << 1) | (1u << 9), 10);
  const auto d = decode(cells, -kCell, uart_tick_ps(2400, 0));
  ASSERT_EQ(d.bytes.size(), 2u);
  EXPECT_TRUE(d.bytes[0].framing_error);
  EXPECT_EQ(d.bytes[1].value, 0x3C);
  EXPECT_FALSE(d.bytes[1].framing_error);
}

TEST(UartReceiver, ShortLowGlitchIsRejectedAsANoiseSpike) {
  // A low cell too short to cover samples 8-10: build it with a finer cell grid.
  BitVector cells;  // 1/8-bit cells
  for (int i = 0; i < 16; ++i) cells.push_back(true);
  cells.push_back(false);  // 1/8 bit low: samples 8..10 see high again
  for (int i = 0; i < 40; ++i) cells.push_back(true);
  cells.words().push_back(0);
  const auto seg = LineSegment::make(0, kCell / 8, cells.words().data(),
                                     static_cast<std::int64_t>(cells.size()), true);
  UartReceiver u(uart_tick_ps(2400, 0));
  u.reset(0, true);
  int n = 0;
  u.run(seg, seg.end_ps(), [&](const UartByte&) { return ++n, false; });
  EXPECT_EQ(n, 0);
  EXPECT_TRUE(u.hunting());
}

TEST(UartReceiver, ToleratesTwoPercentClockOffsetButNotSix) {
  std::vector<std::uint8_t> bytes(30, 0x00);  // all-zero data: the worst case for drift
  const auto cells = uart_line_bits(bytes);
  for (double ppm : {-20000.0, 20000.0}) {
    const auto d = decode(cells, -kCell, uart_tick_ps(2400, ppm));
    ASSERT_EQ(d.bytes.size(), bytes.size()) << ppm;
    for (const auto& b : d.bytes) EXPECT_FALSE(b.framing_error) << ppm;
  }
  for (double ppm : {-60000.0, 60000.0}) {
    const auto d = decode(cells, -kCell, uart_tick_ps(2400, ppm));
    bool any_error = false;
    for (const auto& b : d.bytes) any_error = any_error || b.framing_error || b.value != 0;
    EXPECT_TRUE(any_error) << ppm;
  }
}

// Table B.1: the five states a receiver can lock into during the 0x55 preamble.
class MisalignmentState : public ::testing::TestWithParam<int> {};

TEST_P(MisalignmentState, PreambleHoldsTheStateWithoutFramingErrors) {
  FramingParams f;
  f.sync.clear();
  f.preamble_len = 8;
  const auto line = make_sync_line(f, {}, 2400, 0);
  const auto r = decode_from_wake(line, state_wake_ps(line, GetParam()));
  EXPECT_EQ(r.state, GetParam());
  // The alternating preamble reads as valid 0x55 frames in every even shift, which is
  // why the shift cannot be detected (or corrected) by the preamble itself.
  ASSERT_GE(r.bytes.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(r.bytes[static_cast<std::size_t>(i)], 0x55);
}

TEST_P(MisalignmentState, ThesisSyncBytesAlignTheStateBySom) {
  const auto line = make_sync_line(FramingParams{}, std::vector<std::uint8_t>{0x10, 0x20}, 2400, 0);
  const auto r = decode_from_wake(line, state_wake_ps(line, GetParam()));
  EXPECT_EQ(r.state, GetParam());
  EXPECT_TRUE(r.aligned);
  const int expected_fe[] = {0, 4, 3, 2, 1};  // measured with this model, see docs/phy.md
  EXPECT_EQ(r.framing_errors, expected_fe[GetParam() / 2]);
}

TEST_P(MisalignmentState, WithoutSyncBytesOnlyStateZeroIsAligned) {
  FramingParams f;
  f.sync.clear();
  const auto line = make_sync_line(f, std::vector<std::uint8_t>{0x10}, 2400, 0);
  const auto r = decode_from_wake(line, state_wake_ps(line, GetParam()));
  EXPECT_EQ(r.aligned, GetParam() == 0);
}

INSTANTIATE_TEST_SUITE_P(TableB1, MisalignmentState, ::testing::Values(0, 2, 4, 6, 8));

TEST(UartReceiver, OddWakeOffsetsLockOntoTheNextEvenState) {
  const auto line = make_sync_line(FramingParams{}, {}, 2400, 0);
  for (int cell = 0; cell < 10; ++cell) {
    const auto r = decode_from_wake(line, cell * kCell + kCell / 3);
    EXPECT_EQ(r.state % 2, 0) << cell;
    EXPECT_EQ(r.state, (cell / 2 + 1) * 2 % 10) << cell;
  }
}

TEST(UartReceiver, NoByteArrivesBeforeItsEarliestInstant) {
  // Random lines (noise-like and byte-like), decoded in slices: after every slice the
  // k-th byte still to come must not arrive before earliest_byte_ps(k).
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    BitVector cells;
    cells.resize_zero(600);
    for (std::size_t i = 0; i < cells.size(); ++i) cells.set(i, (rng() & 1u) != 0);
    cells.words().push_back(0);
    const auto seg = LineSegment::make(0, kCell, cells.words().data(),
                                       static_cast<std::int64_t>(cells.size()), true);
    UartReceiver u(uart_tick_ps(2400, trial % 2 ? 1000 : -800));
    u.reset(static_cast<Ps>(rng() % 1000) * 1000, seg.level_at(0));
    std::vector<Ps> times;
    std::vector<std::pair<std::size_t, UartReceiver>> snapshots;
    const Ps step = kCell * 7 / 3 + static_cast<Ps>(rng() % 1000);
    for (Ps lim = step; lim < seg.end_ps(); lim += step) {
      snapshots.emplace_back(times.size(), u);
      u.run(seg, lim, [&](const UartByte& b) {
        times.push_back(b.time_ps);
        return false;
      });
    }
    ASSERT_GT(times.size(), 20u);
    for (const auto& [done, state] : snapshots)
      for (std::size_t k = 1; done + k - 1 < times.size() && k <= 4; ++k)
        EXPECT_GE(times[done + k - 1], state.earliest_byte_ps(static_cast<int>(k)))
            << trial << " " << done << " " << k;
  }
}

}  // namespace
}  // namespace gremlins::phy
