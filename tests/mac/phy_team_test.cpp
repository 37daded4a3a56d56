// Whole-stack scenarios: the MAC over PhyRadio over the bit-level PHY (mac::Team).

#include <gtest/gtest.h>

#include "mac/phy_radio.hpp"
#include "mac/predictions.hpp"
#include "mac/team.hpp"

namespace gremlins::mac {
namespace {

using des::Time;

struct Recorder : TeamRecorder {
  std::vector<std::pair<RobotId, Time>> leaders;
  void became_leader(RobotId r, Time t) override {
    TeamRecorder::became_leader(r, t);
    leaders.emplace_back(r, t);
  }
};

TEST(PhyRadio, AirtimeIsTenBitTimesPerFramedByte) {
  des::Simulator sim;
  phy::Channel ch(sim, {}, des::RandomStreams(1, 0));
  PhyRadio r(ch, ch.add_transceiver({0, 0}));
  // preamble 5 + sync 4 + SOM + sender + 7 coded bytes + EOM = 19 bytes = 190 bits
  EXPECT_EQ(r.airtime(7), Time::ns((190 * ch.bit_ps() + 999) / 1000));
}

TEST(PhyRadio, RememberedAirtimesEqualTheComputedOnes) {
  des::Simulator sim;
  phy::PhyParams p;
  p.framing.crc = true;
  p.framing.escaping = true;
  phy::Channel ch(sim, p, des::RandomStreams(1, 0));
  PhyRadio r(ch, ch.add_transceiver({0, 0}));
  const auto sender = static_cast<std::uint8_t>(0x80 | (r.transceiver().id() & 0x7F));
  for (std::size_t n : {40u, 0u, 7u, 40u, 255u, 1u, 7u, 0u})  // asked twice, out of order
    EXPECT_EQ(r.airtime(n), PhyRadio::airtime_for(p, sender, n)) << n;
}

TEST(PhyTeam, ThreeRobotsFormInTheOrderOfFigure5_18) {
  Recorder rec;
  Team team({}, {}, 3, 30, des::RandomStreams(1, 0), &rec);
  for (int i = 0; i < 3; ++i)
    team.sim().schedule_at(Time::s(5 * i), [&team, i] { team.mac(i).power_on(); });
  team.sim().run_until(Time::s(16));
  ASSERT_EQ(rec.leaders.size(), 1u);
  EXPECT_EQ(rec.leaders[0].first, 0);
  ASSERT_EQ(rec.additions.size(), 2u);
  EXPECT_EQ(rec.additions[0].b, 1);
  EXPECT_EQ(rec.additions[1].b, 2);
  // robot 0 alone: listen_s + at most 7 claim slots
  EXPECT_LT(rec.leaders[0].second, Time::from_seconds(mac::MacParams{}.listen_s + 0.7));
  EXPECT_GT(rec.additions[0].t, Time::s(5));
  EXPECT_GT(rec.additions[1].t, Time::s(10));
  // Frames grow by one poll slot per join and never shrink: 0, .., 1, .., 2 members.
  std::size_t prev = 0;
  for (const auto& f : rec.frames) {
    EXPECT_GE(f.members, prev);
    EXPECT_LE(f.members, prev + 1);
    prev = f.members;
  }
  EXPECT_EQ(prev, 2u);
  EXPECT_TRUE(team.formed());
  // The last frame: robot 2 holds robot 1's sign-board, sent in a data slot.
  EXPECT_TRUE(team.mac(2).latest(1).has_value());
  EXPECT_TRUE(rec.removals.empty());
}

TEST(PhyTeam, KilledFollowerIsDroppedWithinThePredictedNumberOfFrames) {
  for (const int misses : {1, 2}) {
    MacParams p;
    p.missed_polls = misses;
    Recorder rec;
    Team team({}, p, 6, 30, des::RandomStreams(2, 0), &rec);
    team.warm_start(0);
    const Time kill = Time::from_seconds(5.3);
    team.sim().schedule_at(kill, [&] { team.mac(3).power_off(); });
    team.sim().run_until(Time::s(20));
    ASSERT_EQ(rec.removals.size(), 1u) << misses;
    EXPECT_EQ(rec.removals[0].b, 3);
    const auto pred = predict_follower_detection(team.timing(), p, 5);
    const double latency = (rec.removals[0].t - kill).to_seconds();
    EXPECT_GE(latency, pred.min_s);
    EXPECT_LE(latency, pred.max_s);
    EXPECT_EQ(team.mac(0).members(), (std::vector<RobotId>{1, 2, 4, 5}));
  }
}

TEST(PhyTeam, KilledLeaderIsReplacedAndTheTeamReforms) {
  Recorder rec;
  Team team({}, {}, 6, 30, des::RandomStreams(3, 0), &rec);
  team.warm_start(0);
  const Time kill = Time::from_seconds(4.1);
  team.sim().schedule_at(kill, [&] { team.mac(0).power_off(); });
  team.sim().run_until(Time::s(30));
  // Warm start does not count as an election. Two followers may claim the same claim
  // slot; every extra leader must then have yielded.
  ASSERT_GE(rec.leaders.size(), 1u);
  EXPECT_EQ(rec.leaders.size() - 1, rec.yields);
  const auto pred = predict_leader_detection(team.timing(), {}, 5);
  const double latency = (rec.leaders[0].second - kill).to_seconds();
  EXPECT_GE(latency, pred.min_s);
  EXPECT_LE(latency, pred.max_s);
  EXPECT_TRUE(team.formed());
  ASSERT_GE(team.leader(), 1);
  EXPECT_EQ(team.mac(team.leader()).members().size(), 4u);
}

TEST(PhyTeam, SignBoardCopiesAreNeitherLostNorDuplicated) {
  for (const auto schedule : {Schedule::ar_tdma, Schedule::sync_assigned}) {
    MacParams p;
    p.schedule = schedule;
    TeamRecorder rec;
    Team team({}, p, 5, 40, des::RandomStreams(4, 0), &rec);
    std::uint8_t frame = 0;
    int checked = 0;
    rec.on_frame = [&](const TeamRecorder::Frame&) {
      // Every robot holds every peer's board of the previous frame, received once per
      // frame: updates == frames so far.
      if (frame >= 2) {
        for (int r = 0; r < 5; ++r) {
          for (int q = 0; q < 5; ++q) {
            if (q == r) continue;
            const auto c = team.mac(r).latest(static_cast<RobotId>(q));
            ASSERT_TRUE(c.has_value());
            EXPECT_EQ(c->board.impatience, static_cast<std::uint8_t>(frame - 1));
            EXPECT_EQ(c->board.active_set, q);
            EXPECT_EQ(c->updates, frame);
            ++checked;
          }
        }
      }
      ++frame;
      for (int r = 0; r < 5; ++r)
        team.mac(r).post(
            {static_cast<std::uint8_t>(r), 0, static_cast<std::uint8_t>(frame - 1), 0});
    };
    team.warm_start(0);
    team.sim().run_until(Time::s(30));
    EXPECT_GT(checked, 20 * 20);
  }
}

}  // namespace
}  // namespace gremlins::mac
