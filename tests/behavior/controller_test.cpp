#include "behavior/controller.hpp"

#include <gtest/gtest.h>

#include <map>
#include <vector>

namespace gremlins::behavior {
namespace {

using des::Time;

class FakeComms : public Comms {
 public:
  void post(const Board& b) override { posts.push_back(b); }
  void claims(TaskId task, Time now, Time since, std::vector<PeerClaim>& out) override {
    for (const auto& c : by_task[task])
      if (c.received <= now && c.received > since) out.push_back(c);
  }
  double broadcast_period_s() const override { return 1; }
  bool send_request(RobotId, std::uint8_t, std::uint8_t) override { return false; }
  void on_request(RequestHandler) override {}
  std::map<TaskId, std::vector<PeerClaim>> by_task;
  std::vector<Board> posts;
};

class FakeSensors : public Sensors {
 public:
  bool applicable(TaskId t, SetId) const override { return !blocked.count(t); }
  std::map<TaskId, bool> blocked;
};

struct Log : AllianceObserver {
  void activated(RobotId, SetId s, Time t, ActivationCause c) override {
    acts.push_back({s, t, static_cast<int>(c)});
  }
  void deactivated(RobotId, SetId s, Time t, EndCause c) override {
    ends.push_back({s, t, static_cast<int>(c)});
  }
  void motivation(RobotId, SetId s, Time t, double m, double rate, double, RateReason r) override {
    points.push_back({s, t, m, rate, r});
  }
  struct Ev {
    SetId s;
    Time t;
    int cause;
  };
  struct Pt {
    SetId s;
    Time t;
    double m, rate;
    RateReason reason;
  };
  std::vector<Ev> acts, ends;
  std::vector<Pt> points;
};

// A stage that completes after `d`.
struct Timed : BehaviorSet {
  Timed(des::Simulator& sim, SetId s, Time d) : sim(sim), s(s), d(d) {}
  void activate(Controller& c) override {
    ++activations;
    ev = sim.schedule(d, [this, &c] { c.complete(s); });
  }
  void deactivate() override { sim.cancel(ev); }
  des::Simulator& sim;
  SetId s;
  Time d;
  des::EventId ev;
  int activations = 0;
};

// Keeps task 1's first claim fresh (received within tau) as a medium would: received
// just before every whole second up to `until_s`.
void keep_fresh(des::Simulator& sim, FakeComms& comms, int until_s) {
  for (int s = 1; s <= until_s; ++s)
    sim.schedule_at(Time::s(s) - Time::ms(1),
                    [&comms, s] { comms.by_task[1][0].received = Time::s(s) - Time::ms(1); });
}

AllianceParams params(int sets) {
  AllianceParams p;
  p.sets.assign(static_cast<std::size_t>(sets), SetParams{});
  p.update_period_s = 1;
  p.tau_s = 5;
  return p;
}

TEST(Controller, FastImpatienceCrossesThresholdAtTheExpectedUpdate) {
  des::Simulator sim;
  const TaskTable t(1, {});
  AllianceParams p = params(1);
  p.sets[0].theta = 10;
  p.sets[0].delta_fast = 2;  // +2 per 1 s update: 10 reached at the 5th update
  FakeComms comms;
  FakeSensors sensors;
  Log log;
  Controller c(sim, 0, t, p, comms, sensors, &log);
  c.start(Time::ms(500));
  sim.run_until(Time::ms(4400));
  EXPECT_EQ(c.active(), kIdle);
  EXPECT_DOUBLE_EQ(c.motivation(1), 8);
  sim.run_until(Time::ms(4600));
  EXPECT_EQ(c.active(), 1);
  ASSERT_EQ(log.acts.size(), 1u);
  EXPECT_EQ(log.acts[0].t, Time::ms(4500));
  EXPECT_EQ(comms.posts.back().active_set, 1);
}

TEST(Controller, SlowWhileAPeerPerformsAndResetOncePerPeerAndSet) {
  des::Simulator sim;
  const TaskTable t(2, {{"c", {1, 2}}});
  AllianceParams p = params(2);
  p.sets[0].theta = 100;
  p.sets[0].delta_fast = 50;
  p.sets[0].delta_slow = 4;
  p.sets[0].phi_s = 1000;
  FakeComms comms;
  FakeSensors sensors;
  Log log;
  Controller c(sim, 0, t, p, comms, sensors, &log);
  PeerClaim k;
  k.peer = 7;
  k.set = 1;
  k.first_heard = Time::s(0);
  k.received = Time::s(0);
  comms.by_task[1] = {k};
  c.start(Time::zero());
  // Keep the claim fresh (received within tau) by updating it as a medium would.
  keep_fresh(sim, comms, 30);
  sim.run_until(Time::ms(10'500));
  // Update at 0: first heard -> reset to 0; then +4 at 1..10 s.
  EXPECT_DOUBLE_EQ(c.motivation(1), 40);
  // The same peer heard in the same set again does not reset; a new set does, once.
  sim.schedule_at(Time::ms(10'700), [&comms] {
    comms.by_task[1][0].set = 2;
    comms.by_task[1][0].completed = 0b1;
    comms.by_task[1][0].first_heard = Time::ms(10'700);
  });
  sim.run_until(Time::ms(11'500));
  EXPECT_DOUBLE_EQ(c.motivation(1), 0);
  sim.run_until(Time::ms(15'500));
  // gamma_eff = 1 + 1 (default weight 1): 4 / 2 = 2 per update.
  EXPECT_DOUBLE_EQ(c.motivation(1), 8);
  int resets = 0;
  for (const auto& pt : log.points) resets += pt.reason == RateReason::reset;
  EXPECT_EQ(resets, 2);
}

TEST(Controller, ThesisReadingsResetOncePerPeerAndCountPhiFromTheTask) {
  // The scenario above under the thesis's readings, phi 12 s: the peer's second set does
  // not reset m, its rate stays delta_slow / max(1, 1) = 4, and phi runs out 12 s after
  // the peer's first board about the class (at 0), not after its second set.
  des::Simulator sim;
  const TaskTable t(2, {{"c", {1, 2}}});
  AllianceParams p = params(2);
  p.sets[0].theta = 100;
  p.sets[0].delta_fast = 50;
  p.sets[0].delta_slow = 4;
  p.sets[0].phi_s = 12;
  p.readings = Readings::thesis();
  FakeComms comms;
  FakeSensors sensors;
  Log log;
  Controller c(sim, 0, t, p, comms, sensors, &log);
  PeerClaim k;
  k.peer = 7;
  k.set = 1;
  comms.by_task[1] = {k};
  c.start(Time::zero());
  keep_fresh(sim, comms, 30);
  sim.schedule_at(Time::ms(10'700), [&comms] {
    comms.by_task[1][0].set = 2;
    comms.by_task[1][0].completed = 0b1;
    comms.by_task[1][0].first_heard = Time::ms(10'700);
  });
  sim.run_until(Time::ms(10'500));
  EXPECT_DOUBLE_EQ(c.motivation(1), 40);  // reset at 0, then +4 at 1..10 s
  sim.run_until(Time::ms(11'500));
  EXPECT_DOUBLE_EQ(c.motivation(1), 44);  // no reset for the peer's second set
  sim.run_until(Time::ms(12'500));
  EXPECT_DOUBLE_EQ(c.motivation(1), 94);  // at 12 s phi has run out: delta_fast
  sim.run_until(Time::ms(13'500));
  ASSERT_EQ(log.acts.size(), 1u);
  EXPECT_EQ(log.acts[0].t, Time::s(13));
  int resets = 0;
  for (const auto& pt : log.points) resets += pt.reason == RateReason::reset;
  EXPECT_EQ(resets, 1);
}

TEST(Controller, WindowClaimsCountAPeerThatLeftUntilTauLatestBoardDropsItAtOnce) {
  // The peer claims the task until 5 s (its last board about it arrives at 4.999 s), then
  // its boards show another task. latest_board: fast from the update at 6 s; window:
  // slow until tau (5 s) after that last board, fast from the update at 10 s.
  for (const ClaimRule rule : {ClaimRule::latest_board, ClaimRule::window}) {
    des::Simulator sim;
    const TaskTable t(1, {});
    AllianceParams p = params(1);
    p.sets[0].theta = 1000;
    p.sets[0].delta_fast = 10;
    p.sets[0].delta_slow = 1;
    p.readings.claims = rule;
    FakeComms comms;
    FakeSensors sensors;
    Controller c(sim, 0, t, p, comms, sensors);
    PeerClaim k;
    k.peer = 3;
    k.set = 1;
    comms.by_task[1] = {k};
    c.start(Time::zero());
    keep_fresh(sim, comms, 5);
    sim.schedule_at(Time::ms(5'500), [&comms] { comms.by_task[1][0].current = false; });
    sim.run_until(Time::ms(9'500));
    const bool window = rule == ClaimRule::window;
    EXPECT_DOUBLE_EQ(c.motivation(1), window ? 9 : 5 + 4 * 10) << claims_name(rule);
    sim.run_until(Time::ms(10'500));
    EXPECT_DOUBLE_EQ(c.motivation(1), window ? 19 : 5 + 5 * 10) << claims_name(rule);
  }
}

TEST(Controller, ThesisVariantFollowsAHandComputedFiveStageTrajectory) {
  // A peer runs a five-stage class and stalls in the fourth (docking-align): stages
  // first heard at 0, 9.5, 19.5 and 29.5 s. Thesis readings, unit weights, delta_slow 6,
  // phi 100 s, theta 200, updates every 1 s from 0: one reset (at 0), then
  //   1..9 s:   6 / max(1, 0) = 6 per update        m(9)  = 54
  //   10..19 s: 6 / max(1, 1) = 6                   m(19) = 114
  //   20..29 s: 6 / max(1, 2) = 3                   m(29) = 144
  //   30.. s:   6 / max(1, 3) = 2                   m reaches 200 at 30 + 27 = 57 s.
  des::Simulator sim;
  const TaskTable t(5, {{"docking", {1, 2, 3, 4, 5}}});
  AllianceParams p = params(5);
  for (auto& s : p.sets) {
    s.theta = 200;
    s.delta_fast = 50;
    s.delta_slow = 6;
    s.phi_s = 100;
  }
  p.class_weights = {{1, 1, 1, 1, 1}};
  p.readings = Readings::thesis();
  FakeComms comms;
  FakeSensors sensors;
  Log log;
  Controller c(sim, 0, t, p, comms, sensors, &log);
  PeerClaim k;
  k.peer = 2;
  k.set = 1;
  comms.by_task[1] = {k};
  c.start(Time::zero());
  keep_fresh(sim, comms, 80);
  for (int stage = 2; stage <= 4; ++stage)
    sim.schedule_at(Time::ms(10'000 * (stage - 1) - 500), [&comms, stage] {
      auto& cl = comms.by_task[1][0];
      cl.set = static_cast<SetId>(stage);
      cl.completed = static_cast<std::uint8_t>((1u << (stage - 1)) - 1);
      cl.first_heard = Time::ms(10'000 * (stage - 1) - 500);
    });
  const double expected[][2] = {{9.5, 54}, {19.5, 114}, {29.5, 144}, {40.5, 166}};
  for (const auto& [at, m] : expected) {
    sim.run_until(Time::from_seconds(at));
    EXPECT_DOUBLE_EQ(c.motivation(1), m) << "t = " << at;
  }
  sim.run_until(Time::s(60));
  ASSERT_EQ(log.acts.size(), 1u);
  EXPECT_EQ(log.acts[0].s, 1);
  EXPECT_EQ(log.acts[0].t, Time::s(57));
}

TEST(Controller, SilentPeerIsGoneAfterTau) {
  des::Simulator sim;
  const TaskTable t(1, {});
  AllianceParams p = params(1);
  p.sets[0].theta = 1000;
  p.sets[0].delta_fast = 10;
  p.sets[0].delta_slow = 1;
  p.tau_s = 3;
  FakeComms comms;
  FakeSensors sensors;
  Controller c(sim, 0, t, p, comms, sensors);
  PeerClaim k;
  k.peer = 1;
  k.set = 1;
  k.first_heard = Time::s(0);
  k.received = Time::ms(100);  // never heard again
  comms.by_task[1] = {k};
  c.start(Time::ms(200));
  sim.run_until(Time::ms(3'050));  // updates at 0.2 (reset), 1.2, 2.2 (slow, +1 each)
  EXPECT_DOUBLE_EQ(c.motivation(1), 2);
  sim.run_until(Time::ms(5'250));  // 3.2: 3.1 s since received > tau: fast; 4.2, 5.2 too
  EXPECT_DOUBLE_EQ(c.motivation(1), 32);
}

TEST(Controller, OrderingRunsTheClassInOrderAndClearsProgressOnExit) {
  des::Simulator sim;
  const TaskTable t(3, {{"c", {1, 2, 3}}});
  AllianceParams p = params(3);
  p.sets[0].delta_fast = 1000;  // activates at the first update
  FakeComms comms;
  FakeSensors sensors;
  Log log;
  Controller c(sim, 0, t, p, comms, sensors, &log);
  Timed s1(sim, 1, Time::s(2)), s2(sim, 2, Time::s(3)), s3(sim, 3, Time::s(4));
  c.set_action(1, &s1);
  c.set_action(2, &s2);
  c.set_action(3, &s3);
  c.start(Time::zero());
  sim.run_until(Time::ms(4'000));
  EXPECT_EQ(c.active(), 2);
  EXPECT_EQ(c.completed(), 0b1);
  EXPECT_EQ(comms.posts.back().completed, 0b1);
  ASSERT_GE(log.acts.size(), 2u);
  EXPECT_EQ(log.acts[1].t, Time::s(2));  // same instant as set 1's completion
  EXPECT_EQ(log.acts[1].cause, static_cast<int>(ActivationCause::ordered));
  sensors.blocked[1] = true;  // the task is done once the class completes
  sim.run_until(Time::ms(9'500));
  EXPECT_EQ(c.active(), kIdle);
  EXPECT_EQ(c.completed(), 0);
  EXPECT_EQ(comms.posts.back().active_set, kIdle);
  EXPECT_EQ(s1.activations + s2.activations + s3.activations, 3);
  // Later sets are never entered by impatience.
  for (const auto& a : log.acts)
    if (a.s != 1) {
      EXPECT_EQ(a.cause, static_cast<int>(ActivationCause::ordered));
    }
}

TEST(Controller, AcquiescesAfterLambdaAndAfterPsiToATakeover) {
  des::Simulator sim;
  const TaskTable t(2, {{"c", {1, 2}}});
  AllianceParams p = params(2);
  p.sets[0].delta_fast = 1000;
  p.sets[0].lambda_s = 20;
  p.sets[0].psi_s = 5;
  FakeComms comms;
  FakeSensors sensors;
  Log log;
  Controller c(sim, 3, t, p, comms, sensors, &log);
  c.start(Time::zero());  // activates set 1 at t = 0 and stalls (no action)
  sim.run_until(Time::ms(20'500));
  EXPECT_TRUE(log.ends.empty());
  sim.run_until(Time::ms(21'500));
  ASSERT_EQ(log.ends.size(), 1u);
  EXPECT_EQ(log.ends[0].cause, static_cast<int>(EndCause::acquiesced_lambda));
  EXPECT_EQ(log.ends[0].t, Time::s(21));  // first update with more than lambda in the set
  // It re-activates at the next update (fast impatience); a peer takes over at 40 s.
  PeerClaim k;
  k.peer = 9;
  k.set = 1;
  k.first_heard = Time::s(40);
  k.received = Time::s(40);
  sim.schedule_at(Time::s(40), [&comms, k] { comms.by_task[1] = {k}; });
  for (int s = 41; s < 60; ++s)
    sim.schedule_at(Time::s(s) - Time::ms(1),
                    [&comms, s] { comms.by_task[1][0].received = Time::s(s) - Time::ms(1); });
  sim.run_until(Time::ms(41'500));
  // Re-activated at 22 s; the takeover claim (first heard 18 s after that entry) makes it
  // yield at the first update with it in view, 40 s (the claim's event was scheduled
  // before that update's, so it runs first), before lambda would at 43 s.
  ASSERT_EQ(log.ends.size(), 2u);
  EXPECT_EQ(log.ends[1].cause, static_cast<int>(EndCause::acquiesced_psi));
  EXPECT_EQ(log.ends[1].t, Time::s(40));
}

TEST(Controller, OneActiveSetAtATimeAndSuppressionZeroesTheOthers) {
  des::Simulator sim;
  const TaskTable t(3, {});
  AllianceParams p = params(3);
  for (auto& s : p.sets) s.delta_fast = 30;
  p.sets[2].delta_fast = 40;
  FakeComms comms;
  FakeSensors sensors;
  Controller c(sim, 0, t, p, comms, sensors);
  c.start(Time::zero());
  sim.run_until(Time::ms(3'500));  // 4 updates: set 3 reaches 160 >= 128 first (at 3 s)
  EXPECT_EQ(c.active(), 3);
  EXPECT_EQ(c.motivation(1), 0);
  EXPECT_EQ(c.motivation(2), 0);
  sim.run_until(Time::s(30));
  EXPECT_EQ(c.motivation(1), 0);  // still suppressed while 3 is active (lambda 60)
}

TEST(Controller, APeerThatClaimsAndFailsForeverCannotHoldAnObserverBack) {
  des::Simulator sim;
  const TaskTable t(2, {{"c", {1, 2}}});
  AllianceParams p = params(2);
  p.sets[0].theta = 100;
  p.sets[0].delta_slow = 5;  // 20 s of patience with a peer in its first set
  p.sets[0].phi_s = 1000;
  FakeComms comms;
  FakeSensors sensors;
  Log log;
  Controller c(sim, 0, t, p, comms, sensors, &log);
  PeerClaim k;
  k.peer = 2;
  k.set = 1;
  comms.by_task[1] = {k};
  // The peer fails and re-claims set 1 every 3 s, for ever: each claim is fresh, but the
  // same (peer, set, instance) resets the observer only once.
  for (int s = 0; s < 100; ++s) {
    sim.schedule_at(Time::ms(500) + Time::s(s), [&comms, s] {
      auto& x = comms.by_task[1][0];
      if (s % 3 == 0) x.first_heard = Time::ms(500) + Time::s(s);
      x.received = Time::ms(500) + Time::s(s);
    });
  }
  c.start(Time::zero());
  sim.run_until(Time::s(60));
  ASSERT_FALSE(log.acts.empty());
  EXPECT_EQ(log.acts[0].s, 1);
  // Heard (and reset) at the first update, 0 s, then +5 per second: 100 reached at 20 s.
  EXPECT_EQ(log.acts[0].t, Time::s(20));
}

TEST(Controller, InstanceChangeForgetsWhoWasHeardAndIgnoresOtherInstances) {
  des::Simulator sim;
  const TaskTable t(1, {});
  AllianceParams p = params(1);
  p.sets[0].theta = 1000;
  p.sets[0].delta_slow = 1;
  p.sets[0].delta_fast = 10;
  FakeComms comms;
  FakeSensors sensors;
  Controller c(sim, 0, t, p, comms, sensors);
  PeerClaim k;
  k.peer = 4;
  k.set = 1;
  k.instance = 2;
  k.first_heard = Time::zero();
  k.received = Time::zero();
  comms.by_task[1] = {k};
  c.start(Time::ms(100));
  sim.run_until(Time::ms(2'500));  // instance 0: the claim is another task instance: fast
  EXPECT_DOUBLE_EQ(c.motivation(1), 30);
  c.set_instance(1, 2);
  comms.by_task[1][0].received = Time::ms(2'500);
  sim.run_until(Time::ms(3'500));  // now it counts: reset at 3.1 s
  EXPECT_DOUBLE_EQ(c.motivation(1), 0);
}

}  // namespace
}  // namespace gremlins::behavior
