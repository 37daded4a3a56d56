#include "behavior/motivation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "behavior/alliance_team.hpp"

namespace gremlins::behavior {
namespace {

using des::Time;

AllianceParams params(int sets) {
  AllianceParams p;
  p.sets.assign(static_cast<std::size_t>(sets), SetParams{});
  return p;
}

PeerClaim claim(RobotId peer, SetId set, std::uint8_t completed, double first_heard_s,
                double received_s) {
  PeerClaim c;
  c.peer = peer;
  c.set = set;
  c.completed = completed;
  c.first_heard = Time::from_seconds(first_heard_s);
  c.received = Time::from_seconds(received_s);
  return c;
}

TEST(GammaEff, IsOnePlusTheWeightsOfCompletedSets) {
  AllianceParams p = params(4);
  p.class_weights = {{1, 2, 4, 8}};
  EXPECT_DOUBLE_EQ(gamma_eff(p, 0, 0b0000), 1.0);
  EXPECT_DOUBLE_EQ(gamma_eff(p, 0, 0b0001), 2.0);
  EXPECT_DOUBLE_EQ(gamma_eff(p, 0, 0b0101), 1.0 + 1 + 4);
  EXPECT_DOUBLE_EQ(gamma_eff(p, 0, 0b1111), 16.0);
  // Missing weights (and sets outside a class) count 1, the thesis's docking choice.
  EXPECT_DOUBLE_EQ(gamma_eff(p, 3, 0b11), 3.0);
}

TEST(GammaEff, MaxOneGammaIsGammaAsPrintedOnceASetIsDone) {
  AllianceParams p = params(4);
  p.class_weights = {{1, 1, 1, 1}};
  p.readings.divisor = ProgressDivisor::max_one_gamma;
  EXPECT_DOUBLE_EQ(gamma_eff(p, 0, 0b0000), 1.0);  // gamma 0: the normal rate
  EXPECT_DOUBLE_EQ(gamma_eff(p, 0, 0b0001), 1.0);
  EXPECT_DOUBLE_EQ(gamma_eff(p, 0, 0b0111), 3.0);  // docking-align: three stages done
  p.readings.divisor = ProgressDivisor::one_plus_gamma;
  EXPECT_DOUBLE_EQ(gamma_eff(p, 0, 0b0111), 4.0);
  p.class_weights = {{0.1, 0.1, 0.1, 0.1}};
  p.readings.divisor = ProgressDivisor::max_one_gamma;
  EXPECT_DOUBLE_EQ(gamma_eff(p, 0, 0b0111), 1.0);  // 0.3 < 1
}

TEST(Impatience, PhiFromTaskCountsFromThePeersFirstBoardAboutTheTask) {
  AllianceParams p = params(3);
  p.sets[0].phi_s = 10;
  p.sets[0].delta_slow = 2;
  const TaskTable t(3, {{"c", {1, 2, 3}}});
  // The peer entered set 2 at 8 s; its first board about the class was at 1 s.
  PeerClaim c = claim(4, 2, 0b1, 8, 11.5);
  c.task_first_heard = Time::s(1);
  p.readings.phi_from = PhiFrom::set;
  EXPECT_EQ(impatience(p, t, 1, {&c, 1}, Time::s(12)).reason, RateReason::slow);
  p.readings.phi_from = PhiFrom::task;
  EXPECT_EQ(impatience(p, t, 1, {&c, 1}, Time::from_seconds(10.9)).reason, RateReason::slow);
  EXPECT_EQ(impatience(p, t, 1, {&c, 1}, Time::s(11)).reason, RateReason::fast);
}

TEST(Impatience, FastWithoutClaims) {
  AllianceParams p = params(3);
  p.sets[0].delta_fast = 7;
  const TaskTable t(3, {{"c", {1, 2, 3}}});
  const auto r = impatience(p, t, 1, {}, Time::s(100));
  EXPECT_EQ(r.reason, RateReason::fast);
  EXPECT_DOUBLE_EQ(r.rate, 7);
}

TEST(Impatience, SlowDividedByProgressWhileTheCurrentSetIsRecent) {
  AllianceParams p = params(3);
  p.sets[0].delta_slow = 6;
  p.sets[0].phi_s = 30;
  p.class_weights = {{1, 1, 1}};
  const TaskTable t(3, {{"c", {1, 2, 3}}});
  // Peer 4 in set 3 with sets 1 and 2 done, first heard in it 10 s ago: 6 / (1 + 2) = 2.
  const std::vector<PeerClaim> c{claim(4, 3, 0b011, 90, 99.5)};
  const auto r = impatience(p, t, 1, c, Time::s(100));
  EXPECT_EQ(r.reason, RateReason::slow);
  EXPECT_DOUBLE_EQ(r.rate, 2);
  EXPECT_EQ(r.by, 4);
}

TEST(Impatience, FastAgainOncePhiHasPassedInOneSet) {
  AllianceParams p = params(2);
  p.sets[0].phi_s = 30;
  const TaskTable t(2, {{"c", {1, 2}}});
  // First heard in its set exactly phi ago: not after t - phi, so no longer patient.
  const std::vector<PeerClaim> c{claim(1, 2, 0b1, 70, 99.9)};
  EXPECT_EQ(impatience(p, t, 1, c, Time::s(100)).reason, RateReason::fast);
  const std::vector<PeerClaim> c2{claim(1, 2, 0b1, 70.001, 99.9)};
  EXPECT_EQ(impatience(p, t, 1, c2, Time::s(100)).reason, RateReason::slow);
}

TEST(Impatience, SlowestOfSeveralPerformersAndPerPeerRates) {
  AllianceParams p = params(2);
  p.sets[0].delta_slow = 8;
  p.class_weights = {{1, 1}};
  p.delta_slow_by_peer = {{5, kIdle, 1.0}};
  const TaskTable t(2, {{"c", {1, 2}}});
  // Peer 2: 8 / 1; peer 3: 8 / 2 = 4; peer 5: its own rate 1 / 2 = 0.5: min is 0.5.
  const std::vector<PeerClaim> c{claim(2, 1, 0, 95, 99), claim(3, 2, 0b1, 95, 99),
                                 claim(5, 2, 0b1, 95, 99)};
  const auto r = impatience(p, t, 1, c, Time::s(100));
  EXPECT_DOUBLE_EQ(r.rate, 0.5);
  EXPECT_EQ(r.by, 5);
}

TEST(Acquiescence, LambdaAlwaysPsiOnlyWithAClaim) {
  SetParams s;
  s.psi_s = 10;
  s.lambda_s = 60;
  const Time tie = Time::s(5);
  const std::vector<PeerClaim> none;
  const std::vector<PeerClaim> later{claim(2, 1, 0, 50, 55)};
  auto give = [&](double now, const std::vector<PeerClaim>& c, AcquiesceRule r) {
    return acquiescence(s, r, 1, Time::s(0), Time::s(0), tie, c, Time::from_seconds(now));
  };
  EXPECT_EQ(give(59, none, AcquiesceRule::later_claims), GiveUp::no);
  EXPECT_EQ(give(60.001, none, AcquiesceRule::later_claims), GiveUp::lambda);
  EXPECT_EQ(give(10, later, AcquiesceRule::later_claims), GiveUp::no);  // not more than psi
  EXPECT_EQ(give(10.001, later, AcquiesceRule::later_claims), GiveUp::psi);
}

TEST(Acquiescence, LaterClaimsRuleBreaksSimultaneousStartsByIdentity) {
  SetParams s;
  s.psi_s = 10;
  const Time entered = Time::s(100);
  const Time tie = Time::s(5);
  const Time now = Time::s(120);
  // Claim first heard 1 s after our entry: a near-simultaneous start.
  const std::vector<PeerClaim> from_lower{claim(1, 1, 0, 101, 119)};
  const std::vector<PeerClaim> from_higher{claim(9, 1, 0, 101, 119)};
  EXPECT_EQ(acquiescence(s, AcquiesceRule::later_claims, 5, entered, entered, tie, from_lower, now),
            GiveUp::psi);
  EXPECT_EQ(
      acquiescence(s, AcquiesceRule::later_claims, 5, entered, entered, tie, from_higher, now),
      GiveUp::no);
  // A claim older than our entry is not a takeover under later_claims, but is under any_claim.
  const std::vector<PeerClaim> older{claim(1, 1, 0, 90, 119)};
  EXPECT_EQ(acquiescence(s, AcquiesceRule::later_claims, 5, entered, entered, tie, older, now),
            GiveUp::no);
  EXPECT_EQ(acquiescence(s, AcquiesceRule::any_claim, 5, entered, entered, tie, older, now),
            GiveUp::psi);
  // A claim well after our entry (beyond the tie window) counts whatever the ids.
  const std::vector<PeerClaim> takeover{claim(9, 1, 0, 110, 119)};
  EXPECT_EQ(acquiescence(s, AcquiesceRule::later_claims, 5, entered, entered, tie, takeover, now),
            GiveUp::psi);
}

TEST(ChooseActivation, HighestRatioThenLowestId) {
  AllianceParams p = params(4);
  p.sets[1].theta = 10;
  p.sets[2].theta = 20;
  p.sets[3].theta = 10;
  std::vector<double> m{0, 0, 12, 24, 12};
  const std::vector<SetId> cand{2, 3, 4};
  EXPECT_EQ(choose_activation(m, p, cand), 2);  // 1.2 = 1.2 = 1.2 (24/20): lowest id
  m[3] = 30;                                    // 1.5
  EXPECT_EQ(choose_activation(m, p, cand), 3);
  m = {0, 0, 9, 19, 9.99};
  EXPECT_EQ(choose_activation(m, p, cand), kIdle);
}

}  // namespace
TEST(RateSpread, FactorIsLogUniformAndDrawnPerRobotFromItsOwnStream) {
  EXPECT_DOUBLE_EQ(rate_factor(0.5, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(rate_factor(0.5, 1.0), 1.5);
  EXPECT_DOUBLE_EQ(rate_factor(0.5, 0.0), 1.0 / 1.5);
  AllianceConfig c;
  const des::RandomStreams streams(3, 0);
  EXPECT_DOUBLE_EQ(rate_factor_of(c, 0, &streams), 1.0);  // rate_spread 0: off
  c.rate_spread = 1.0;
  EXPECT_DOUBLE_EQ(rate_factor_of(c, 0, nullptr), 1.0);  // no streams: off
  std::vector<double> f;
  for (std::size_t r = 0; r < 50; ++r) {
    f.push_back(rate_factor_of(c, r, &streams));
    EXPECT_GE(f.back(), 0.5);
    EXPECT_LE(f.back(), 2.0);
  }
  // Distinct robots, distinct factors; about half above 1.
  const auto above = std::count_if(f.begin(), f.end(), [](double x) { return x > 1; });
  EXPECT_GT(above, 15);
  EXPECT_LT(above, 35);
  EXPECT_NE(f[0], f[1]);
  // The factor scales both rates of every set, and the per-peer rates.
  c.delta_slow_by_peer = {{4, 2.0}};
  const AllianceParams p = alliance_params_for(c, 7, 3, &streams);
  ASSERT_EQ(p.sets.size(), 3u);
  for (const auto& s : p.sets) {
    EXPECT_DOUBLE_EQ(s.delta_fast, 12.8 * f[7]);
    EXPECT_DOUBLE_EQ(s.delta_slow, 6.4 * f[7]);
  }
  EXPECT_DOUBLE_EQ(p.delta_slow_by_peer[0].delta_slow, 2.0 * f[7]);
  // Another run draws other factors.
  const des::RandomStreams other(3, 1);
  EXPECT_NE(rate_factor_of(c, 7, &other), f[7]);
}

}  // namespace gremlins::behavior
