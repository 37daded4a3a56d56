#include "mac/team.hpp"

#include <gtest/gtest.h>

#include "mac/phy_radio.hpp"
#include "mac/slot_timing.hpp"

namespace gremlins::mac {
namespace {

TEST(MacTeam, LongestSilenceCountsJoinSlotsJitterAndIdle) {
  const phy::PhyParams phy = mac_phy_defaults();
  MacParams p;
  const auto air = [&](std::size_t n) { return PhyRadio::airtime_for(phy, 0x80, n); };
  const auto ta = des::Time::from_seconds(phy.radio.turnaround_s);
  const auto t = SlotTiming::from(air, ta, p);
  EXPECT_EQ(t.longest_silence(), 2 * t.turnaround + t.guard + p.join_slots_max * t.join_reply +
                                     (p.lone_jitter_slots - 1) * t.sync);
  EXPECT_LT(t.longest_silence(), des::Time::from_seconds(p.listen_s));
  p.join_scheme = JoinScheme::thesis;
  EXPECT_EQ(SlotTiming::from(air, ta, p).join_slots_max, 1);
}

}  // namespace
}  // namespace gremlins::mac
