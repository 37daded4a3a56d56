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

// Frame periods pair consecutive frames of one leadership: a leader that leads again
// after another robot led (its own re-election) starts afresh, so the gap of the
// re-election is no frame period.
TEST(TeamRecorder, FramePeriodsStayWithinOneLeadership) {
  using des::Time;
  TeamRecorder rec;
  rec.frame_started(0, Time::s(0), 2);  // warm start: no became_leader
  rec.frame_started(0, Time::s(1), 2);
  rec.frame_started(0, Time::s(2), 2);
  rec.became_leader(1, Time::s(5));  // robot 0 died; 1 leads robot 2
  rec.frame_started(1, Time::s(5), 1);
  rec.frame_started(1, Time::ms(5500), 1);
  rec.became_leader(0, Time::s(20));  // 1 died, 0 (revived) leads again
  rec.frame_started(0, Time::s(20), 1);
  rec.frame_started(0, Time::ms(22500), 1);
  EXPECT_EQ(rec.frame_periods_s(-1), (std::vector<double>{1, 1, 0.5, 2.5}));
  EXPECT_EQ(rec.frame_periods_s(2), (std::vector<double>{1, 1}));
  EXPECT_EQ(rec.frame_periods_s(1), (std::vector<double>{0.5, 2.5}));
  EXPECT_EQ(rec.frame_periods_s(0), std::vector<double>{});
  EXPECT_EQ(rec.frame_period_count(), 4u);
  EXPECT_DOUBLE_EQ(rec.mean_frame_period_s().value(), 5.0 / 4);
  EXPECT_FALSE(TeamRecorder{}.mean_frame_period_s().has_value());
}

// Two leaders at once (a conflict, before one yields): each one's frames pair with its
// own, whatever the other sends in between; a yield ends a leadership.
TEST(TeamRecorder, InterleavedLeadersEachKeepTheirOwnPeriods) {
  using des::Time;
  TeamRecorder rec;
  rec.became_leader(3, Time::s(0));
  rec.frame_started(3, Time::s(0), 0);
  rec.became_leader(4, Time::ms(500));
  rec.frame_started(4, Time::ms(500), 0);
  rec.frame_started(3, Time::s(1), 0);
  rec.frame_started(4, Time::ms(1750), 0);
  rec.yielded(4, 3, Time::ms(1800));
  rec.frame_started(3, Time::s(2), 0);
  rec.became_leader(4, Time::s(9));  // its frame at 1.75 s and this one: two leaderships
  rec.frame_started(4, Time::s(9), 0);
  rec.frame_started(4, Time::s(10), 0);
  EXPECT_EQ(rec.frame_periods_s(-1), (std::vector<double>{1, 1.25, 1, 1}));
}

// Join delays: from each robot's latest power-on to the latest time the given leader
// added it; a robot added only by another leader, only before its latest power-on, or
// never powered on, is skipped.
TEST(TeamRecorder, JoinDelaysRunFromPowerOnToTheLatestAdditionByTheLeader) {
  using des::Time;
  TeamRecorder rec;
  rec.powered(0, true, Time::s(0));
  rec.powered(1, true, Time::s(2));
  rec.powered(2, true, Time::s(4));
  rec.powered(3, true, Time::s(6));
  rec.member_added(0, 1, Time::s(5));
  rec.member_added(0, 2, Time::s(9));
  rec.member_removed(0, 2, Time::s(10));
  rec.member_added(0, 2, Time::s(14));  // rejoined: the latest addition counts
  rec.member_added(3, 1, Time::s(20));  // another leader's team: not robot 0's
  rec.powered(1, false, Time::s(30));
  rec.powered(1, true, Time::s(31));
  rec.member_added(0, 1, Time::ms(32500));  // after a power cycle: from the new power-on
  EXPECT_EQ(rec.join_delays_s(0, {1, 2}), (std::vector<double>{1.5, 10}));
  EXPECT_EQ(rec.join_delays_s(0, {2, 3, 7}), (std::vector<double>{10}));
  EXPECT_EQ(rec.join_delays_s(3, {1}), std::vector<double>{});  // before its power cycle
  rec.member_added(3, 1, Time::s(40));
  EXPECT_EQ(rec.join_delays_s(3, {1}), (std::vector<double>{9}));
}

}  // namespace
}  // namespace gremlins::mac
