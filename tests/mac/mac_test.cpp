#include "mac/mac.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "mac/fake_radio.hpp"

namespace gremlins::mac {
namespace {

using des::Time;

struct Log final : MacObserver {
  std::vector<std::pair<RobotId, Time>> leaders, yields, removed, added, lost, frames;
  int joins = 0, join_fails = 0;
  void became_leader(RobotId r, Time t) override { leaders.emplace_back(r, t); }
  void yielded(RobotId r, RobotId, Time t) override { yields.emplace_back(r, t); }
  void member_removed(RobotId, RobotId r, Time t) override { removed.emplace_back(r, t); }
  void member_added(RobotId, RobotId r, Time t) override { added.emplace_back(r, t); }
  void leader_lost(RobotId r, Time t) override { lost.emplace_back(r, t); }
  void frame_started(RobotId l, Time t, std::size_t) override { frames.emplace_back(l, t); }
  void join_sent(RobotId, Time) override { ++joins; }
  void join_failed(RobotId, Time) override { ++join_fails; }
};

struct FakeTeam {
  des::Simulator sim;
  FakeMedium medium{sim};
  MacParams p;
  Log log;
  std::vector<std::unique_ptr<Mac>> macs;

  explicit FakeTeam(int n, MacParams params = {}) : p(params) {
    const des::RandomStreams streams(1, 0);
    for (int i = 0; i < n; ++i) {
      auto& r = medium.add();
      macs.push_back(std::make_unique<Mac>(sim, r, static_cast<RobotId>(i), p,
                                           SlotTiming::from(r, p),
                                           streams.stream("mac/robot/" + std::to_string(i)), &log));
    }
  }
  Mac& operator[](int i) { return *macs[static_cast<std::size_t>(i)]; }
  const SlotTiming& t() { return macs[0]->timing(); }
  void at(double s, std::function<void()> f) {
    sim.schedule_at(Time::from_seconds(s),
                    [f = std::make_shared<std::function<void()>>(std::move(f))] { (*f)(); });
  }
  int leaders() const {
    int k = 0;
    for (const auto& m : macs) k += m->role() == Role::leader;
    return k;
  }
};

TEST(Mac, LoneRobotDeclaresItselfLeaderAfterListeningAWholeNumberOfClaimSlots) {
  FakeTeam team(1);
  team[0].power_on();
  team.sim.run_until(Time::s(3));
  ASSERT_EQ(team.log.leaders.size(), 1u);
  const Time wait = team.log.leaders[0].second - Time::ms(3) - Time::ms(500);
  EXPECT_GE(wait, Time::zero());
  EXPECT_EQ(wait % team.t().sync, Time::zero());
  EXPECT_LT(wait / team.t().sync, team.p.claim_slots_min);
  EXPECT_EQ(team[0].role(), Role::leader);
}

TEST(Mac, SteadyFrameHasExactSlotEdgesAndPeriod) {
  FakeTeam team(3);
  team[0].power_on();
  team.at(2.0, [&] { team[1].power_on(); });
  team.at(4.0, [&] { team[2].power_on(); });
  team.sim.run_until(Time::s(12));
  ASSERT_EQ(team[0].members().size(), 2u);
  const auto& t = team.t();
  // The last two frames are complete: every slot edge where the formula puts it.
  const auto& f = team.log.frames;
  ASSERT_GE(f.size(), 3u);
  const Time t0 = f[f.size() - 2].second;
  EXPECT_EQ(f.back().second - t0, t.frame_ar(2, 3));
  std::vector<Time> starts;
  for (const auto& tx : team.medium.log())
    if (tx.start >= t0 && tx.start < f.back().second) starts.push_back(tx.start - t0);
  const Time ta = t.turnaround;
  const Time rd = t.response_delay();
  ASSERT_EQ(starts.size(), 1u + 2 * 2 + 1 + 3);  // sync, 2 x (poll, reply), query, 3 data
  EXPECT_EQ(starts[0], ta);                      // sync
  EXPECT_EQ(starts[1], t.sync + ta);             // poll robot 1
  const Time poll_end = t.sync + ta + team.medium.radio(0).airtime(4);
  EXPECT_EQ(starts[2], poll_end + rd + ta);              // reply: arrival + turnaround + guard
  EXPECT_EQ(starts[3], t.sync + t.poll + t.reply + ta);  // poll robot 2
  const Time jq = t.sync + 2 * (t.poll + t.reply);
  EXPECT_EQ(starts[5], jq + ta);
  const Time data0 = jq + t.join_query + t.join_reply;
  // join slot unused; data slots: leader, then robots 1 and 2
  EXPECT_EQ(starts[6], data0 + ta);
  EXPECT_EQ(starts[7], data0 + t.data + ta);
  EXPECT_EQ(starts[8], data0 + 2 * t.data + ta);
}

TEST(Mac, JoinerIsPolledFromTheFrameAfterItsJoinReply) {
  FakeTeam team(2);
  team[0].power_on();
  team.at(2.0, [&] { team[1].power_on(); });
  team.sim.run_until(Time::s(6));
  ASSERT_EQ(team.log.added.size(), 1u);
  EXPECT_EQ(team[1].role(), Role::follower);
  EXPECT_EQ(team[1].leader(), 0);
  // The member was added at the end of a join slot; the next frame polls it.
  const Time added = team.log.added[0].second;
  Time next_frame = Time::max();
  for (const auto& f : team.log.frames)
    if (f.second >= added) next_frame = std::min(next_frame, f.second);
  bool polled = false;
  for (const auto& tx : team.medium.log()) {
    if (tx.start == next_frame + team.t().sync + team.t().turnaround && tx.from == 0) {
      const auto m = decode(tx.payload, team[0].layout());
      polled = m && m->type == MsgType::poll && m->id == 1;
    }
  }
  EXPECT_TRUE(polled);
  EXPECT_EQ(team.log.joins, 1);
}

TEST(Mac, DeadFollowerIsRemovedAfterTheConfiguredNumberOfMissedPolls) {
  for (const int misses : {1, 3}) {
    MacParams p;
    p.missed_polls = misses;
    FakeTeam team(3, p);
    team[0].power_on();
    team.at(2.0, [&] { team[1].power_on(); });
    team.at(4.0, [&] { team[2].power_on(); });
    team.at(10.0, [&] { team[2].power_off(); });
    team.sim.run_until(Time::s(30));
    ASSERT_EQ(team.log.removed.size(), 1u) << misses;
    EXPECT_EQ(team.log.removed[0].first, 2);
    // Polls of robot 2 after its death: exactly `misses`.
    int polls = 0;
    for (const auto& tx : team.medium.log()) {
      // polls whose reply slot ends after the death
      if (tx.from != 0 || tx.start + team.t().poll + team.t().reply <= Time::s(10)) continue;
      const auto m = decode(tx.payload, team[0].layout());
      polls += m && m->type == MsgType::poll && m->id == 2;
    }
    EXPECT_EQ(polls, misses);
    EXPECT_EQ(team[0].members(), std::vector<RobotId>{1});
  }
}

TEST(Mac, KilledLeaderIsReplacedAndTheTeamReforms) {
  FakeTeam team(4);
  team[0].power_on();
  for (int i = 1; i < 4; ++i) team.at(2.0 * i, [&, i] { team[i].power_on(); });
  team.at(12.0, [&] { team[0].power_off(); });
  team.sim.run_until(Time::s(30));
  ASSERT_EQ(team.leaders(), 1);
  RobotId l = 0;
  for (int i = 1; i < 4; ++i)
    if (team[i].role() == Role::leader) l = static_cast<RobotId>(i);
  EXPECT_NE(l, 0);
  EXPECT_EQ(team[l].members().size(), 2u);
  for (int i = 1; i < 4; ++i) {
    if (i == l) continue;
    EXPECT_EQ(team[i].role(), Role::follower);
    EXPECT_EQ(team[i].leader(), l);
  }
  EXPECT_EQ(team.log.lost.size(), 3u);
}

TEST(Mac, IdenticalLoneLeadersWithoutJitterNeverHearEachOther) {
  MacParams p;
  p.claim_slots_min = 1;    // no randomness in the listen time: both claim together
  p.lone_jitter_slots = 1;  // and no jitter: identical frames, forever deaf to each other
  p.lone_relinquish_frames = 0;
  FakeTeam team(2, p);
  team[0].power_on();
  team[1].power_on();
  team.sim.run_until(Time::s(1));
  EXPECT_EQ(team.leaders(), 2);
  team.sim.run_until(Time::s(60));
  EXPECT_EQ(team.leaders(), 2);
}

TEST(Mac, SimultaneousPowerUpEndsWithOneLeaderTheLowerIdYielding) {
  MacParams p;
  p.claim_slots_min = 1;  // both claim leadership at the same instant
  FakeTeam team(2, p);
  team[0].power_on();
  team[1].power_on();
  team.sim.run_until(Time::s(1));
  EXPECT_EQ(team.leaders(), 2);
  team.sim.run_until(Time::s(60));
  EXPECT_EQ(team.leaders(), 1);
  EXPECT_EQ(team[1].role(), Role::leader);
  EXPECT_EQ(team[0].role(), Role::follower);
  ASSERT_FALSE(team.log.yields.empty());
  EXPECT_EQ(team.log.yields[0].first, 0);
}

TEST(Mac, DualLeadersWithJitterResolveToOneLeader) {
  FakeTeam team(2);
  team[0].power_on();
  team[1].power_on();
  team.sim.run_until(Time::s(60));
  EXPECT_EQ(team.leaders(), 1);
}

TEST(Mac, CollidingJoinersBackOffAndAllEventuallyJoin) {
  FakeTeam team(6);
  team[0].power_on();
  team.at(2.0, [&] {
    for (int i = 1; i < 6; ++i) team[i].power_on();
  });
  team.sim.run_until(Time::s(120));
  EXPECT_EQ(team[0].members().size(), 5u);
  EXPECT_GT(team.log.join_fails, 0);
}

TEST(Mac, FalselyRemovedFollowerRejoins) {
  FakeTeam team(2);
  team[0].power_on();
  team.at(2.0, [&] { team[1].power_on(); });
  bool dropped = false;
  team.medium.set_drop_filter([&](const FakeMedium::Transmission& tx, int to) {
    if (dropped || to != 0 || tx.from != 1 || tx.start < Time::s(8)) return false;
    const auto m = decode(tx.payload, Layout{});
    if (!m || m->type != MsgType::poll_reply) return false;
    dropped = true;  // one lost poll reply
    return true;
  });
  team.sim.run_until(Time::s(20));
  ASSERT_EQ(team.log.removed.size(), 1u);
  EXPECT_EQ(team[0].members(), std::vector<RobotId>{1});
  EXPECT_EQ(team[1].role(), Role::follower);
}

TEST(Mac, SignBoardsArriveOncePerFrameWithTheirReceptionTime) {
  FakeTeam team(3);
  team[0].power_on();
  team.at(2.0, [&] { team[1].power_on(); });
  team.at(4.0, [&] { team[2].power_on(); });
  team[2].post({1, 0x04, 65, 128});
  team.sim.run_until(Time::s(10));
  const auto c = team[1].latest(2);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->board, (SignBoard{1, 0x04, 65, 128}));
  EXPECT_LE(c->received, team.sim.now());
  EXPECT_EQ(team[1].peers(), (std::vector<RobotId>{0, 2}));
  EXPECT_FALSE(team[1].latest(1).has_value());
}

TEST(Mac, SyncAssignedScheduleFormsATeamAndDropsADeadMember) {
  MacParams p;
  p.schedule = Schedule::sync_assigned;
  FakeTeam team(4, p);
  team[0].power_on();
  for (int i = 1; i < 4; ++i) team.at(2.0 * i, [&, i] { team[i].power_on(); });
  team.sim.run_until(Time::s(12));
  ASSERT_EQ(team[0].members().size(), 3u);
  for (int i = 1; i < 4; ++i) EXPECT_EQ(team[i].role(), Role::follower);
  const auto& f = team.log.frames;
  EXPECT_EQ(f.back().second - f[f.size() - 2].second, team.t().frame_sa(3));
  ASSERT_TRUE(team[3].latest(1).has_value());
  team[2].power_off();
  team.sim.run_until(Time::s(16));
  EXPECT_EQ(team[0].members(), (std::vector<RobotId>{1, 3}));
  // The freed slot is reused by the next joiner.
  team[2].power_on();
  team.sim.run_until(Time::s(24));
  EXPECT_EQ(team[0].members(), (std::vector<RobotId>{1, 2, 3}));
}

TEST(Mac, SyncAssignedLeaderDeathIsFollowedByANewTeam) {
  MacParams p;
  p.schedule = Schedule::sync_assigned;
  FakeTeam team(4, p);
  team[0].power_on();
  for (int i = 1; i < 4; ++i) team.at(2.0 * i, [&, i] { team[i].power_on(); });
  team.at(12.0, [&] { team[0].power_off(); });
  team.sim.run_until(Time::s(60));
  EXPECT_EQ(team.leaders(), 1);
  int followers = 0;
  for (int i = 1; i < 4; ++i) followers += team[i].role() == Role::follower;
  EXPECT_EQ(followers, 2);
}

}  // namespace
}  // namespace gremlins::mac
