// The bursts join scheme (params.hpp): a mass power-up forms one team quickly, no silence
// exceeds one burst, and the dead-leader prediction holds at two team sizes.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <string>

#include "mac/fake_radio.hpp"
#include "mac/mac.hpp"
#include "mac/predictions.hpp"

namespace gremlins::mac {
namespace {

using des::Time;

struct Frames final : MacObserver {
  std::vector<std::pair<RobotId, Time>> frames, leaders;
  void frame_started(RobotId l, Time t, std::size_t) override { frames.emplace_back(l, t); }
  void became_leader(RobotId r, Time t) override { leaders.emplace_back(r, t); }
};

struct Team {
  des::Simulator sim;
  FakeMedium medium;
  Frames log;
  std::vector<std::unique_ptr<Mac>> macs;
  Team(int n, const MacParams& p, std::uint64_t seed) : medium(sim) {
    const des::RandomStreams streams(seed, 0);
    for (int i = 0; i < n; ++i) {
      auto& r = medium.add();
      macs.push_back(std::make_unique<Mac>(sim, r, static_cast<RobotId>(i), p,
                                           SlotTiming::from(r, p),
                                           streams.stream("mac/robot/" + std::to_string(i)), &log));
    }
  }
  Mac& operator[](int i) { return *macs[static_cast<std::size_t>(i)]; }
  int size() const { return static_cast<int>(macs.size()); }
  // One leader whose members are every other robot, each following it.
  bool formed() const {
    int leader = -1;
    for (int i = 0; i < size(); ++i)
      if (macs[static_cast<std::size_t>(i)]->role() == Role::leader) {
        if (leader >= 0) return false;
        leader = i;
      }
    if (leader < 0 || macs[static_cast<std::size_t>(leader)]->members().size() + 1 !=
                          static_cast<std::size_t>(size()))
      return false;
    for (const auto& m : macs)
      if (m->id() != leader && (m->role() != Role::follower || m->leader() != leader)) return false;
    return true;
  }
  Time run_until_formed(Time limit) {
    while (sim.now() < limit) {
      sim.run_until(sim.now() + Time::ms(250));
      if (formed()) return sim.now();
    }
    return Time::max();
  }
};

// The 1000-robot limit in miniature: bursts of 4 join slots (instead of 32) make a team of
// 80 meet the ceiling that 32 slots set at about 1000 robots.
double t_span(const LatencyPrediction& p) {
  return p.max_s - p.min_s;
}

MacParams small_bursts(JoinScheme s) {
  MacParams p;
  p.join_scheme = s;
  p.join_slots_max = 4;
  p.join_share = 0.5;
  return p;
}

Time mass_power_up(int n, const MacParams& p, std::uint64_t seed, Time limit) {
  Team team(n, p, seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < n; ++i)
    team.sim.schedule_at(Time::from_seconds(u(rng)), [&team, i] { team[i].power_on(); });
  return team.run_until_formed(limit);
}

TEST(JoinBursts, MassPowerUpFormsOneTeamWithEveryRobotJoinedOverSeeds) {
  const Time limit = Time::s(1200);
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Time bursts = mass_power_up(80, small_bursts(JoinScheme::bursts), seed, limit);
    ASSERT_LT(bursts, limit) << "seed " << seed;
    // measured: 67-96 s (adaptive with the same 4 slots per frame: 494 s on seed 1)
    EXPECT_LT(bursts, Time::s(160)) << "seed " << seed;
  }
  const Time adaptive = mass_power_up(80, small_bursts(JoinScheme::adaptive), 1, limit);
  EXPECT_GT(adaptive, Time::s(250));
}

TEST(JoinBursts, NoSilenceOfARunningTeamExceedsOneBurst) {
  const MacParams p = small_bursts(JoinScheme::bursts);
  Team team(41, p, 7);
  std::vector<RobotId> members;
  for (int i = 1; i <= 10; ++i) members.push_back(static_cast<RobotId>(i));
  team[0].start_as_leader(members);
  for (int i = 1; i <= 10; ++i) team[i].start_as_follower(0, 10, 0);
  team.sim.schedule_at(Time::s(1), [&] {
    for (int i = 11; i < 41; ++i) team[i].power_on();  // 30 joiners at once
  });
  ASSERT_LT(team.run_until_formed(Time::s(600)), Time::s(600));
  const SlotTiming& t = team[0].timing();
  const Layout l = t.layout;
  ASSERT_TRUE(l.join_bursts);
  Time end, gap;
  int queries = 0, later_bursts = 0;
  for (const auto& x : team.medium.log()) {
    if (end > Time::zero()) gap = std::max(gap, x.start - end);
    end = std::max(end, x.end);
    const auto m = decode(x.payload, l);
    if (m && m->type == MsgType::join_query) {
      ++queries;
      later_bursts += m->bursts > 0;
    }
  }
  EXPECT_GT(later_bursts, 0);  // some frames had several bursts
  EXPECT_GT(queries, 0);
  EXPECT_LT(gap, t.longest_silence());
  EXPECT_LT(t.longest_silence(), Time::from_seconds(p.listen_s));
  // the cap (and the longest frame) grew with the team, the silence did not
  EXPECT_GT(t.join_slots_cap(40), 8 * t.join_slots_max);
}

// Dead leader at a uniform instant of a frame: the new leader's first frame comes within
// the predicted [min, max] and the mean is near the predicted mean, at two team sizes.
// With `sync_loss` each follower loses the dying leader's last sync with that
// probability (the case traced at N = 1000, docs/mac.md).
void leader_deaths(int n, int trials, double sync_loss) {
  MacParams p;  // the defaults
  double sum = 0;
  LatencyPrediction pred;
  int early = 0;
  for (int k = 0; k < trials; ++k) {
    Team team(n, p, 100 + static_cast<std::uint64_t>(k));
    std::vector<RobotId> members;
    for (int i = 1; i < n; ++i) members.push_back(static_cast<RobotId>(i));
    team[0].start_as_leader(members);
    for (int i = 1; i < n; ++i) team[i].start_as_follower(0, static_cast<std::uint32_t>(n - 1), 0);
    const SlotTiming& t = team[0].timing();
    pred = predict_leader_detection(t, p, n - 1, sync_loss);
    const Time f = t.frame_full(n - 1);
    std::mt19937_64 rng(static_cast<std::uint64_t>(k));
    const Time kill =
        3 * f + Time::ns(std::uniform_int_distribution<std::int64_t>(0, f.count_ns())(rng));
    const Layout l = t.layout;
    std::bernoulli_distribution lost(sync_loss);
    team.medium.set_drop_filter([&](const FakeMedium::Transmission& x, int) {
      if (x.from != 0 || x.start >= kill || x.start + t.frame_longest(n - 1) < kill) return false;
      const auto m = decode(x.payload, l);
      return m && m->type == MsgType::sync && lost(rng);
    });
    team.sim.schedule_at(kill, [&] { team[0].power_off(); });
    team.sim.run_until(kill + Time::from_seconds(pred.max_s + 5));
    Time first = Time::max();
    RobotId who = 0;
    for (const auto& [r, at] : team.log.frames)
      if (r != 0 && at > kill && at < first) {
        first = at;
        who = r;
      }
    ASSERT_NE(first, Time::max()) << n << " " << k;
    early += who != 1;  // robot 1 ranks first in the poll list
    const double lat = (first - kill).to_seconds();
    EXPECT_GE(lat, pred.min_s - 1e-9) << n << " " << k;
    EXPECT_LE(lat, pred.max_s + 1e-9) << n << " " << k;
    sum += lat;
  }
  const double mean = sum / trials;
  EXPECT_NEAR(mean, pred.mean_s, 0.25 * t_span(pred)) << n << " " << sync_loss;
  if (sync_loss > 0) {
    EXPECT_GT(early, 0) << n;  // some claims came a frame early
  } else {
    EXPECT_EQ(early, 0) << n;
  }
}

TEST(LeaderDetection, PredictionHoldsAtTwoTeamSizes) {
  leader_deaths(5, 12, 0.0);
  leader_deaths(25, 6, 0.0);
}

TEST(LeaderDetection, AFollowerThatLostTheLastSyncClaimsAFrameEarlyAsPredicted) {
  leader_deaths(5, 12, 0.3);
  leader_deaths(25, 8, 0.1);
}

}  // namespace
}  // namespace gremlins::mac
