#include "mac/mac.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <tuple>

#include "mac/fake_radio.hpp"

namespace gremlins::mac {
namespace {

using des::Time;

struct Log final : MacObserver {
  std::vector<std::pair<RobotId, Time>> leaders, yields, removed, added, lost, frames;
  std::vector<std::pair<RobotId, RobotId>> joined_to, left;
  int joins = 0, join_fails = 0;
  void joined(RobotId r, RobotId l, Time) override { joined_to.emplace_back(r, l); }
  void member_left(RobotId, RobotId r, Time) override { left.emplace_back(r, r); }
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
  FakeMedium medium;
  MacParams p;
  Log log;
  std::vector<std::unique_ptr<Mac>> macs;

  explicit FakeTeam(int n, MacParams params = {}, FakeTiming timing = {})
      : medium(sim, timing), p(params) {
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
  team.sim.run_until(Time::s(6));
  ASSERT_EQ(team.log.leaders.size(), 1u);
  const Time wait = team.log.leaders[0].second - Time::ms(3) - Time::from_seconds(team.p.listen_s);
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
  team.sim.run_until(Time::from_seconds(p.listen_s + 0.5));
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
  team.sim.run_until(Time::from_seconds(p.listen_s + 0.5));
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
  MacParams p;
  p.missed_polls = 1;  // the thesis's rule: one lost reply removes
  FakeTeam team(2, p);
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

// Time at which robot 0's team first has `n` members, or Time::max().
Time formed_at(FakeTeam& team, std::size_t n, Time until) {
  while (team.sim.now() < until) {
    team.sim.run_until(team.sim.now() + Time::ms(100));
    if (team[0].role() == Role::leader && team[0].members().size() == n) return team.sim.now();
  }
  return Time::max();
}

TEST(Mac, AdaptiveJoinSlotsAdmitAMassPowerUpFarFasterThanOneJoinSlotPerFrame) {
  Time took[2];
  for (const auto scheme : {JoinScheme::adaptive, JoinScheme::thesis}) {
    MacParams p;
    p.join_scheme = scheme;
    FakeTeam team(41, p);
    team[0].power_on();
    team.at(5.0, [&] {
      for (int i = 1; i < 41; ++i) team[i].power_on();  // 40 robots at once
    });
    took[scheme == JoinScheme::adaptive ? 0 : 1] = formed_at(team, 40, Time::s(3000)) - Time::s(5);
  }
  ASSERT_LT(took[0], Time::s(3000));
  EXPECT_LT(took[0] * 3, took[1]);  // measured: about 60 s against 500 s
}

TEST(Mac, RankedClaimsElectExactlyOneLeaderAfterTheLeaderDies) {
  for (int trial = 0; trial < 5; ++trial) {
    FakeTeam team(12);
    team[0].power_on();
    team.at(2.0, [&] {
      for (int i = 1; i < 12; ++i) team[i].power_on();
    });
    ASSERT_LT(formed_at(team, 11, Time::s(600)), Time::s(600));
    const auto elected = team.log.leaders.size();
    team.at(team.sim.now().to_seconds() + 0.1 + 0.7 * trial, [&] { team[0].power_off(); });
    team.sim.run_until(team.sim.now() + Time::s(60));
    EXPECT_EQ(team.log.leaders.size(), elected + 1) << trial;  // one election, one winner
    for (std::size_t i = 0; i < team.log.leaders.size() && i < 6; ++i)
      std::fprintf(stderr, "leader %d at %.3f\n", team.log.leaders[i].first,
                   team.log.leaders[i].second.to_seconds());
    for (std::size_t i = 0; i < team.log.lost.size() && i < 14; ++i)
      std::fprintf(stderr, "lost %d at %.3f\n", team.log.lost[i].first,
                   team.log.lost[i].second.to_seconds());
    EXPECT_EQ(team.leaders(), 1);
  }
}

TEST(Mac, HandOverMakesTheNamedMemberLeaderAndTheOldLeaderJoinsIt) {
  for (const int to : {2, 4}) {
    FakeTeam team(5);
    team[0].power_on();
    team.at(2.0, [&] {
      for (int i = 1; i < 5; ++i) team[i].power_on();
    });
    ASSERT_LT(formed_at(team, 4, Time::s(300)), Time::s(300));
    EXPECT_FALSE(team[1].hand_over(2));  // only the leader can
    EXPECT_FALSE(team[0].hand_over(7));  // only to a member
    const auto elected = team.log.leaders.size();
    const auto removed = team.log.removed.size();
    ASSERT_TRUE(team[0].hand_over(static_cast<RobotId>(to)));
    team.sim.run_until(team.sim.now() + Time::s(60));
    EXPECT_EQ(team.log.leaders.size(), elected + 1) << to;  // one election, the successor
    EXPECT_EQ(team.log.leaders.back().first, to);
    EXPECT_EQ(team[to].role(), Role::leader);
    EXPECT_EQ(team.leaders(), 1);
    EXPECT_EQ(team[0].role(), Role::follower);
    EXPECT_EQ(team[to].members().size(), 4u) << "everybody, the old leader included";
    EXPECT_EQ(team.log.removed.size(), removed);
  }
}

TEST(Mac, AFollowerThatMissedASyncLeadsAndTheOthersSucceedToItWithoutRemovals) {
  // The leader's last sync before it dies is lost at follower X only: X times out one
  // frame before the others and claims while they still wait for the dead leader. By the
  // succession rule they follow X's adopted team at its first sync: no one else loses a
  // leader, and with missed_polls = 1 no one is removed for missing X's first polls
  // (without the rule: every other follower loses the dead leader later and is removed).
  MacParams p;
  p.missed_polls = 1;
  constexpr int kN = 30;
  FakeTeam team(kN, p);
  team[0].power_on();
  team.at(2.0, [&] {
    for (int i = 1; i < kN; ++i) team[i].power_on();
  });
  ASSERT_LT(formed_at(team, kN - 1, Time::s(900)), Time::s(900));
  const RobotId x = team[0].members().front();  // first in the poll list: claims first
  bool armed = true;
  Time dropped_at;
  team.medium.set_drop_filter([&](const FakeMedium::Transmission& tx, int to) {
    if (!armed || to != x || tx.from != 0) return false;
    const auto m = decode(tx.payload, Layout{});
    if (!m || m->type != MsgType::sync) return false;
    armed = false;
    dropped_at = tx.start;
    team.at(tx.start.to_seconds() + 1.0, [&] { team[0].power_off(); });
    return true;
  });
  const std::size_t lost0 = team.log.lost.size(), removed0 = team.log.removed.size();
  const std::size_t leaders0 = team.log.leaders.size();
  team.sim.run_until(team.sim.now() + Time::s(200));
  ASSERT_FALSE(armed);
  ASSERT_EQ(team.log.leaders.size(), leaders0 + 1);
  EXPECT_EQ(team.log.leaders.back().first, x);
  // X claimed before the others' deadlines: the case the rule is for.
  const Time others_deadline = dropped_at + 2 * team.t().frame_longest(kN - 1);
  ASSERT_LT(team.log.leaders.back().second, others_deadline);
  EXPECT_EQ(team.log.lost.size(), lost0 + 1);  // X only
  // Removals by the new leader (X itself missed the old leader's poll in the frame of
  // the lost sync and may have been removed then).
  std::size_t removed_after = 0;
  for (std::size_t k = removed0; k < team.log.removed.size(); ++k)
    removed_after += team.log.removed[k].second > dropped_at + Time::s(1) ? 1 : 0;
  EXPECT_EQ(removed_after, 0u);
  EXPECT_EQ(team[x].members().size(), static_cast<std::size_t>(kN - 2));
  EXPECT_EQ(team.leaders(), 1);
}

TEST(Mac, LeaveRequestInAJoinSlotRemovesTheMemberAtOnce) {
  FakeTeam team(4);
  team[0].power_on();
  for (int i = 1; i < 4; ++i) team.at(2.0 * i, [&, i] { team[i].power_on(); });
  team.sim.run_until(Time::s(20));
  ASSERT_EQ(team[0].members().size(), 3u);
  team[2].leave();
  team.sim.run_until(Time::s(24));
  ASSERT_EQ(team.log.left.size(), 1u);
  EXPECT_EQ(team.log.left[0].first, 2);
  EXPECT_TRUE(team.log.removed.empty());  // dropped by request, not by missed polls
  EXPECT_EQ(team[2].role(), Role::off);
  EXPECT_EQ(team[0].members(), (std::vector<RobotId>{1, 3}));
}

TEST(Mac, SuperposedSyncsOfLockstepClaimantsMakeAPhantomLeaderWithoutTheCrc) {
  // Robots 1 and 2 claim in the same instant; their syncs OR into a sync from 1|2 = 3.
  for (const bool crc : {false, true}) {
    MacParams p;
    p.claim_slots_min = 1;    // both claim in the same instant
    p.lone_jitter_slots = 1;  // and stay in lockstep
    p.new_leader_jitter_frames = 0;
    p.lone_relinquish_frames = 0;
    p.listen_s = 1.5;  // above the longest silence without jitter
    FakeTiming t;
    t.crc = crc;
    FakeTeam team(5, p, t);
    team.at(0.0, [&] {
      team[1].power_on();
      team[2].power_on();
    });
    team.at(1.0, [&] { team[0].power_on(); });
    team.sim.run_until(Time::s(30));
    bool phantom = false;
    for (const auto& [r, l] : team.log.joined_to) phantom = phantom || l == 3;
    EXPECT_EQ(phantom, !crc) << "crc " << crc;
    if (crc) {
      EXPECT_GT(team[0].stats().packets_rejected, 0u);
    }
  }
}

TEST(Mac, WireIdsOutsideTheFleetAreIgnoredAndSizeNothing) {
  MacParams p;
  p.id_bytes = 2;
  p.fleet_size = 3;
  FakeTeam team(3, p);
  auto& rogue = team.medium.add();  // a radio without a MAC: sends what we like
  team[1].power_on();
  rogue.power_on();
  const Layout l{2, false};
  std::vector<std::uint8_t> data, sync;
  Message d;
  d.type = MsgType::data;
  d.id = 60000;  // a phantom id: 60000 board slots if it sized the store
  encode(d, l, data);
  Message s;
  s.type = MsgType::sync;
  s.id = 2;
  s.count = 65000;  // a team size that would stretch the follower deadline to hours
  encode(s, l, sync);
  team.at(0.5, [&] { rogue.send(data); });
  team.at(1.2, [&] { rogue.send(sync); });
  team.sim.run_until(Time::ms(1500));
  EXPECT_FALSE(team[1].latest(60000).has_value());
  EXPECT_TRUE(team[1].peers().empty());
  EXPECT_EQ(team[1].stats().packets_received, 2u);
  EXPECT_EQ(team[1].stats().packets_rejected, 2u);
  EXPECT_EQ(team[1].role(), Role::listening);  // neither counted as a team's packet
}

TEST(Mac, AddressedRequestsRideInDataSlotsFirstInFirstOut) {
  MacParams p;
  p.request_fields = 1;
  FakeTeam team(3, p);
  team[0].power_on();
  team.at(2.0, [&] { team[1].power_on(); });
  team.at(4.0, [&] { team[2].power_on(); });
  std::vector<std::tuple<RobotId, int, Time>> at2, at1;
  team[2].set_request_hook([&](RobotId from, const MacRequest& q, Time t) {
    at2.emplace_back(from, q.what * 256 + q.arg, t);
  });
  team[1].set_request_hook([&](RobotId from, const MacRequest& q, Time t) {
    at1.emplace_back(from, q.what * 256 + q.arg, t);
  });
  team.at(12.0, [&] {
    EXPECT_TRUE(team[1].request({2, 1, 10}));
    EXPECT_TRUE(team[1].request({2, 2, 20}));
    EXPECT_TRUE(team[0].request({1, 3, 30}));
  });
  team.sim.run_until(Time::s(20));
  ASSERT_EQ(at2.size(), 2u);
  EXPECT_EQ(std::get<0>(at2[0]), 1);
  EXPECT_EQ(std::get<1>(at2[0]), 1 * 256 + 10);
  EXPECT_EQ(std::get<1>(at2[1]), 2 * 256 + 20);
  // One field per data slot: the second request waits a frame.
  EXPECT_GT(std::get<2>(at2[1]) - std::get<2>(at2[0]), team.t().sync + 2 * team.t().poll);
  ASSERT_EQ(at1.size(), 1u);
  EXPECT_EQ(std::get<0>(at1[0]), 0);
  EXPECT_EQ(team[1].stats().requests_sent, 2u);
  EXPECT_EQ(team[2].stats().requests_received, 2u);
  EXPECT_EQ(team[0].stats().requests_received, 0u);
  EXPECT_EQ(team[1].requests_pending(), 0u);
}

TEST(Mac, RequestsNeedFieldsAndABoundedQueue) {
  MacParams p;
  FakeTeam none(1, p);
  EXPECT_FALSE(none[0].request({0, 1, 1}));
  EXPECT_EQ(none[0].stats().requests_dropped, 1u);
  p.request_fields = 2;
  p.request_queue = 3;
  FakeTeam team(1, p);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(team[0].request({0, 1, 1}));
  EXPECT_FALSE(team[0].request({0, 1, 1}));
  EXPECT_EQ(team[0].stats().requests_dropped, 1u);
  team[0].power_off();
  EXPECT_EQ(team[0].requests_pending(), 0u);
}

}  // namespace
}  // namespace gremlins::mac
