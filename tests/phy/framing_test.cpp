#include "phy/framing.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "phy/uart_receiver.hpp"

namespace gremlins::phy {
namespace {

constexpr Ps kCell = 416'666'667;

std::vector<DeframedPacket> receive(const FramingParams& f, const BitVector& in) {
  BitVector cells = in;
  cells.words().push_back(0);
  const auto seg = LineSegment::make(0, kCell, cells.words().data(),
                                     static_cast<std::int64_t>(cells.size()), true);
  UartReceiver u(uart_tick_ps(2400, 0));
  u.reset(-kCell, true);
  Deframer d(&f);
  std::vector<DeframedPacket> out;
  u.run(seg, seg.end_ps(), [&](const UartByte& b) {
    if (d.push(b.value, b.framing_error)) out.push_back(d.packet());
    return false;
  });
  return out;
}

TEST(Framing, PacketLayoutIsPreambleSyncSomIdDataEom) {
  const FramingParams f;
  const std::vector<std::uint8_t> data = {0xAA, 0xBB};
  const auto w = encode_packet(f, 7, data);
  const std::vector<std::uint8_t> expect = {0x55, 0x55, 0x55, 0x55, 0x55, 0x44, 0x11,
                                            0x45, 0x15, 0x02, 7,    0xAA, 0xBB, 0x03};
  EXPECT_EQ(w, expect);
}

TEST(Framing, LineBitsAreStartDataLsbFirstStop) {
  const std::vector<std::uint8_t> b = {0x44};
  const auto v = uart_line_bits(b);
  ASSERT_EQ(v.size(), 10u);
  // 0x44 = 01000100 sent LSB first: 0 0 1 0 0 0 1 0, framed by 0 ... 1.
  const bool expect[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1};
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(v.get(i), expect[i]) << i;
}

TEST(Framing, LineBitsOfManyBytesAreTheirFramesInOrderAndReuseTheVector) {
  // Every length up to a few words (frames straddling word boundaries at every offset),
  // into one vector reused from a longer line: the cells are the frames cell by cell,
  // the words past them zero, no word more than the cells need.
  std::mt19937_64 rng(9);
  BitVector out = uart_line_bits(std::vector<std::uint8_t>(40, 0xFF));
  for (std::size_t len = 0; len <= 20; ++len) {
    std::vector<std::uint8_t> bytes(len);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    uart_line_bits_into(bytes, out);
    ASSERT_EQ(out.size(), 10 * len);
    ASSERT_EQ(out.words().size(), (10 * len + 63) / 64);
    for (std::size_t k = 0; k < len; ++k) {
      EXPECT_FALSE(out.get(10 * k)) << len << " " << k;  // start bit
      for (unsigned i = 0; i < 8; ++i)
        EXPECT_EQ(out.get(10 * k + 1 + i), ((bytes[k] >> i) & 1u) != 0) << len << " " << k;
      EXPECT_TRUE(out.get(10 * k + 9)) << len << " " << k;  // stop bit
    }
    if (!out.words().empty() && out.size() % 64 != 0) {
      EXPECT_EQ(out.words().back() >> (out.size() % 64), 0u) << len;
    }
  }
}

TEST(Framing, RandomPayloadsSurviveEncodeUartDecodeRoundTrip) {
  std::mt19937_64 rng(42);
  for (const bool escaping : {false, true}) {
    for (const bool crc : {false, true}) {
      FramingParams f;
      f.escaping = escaping;
      f.crc = crc;
      for (int trial = 0; trial < 200; ++trial) {
        const auto len = static_cast<std::size_t>(rng() % 40);
        std::vector<std::uint8_t> data(len);
        for (auto& b : data) {
          b = static_cast<std::uint8_t>(rng());
          // Without escaping the thesis framing cannot carry its markers.
          if (!escaping && (b == f.som || b == f.eom)) b = 0x41;
        }
        auto sender = static_cast<std::uint8_t>(rng());
        if (!escaping && (sender == f.som || sender == f.eom)) sender = 9;
        const auto wire = encode_packet(f, sender, data);
        // Without escaping a CRC byte can itself be a marker: the thesis framing breaks.
        bool marker_in_body = false;
        for (std::size_t i = static_cast<std::size_t>(som_index(f)) + 1; i + 1 < wire.size(); ++i)
          marker_in_body = marker_in_body || wire[i] == f.som || wire[i] == f.eom;
        if (!escaping && marker_in_body) continue;
        const auto got = receive(f, uart_line_bits(wire));
        ASSERT_EQ(got.size(), 1u) << escaping << crc << trial;
        EXPECT_EQ(got[0].sender, sender);
        EXPECT_FALSE(got[0].corrupt);
        ASSERT_EQ(static_cast<std::size_t>(got[0].length), data.size());
        EXPECT_TRUE(std::equal(data.begin(), data.end(), got[0].data.begin()));
      }
    }
  }
}

TEST(Framing, WithoutEscapingAnEomValueInTheDataTruncatesThePacket) {
  const FramingParams f;
  const std::vector<std::uint8_t> data = {0x41, f.eom, 0x42};
  const auto got = receive(f, uart_line_bits(encode_packet(f, 1, data)));
  ASSERT_GE(got.size(), 1u);
  EXPECT_EQ(got[0].length, 1);
}

TEST(Framing, CrcFlagsACorruptedDataBit) {
  FramingParams f;
  f.crc = true;
  const std::vector<std::uint8_t> data = {1, 2, 3, 4};
  auto cells = uart_line_bits(encode_packet(f, 5, data));
  const std::size_t bit = (static_cast<std::size_t>(som_index(f)) + 3) * 10 + 4;
  cells.set(bit, !cells.get(bit));
  const auto got = receive(f, cells);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(got[0].corrupt);
}

TEST(Framing, WithoutCrcTheSameCorruptionIsUndetected) {
  const FramingParams f;
  const std::vector<std::uint8_t> data = {1, 2, 3, 4};
  auto cells = uart_line_bits(encode_packet(f, 5, data));
  const std::size_t bit = (static_cast<std::size_t>(som_index(f)) + 3) * 10 + 4;
  cells.set(bit, !cells.get(bit));
  const auto got = receive(f, cells);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_FALSE(got[0].corrupt);
  EXPECT_NE(got[0].data[2], 3);
}

TEST(Framing, FramingErrorInsideAPacketMarksItCorruptAndOutsideIsIgnored) {
  const FramingParams f;
  Deframer d(&f);
  EXPECT_FALSE(d.push(0x55, true));   // framing error before SOM: ignored
  EXPECT_FALSE(d.push(f.som, true));  // a SOM with a framing error does not start a packet
  EXPECT_FALSE(d.in_packet());
  EXPECT_FALSE(d.push(f.som, false));
  EXPECT_FALSE(d.push(4, false));
  EXPECT_FALSE(d.push(0x30, true));
  ASSERT_TRUE(d.push(f.eom, false));
  EXPECT_TRUE(d.packet().corrupt);
  EXPECT_EQ(d.packet().sender, 4);
  EXPECT_EQ(d.packet().length, 1);
}

TEST(Framing, SomRestartsAPacketAndOverlongBodiesAreAbandoned) {
  FramingParams f;
  f.max_body_bytes = 4;
  Deframer d(&f);
  d.push(f.som, false);
  d.push(5, false);
  d.push(f.som, false);
  d.push(6, false);
  d.push(9, false);
  ASSERT_TRUE(d.push(f.eom, false));
  EXPECT_EQ(d.packet().sender, 6);
  EXPECT_EQ(d.packet().length, 1);
  d.push(f.som, false);
  for (int i = 0; i < 6; ++i) d.push(7, false);
  EXPECT_FALSE(d.push(f.eom, false));
}

TEST(Framing, Crc16CcittFalseCheckValue) {
  const std::uint8_t s[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc16_ccitt(s), 0x29B1);
}

TEST(Framing, NoPacketCompletesInFewerBytesThanBytesToComplete) {
  // Byte streams rich in markers: from every state, the next completion takes at least
  // bytes_to_complete() pushes.
  std::mt19937_64 rng(3);
  for (bool crc : {false, true})
    for (bool escaping : {false, true}) {
      FramingParams f;
      f.crc = crc;
      f.escaping = escaping;
      Deframer d(&f);
      std::vector<int> need;  // bytes_to_complete before each push
      int completions = 0;
      for (int i = 0; i < 20000; ++i) {
        need.push_back(d.bytes_to_complete());
        const std::uint64_t r = rng();
        const std::uint8_t pick[] = {f.som, f.eom, f.esc, static_cast<std::uint8_t>(r >> 8)};
        const std::uint8_t b = pick[r % 4];
        if (d.push(b, (r >> 20) % 16 == 0)) {
          ++completions;
          // Every state since the previous completion allowed this one no earlier.
          for (std::size_t j = 0; j < need.size(); ++j)
            EXPECT_LE(need[j], static_cast<int>(need.size() - j)) << crc << escaping << i;
          need.clear();
        }
      }
      EXPECT_GT(completions, 100) << crc << escaping;
    }
}

}  // namespace
}  // namespace gremlins::phy
