#include "mac/team_series.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "mac/team.hpp"

namespace gremlins::mac {
namespace {

using des::Time;

TEST(ThinIndices, KeepsEverythingUnderTheCap) {
  EXPECT_EQ(thin_indices(3, {}, 5), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(thin_indices(0, {}, 5), std::vector<std::size_t>{});
}

TEST(ThinIndices, CapsKeepingFirstLastAndPinnedEvenlyByRank) {
  std::vector<bool> pinned(1000, false);
  pinned[7] = pinned[500] = true;
  const auto k = thin_indices(1000, pinned, 10);
  ASSERT_EQ(k.size(), 10u);
  EXPECT_EQ(k.front(), 0u);
  EXPECT_EQ(k.back(), 999u);
  EXPECT_NE(std::find(k.begin(), k.end(), 7u), k.end());
  EXPECT_NE(std::find(k.begin(), k.end(), 500u), k.end());
  for (std::size_t i = 1; i < k.size(); ++i) EXPECT_LT(k[i - 1], k[i]);
  // 6 of the 996 others, one from the middle of each sixth
  EXPECT_EQ(k, thin_indices(1000, pinned, 10));  // deterministic
  const auto even = thin_indices(1000, {}, 6);
  EXPECT_EQ(even, (std::vector<std::size_t>{0, 125, 375, 624, 874, 999}));
}

TEST(ThinIndices, PinnedPointsBeyondTheCapAreAllKept) {
  const auto k = thin_indices(10, std::vector<bool>(10, true), 4);
  EXPECT_EQ(k.size(), 10u);
}

TEST(Series, StepCollapsesOneInstantAndSkipsRepeats) {
  Series s{"x", "robots", true, {}, {}, {}};
  s.step(Time::s(0), 0.0);
  s.step(Time::s(1), 1.0);
  s.step(Time::s(1), 2.0);  // same instant: replaces
  s.step(Time::s(2), 2.0);  // no change
  s.step(Time::s(3), 3.0);
  s.step(Time::s(3), 2.0);  // back to the previous value at the same instant: gone
  ASSERT_EQ(s.t.size(), 2u);
  EXPECT_EQ(s.t[1], Time::s(1));
  EXPECT_EQ(s.v[1], 2.0);
}

const Series& find(const std::vector<Series>& v, const std::string& name) {
  for (const auto& s : v)
    if (s.name == name) return s;
  throw std::runtime_error("no series " + name);
}

// A warm start (frames without became_leader), a removal, the leader's death (no team,
// no leader), a successor whose team grows by joins, and a conflict.
TEST(TeamSeries, FollowsLeadersMembersAndRemovals) {
  TeamRecorder rec;
  TeamSeries ts(rec);
  rec.forward.push_back(&ts);
  rec.frame_started(0, Time::s(0), 3);
  rec.frame_started(0, Time::s(1), 3);
  rec.member_removed(0, 3, Time::ms(1500));
  rec.frame_started(0, Time::s(2), 2);
  rec.stopped_leading(0, Time::s(3));
  rec.became_leader(1, Time::s(5));
  rec.frame_started(1, Time::s(5), 0);
  rec.member_added(1, 2, Time::s(6));
  rec.became_leader(2, Time::s(7));  // claims while 1 leads: two leaders
  rec.frame_started(2, Time::s(7), 1);
  rec.frame_started(1, Time::s(8), 1);
  const auto out = ts.finish(Time::s(10));
  const Series& leader = find(out, "leader");
  EXPECT_EQ(leader.t, (std::vector<Time>{Time::s(0), Time::s(3), Time::s(5), Time::s(10)}));
  EXPECT_EQ(leader.v, (std::vector<std::optional<double>>{0.0, std::nullopt, 1.0, 1.0}));
  const Series& members = find(out, "members");
  EXPECT_EQ(members.t,
            (std::vector<Time>{Time::s(0), Time::ms(1500), Time::s(3), Time::s(6), Time::s(10)}));
  EXPECT_EQ(members.v, (std::vector<std::optional<double>>{3.0, 2.0, 0.0, 1.0, 1.0}));
  EXPECT_EQ(find(out, "joined").v.back(), 2.0);
  EXPECT_EQ(find(out, "leaders").v.back(), 2.0);
  EXPECT_EQ(find(out, "leaders_elected").v.back(), 2.0);
  EXPECT_EQ(find(out, "removals").v, (std::vector<std::optional<double>>{0.0, 1.0, 1.0}));
  EXPECT_EQ(find(out, "members_leader_2").v.back(), 1.0);  // three leaders had members
  const Series& period = find(out, "frame_period_s");
  EXPECT_EQ(period.v, (std::vector<std::optional<double>>{1.0, 1.0, 3.0}));
  EXPECT_EQ(period.t, (std::vector<Time>{Time::s(1), Time::s(2), Time::s(8)}));
}

}  // namespace
}  // namespace gremlins::mac
