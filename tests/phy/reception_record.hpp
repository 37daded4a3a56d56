#pragma once
// What a test team's receivers delivered and counted, and the comparison of two such
// records field by field (the shortcut and reference paths of the PHY must agree on
// every packet, instant and counter).

#include <gtest/gtest.h>

#include <vector>

#include "phy/received_packet.hpp"
#include "phy/transceiver.hpp"

namespace gremlins::phy::test_support {

struct Reception {
  std::vector<ReceivedPacket> got;
  std::vector<ReceiverStats> stats;
};

// `decode_counters`: also the counters of how the bytes were decoded (byte_decoded,
// redecodes), which differ between the per-bit and the byte-level UART.
inline void expect_same(const Reception& a, const Reception& b, bool decode_counters) {
  ASSERT_EQ(a.got.size(), b.got.size());
  for (std::size_t i = 0; i < a.got.size(); ++i) {
    ASSERT_EQ(a.got[i].receiver, b.got[i].receiver) << i;
    ASSERT_EQ(a.got[i].sender, b.got[i].sender) << i;
    ASSERT_EQ(a.got[i].data, b.got[i].data) << i;
    ASSERT_EQ(a.got[i].arrival, b.got[i].arrival) << i;
    ASSERT_EQ(a.got[i].corrupt, b.got[i].corrupt) << i;
  }
  ASSERT_EQ(a.stats.size(), b.stats.size());
  for (std::size_t i = 0; i < a.stats.size(); ++i) {
    EXPECT_EQ(a.stats[i].bytes, b.stats[i].bytes) << i;
    EXPECT_EQ(a.stats[i].framing_errors, b.stats[i].framing_errors) << i;
    EXPECT_EQ(a.stats[i].packets, b.stats[i].packets) << i;
    EXPECT_EQ(a.stats[i].corrupt_packets, b.stats[i].corrupt_packets) << i;
    if (decode_counters) {
      EXPECT_EQ(a.stats[i].redecodes, b.stats[i].redecodes) << i;
      EXPECT_EQ(a.stats[i].byte_decoded, b.stats[i].byte_decoded) << i;
    }
  }
}

}  // namespace gremlins::phy::test_support
