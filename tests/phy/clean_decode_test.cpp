// The clean decode read from a transmission's bytes (clean_decode.hpp) against the scan of
// its cells: for every lock frame on a byte boundary, the same SOM, the same frames, the
// same framing-error counts, the same completed packets and deframer states.
#include "phy/clean_decode.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "phy/framing.hpp"

namespace gremlins::phy {
namespace {

void expect_same_deframer(const Deframer& a, const Deframer& b) {
  EXPECT_EQ(a.in_packet(), b.in_packet());
  EXPECT_EQ(a.bytes_to_complete(), b.bytes_to_complete());
}

TEST(CleanDecode, FromTheBytesEqualsScanningTheCells) {
  std::mt19937_64 rng(1224);
  int tails = 0, multi = 0;
  for (int i = 0; i < 400; ++i) {
    FramingParams f;
    // Without escaping a data byte can be an SOM or an EOM: several starts and ends.
    f.escaping = i % 2 == 0;
    f.crc = i % 3 != 0;
    std::vector<std::uint8_t> data(rng() % 30);
    for (auto& b : data) b = static_cast<std::uint8_t>(i % 4 == 1 ? rng() % 5 : rng());
    const std::vector<std::uint8_t> wire = encode_packet(f, static_cast<std::uint8_t>(rng()), data);
    BitVector cells = uart_line_bits(wire);
    cells.words().push_back(0);  // the channel's padding word
    for (std::size_t j = 0; j < wire.size(); ++j) {
      const auto locked = static_cast<std::int64_t>(10 * j);
      const CleanLock a = find_clean_som_in_bytes(wire, locked, f);
      const CleanLock b = find_clean_som(cells, locked, f);
      ASSERT_EQ(a.som_cell, b.som_cell) << i << " " << j;
      ASSERT_EQ(a.frames_before, b.frames_before);
      ASSERT_EQ(a.errors_before, b.errors_before);
      if (a.som_cell < 0) continue;
      CleanTail x(&f), y(&f);
      build_clean_tail_from_bytes(x, wire, a.som_cell, f);
      build_clean_tail_into(y, cells, a.som_cell, f);
      ++tails;
      ASSERT_EQ(x.frames.size(), y.frames.size()) << i << " " << j;
      for (std::size_t k = 0; k < x.frames.size(); ++k) {
        ASSERT_EQ(x.frames[k].cell, y.frames[k].cell);
        ASSERT_EQ(x.frames[k].value, y.frames[k].value);
        ASSERT_EQ(x.frames[k].framing_error, y.frames[k].framing_error);
      }
      ASSERT_EQ(x.errors_before, y.errors_before);
      ASSERT_EQ(x.completions.size(), y.completions.size());
      multi += x.completions.size() > 1;
      for (std::size_t k = 0; k < x.completions.size(); ++k) {
        const auto &p = x.completions[k], &q = y.completions[k];
        ASSERT_EQ(p.index, q.index);
        ASSERT_EQ(p.packet.sender, q.packet.sender);
        ASSERT_EQ(p.packet.length, q.packet.length);
        ASSERT_EQ(p.packet.corrupt, q.packet.corrupt);
        ASSERT_TRUE(std::equal(p.packet.data.begin(), p.packet.data.begin() + p.packet.length,
                               q.packet.data.begin()));
        expect_same_deframer(p.after, q.after);
      }
      expect_same_deframer(x.end, y.end);
    }
  }
  EXPECT_GT(tails, 1000);
  EXPECT_GT(multi, 10);  // packets that start or end again inside their data
}

}  // namespace
}  // namespace gremlins::phy
