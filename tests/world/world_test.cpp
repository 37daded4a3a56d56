#include "world/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace gremlins::world {
namespace {

constexpr double kPi = std::numbers::pi;

// Brute-force state of everything next_motion_event watches, at time t.
struct MotionState {
  bool contact, boundary;
  Bumpers b;
  bool operator==(const MotionState& o) const {
    return contact == o.contact && boundary == o.boundary && b.front_left == o.b.front_left &&
           b.front_right == o.b.front_right && b.stair == o.b.stair;
  }
};

MotionState motion_state(const World& w, int id, double t) {
  const Quad q = w.footprint().quad(w.pose(id, t));
  double d = w.arena().wall_distance(q);
  for (int k = 0; k < w.size(); ++k)
    if (w.root(k) != w.root(id))
      d = std::min(d, signed_distance(q, w.footprint().quad(w.pose(k, t))));
  return {d <= w.params().prediction.contact_slop_m, w.in_boundary_zone(id, t), w.bumpers(id, t)};
}

// First time after t0 (sampled every dt) at which the state differs from the state at t0.
template <class F>
double first_change(F state, double t0, double t1, double dt) {
  const auto s0 = state(t0);
  for (double t = t0 + dt; t <= t1; t += dt)
    if (!(state(t) == s0)) return t;
  return std::numeric_limits<double>::infinity();
}

TEST(World, ContactWithTheWallIsPredictedExactly) {
  World w({}, 1);
  const double side = w.arena().side();
  w.place(0, {{side - 0.5, 0.3}, 0}, 0);
  w.set_motion(0, 0, 0.1, 0);
  // Boundary zone first (front face 5 cm from the wall), then the contact at slop.
  double t = 0;
  WorldEvent e = w.next_motion_event(0, t);
  while (e.kind == WorldEventKind::horizon || e.kind == WorldEventKind::switches)
    e = w.next_motion_event(0, t = e.t);
  EXPECT_EQ(e.kind, WorldEventKind::boundary);
  EXPECT_NEAR(e.t, (0.5 - 0.06 - 0.05) / 0.1, 1e-6);
  do e = w.next_motion_event(0, t = e.t);
  while (e.kind != WorldEventKind::contact);
  EXPECT_NEAR(e.t, (0.5 - 0.06 - 5e-4) / 0.1, 1e-6);
  w.stop(0, e.before);
  EXPECT_TRUE(w.blocked(0));
  const Bumpers b = w.bumpers(0, e.t + 1);
  EXPECT_TRUE(b.front_left && b.front_right);
  EXPECT_FALSE(b.stair);  // y = 0.3 is beside the staircase, not on the riser
  // Driving on into the wall is a contact straight away; reversing is free.
  w.set_motion(0, e.t + 1, 0.1, 0);
  EXPECT_EQ(w.next_motion_event(0, e.t + 1).kind, WorldEventKind::contact);
  EXPECT_LT(w.next_motion_event(0, e.t + 1).t, e.t + 1 + 1e-3);
  w.set_motion(0, e.t + 1, -0.1, 0);
  EXPECT_NE(w.next_motion_event(0, e.t + 1).kind, WorldEventKind::contact);
}

TEST(World, TheRiserPressesTheStairSwitch) {
  World w({}, 1);
  const double side = w.arena().side();
  w.place(0, {{side - 0.3, side / 2}, 0}, 0);
  w.set_motion(0, 0, 0.1, 0);
  double t = 0;
  WorldEvent e;
  do e = w.next_motion_event(0, t = e.kind == WorldEventKind::none ? 0 : e.t);
  while (e.kind != WorldEventKind::contact);
  w.stop(0, e.before);
  EXPECT_TRUE(w.bumpers(0, e.t).stair);
  EXPECT_TRUE(w.arena().on_riser(w.pose(0, e.t).to_world(w.footprint().front_centre())));
}

TEST(World, MotionEventsMatchBruteForceSamplingOnRandomScenes) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  int compared = 0;
  for (int scene = 0; scene < 16; ++scene) {
    World w({}, 4);
    // Non-overlapping placement on a lattice of 18 cm near a corner (walls, riser and
    // robots all within reach in 2 s).
    for (int i = 0; i < 4; ++i)
      w.place(i,
              {{0.12 + (i % 2) * 0.18 + 0.02 * u(rng), 0.12 + (i / 2) * 0.18 + 0.02 * u(rng)},
               2 * kPi * u(rng)},
              0);
    for (int i = 0; i < 4; ++i) w.set_motion(i, 0, 0.16 * (u(rng) - 0.3), 3 * (u(rng) - 0.5));
    const WorldEvent e = w.next_motion_event(0, 0);
    const double end = e.kind == WorldEventKind::horizon ? 2.0 : e.t + 1e-3;
    const double bf = first_change([&](double t) { return motion_state(w, 0, t); }, 0, end, 5e-5);
    if (e.kind == WorldEventKind::horizon) {
      EXPECT_TRUE(std::isinf(bf)) << "scene " << scene << " brute force " << bf;
    } else {
      // The sampled change lies in (true time, true time + 5e-5].
      EXPECT_NEAR(e.t, bf, 6e-5) << "scene " << scene << " kind " << to_string(e.kind);
      ++compared;
    }
  }
  EXPECT_GT(compared, 5);
}

// Emitter A at x = 0.5 facing +x, front quadrant on; receiver robot B at x = 1.0 facing A.
struct Beam : ::testing::Test {
  World w{{}, 3};
  void SetUp() override {
    w.place(0, {{0.5, 0.75}, 0}, 0);
    w.place(1, {{1.0, 0.75}, kPi}, 0);
    w.place(2, {{0.75, 1.3}, 0}, 0);
    w.set_leds(0, {LedState::bit(Quadrant::front), false});
  }
};

TEST_F(Beam, FrontReceiverSeesTheFrontQuadrant) {
  // LED 0 at 11.25 deg: the line to B's front receiver is 12.3 deg off its axis (< 15).
  EXPECT_TRUE(w.sees(1, int(ReceiverId::front), 0, 0, 0));
  EXPECT_TRUE(w.sees(1, int(ReceiverId::front), 0, 15, 0));
  EXPECT_FALSE(w.sees(1, int(ReceiverId::front), 0, 1, 0));  // 33.75 deg LED misses
  EXPECT_EQ(w.visible(1, 0), 1u << int(ReceiverId::front));
  w.set_leds(0, {LedState::bit(Quadrant::rear), false});
  EXPECT_EQ(w.visible(1, 0), 0u);
}

TEST_F(Beam, ARobotInBetweenOccludes) {
  w.place(2, {{0.75, 0.75}, kPi / 2}, 0);
  EXPECT_EQ(w.visible(1, 0), 0u);
  // C turned across the beams, spanning y in [0.74, 0.86] over x in [0.70, 0.80]: the
  // beams of LED 0 (y 0.7578 -> 0.75) and LED 15 (0.7422 -> 0.75) both cross it.
  w.place(2, {{0.75, 0.80}, kPi / 2}, 0);
  EXPECT_EQ(w.visible(1, 0), 0u);
  // C from y = 0.7535: LED 0's beam is at y 0.7548 at x = 0.70, so it is cut; LED 15's stays
  // below 0.7478 and gets through.
  w.place(2, {{0.75, 0.8135}, kPi / 2}, 0);
  EXPECT_FALSE(w.sees(1, int(ReceiverId::front), 0, 0, 0));
  EXPECT_TRUE(w.sees(1, int(ReceiverId::front), 0, 15, 0));
  EXPECT_EQ(w.visible(1, 0), 1u << int(ReceiverId::front));
  // C from y = 0.76: both clear.
  w.place(2, {{0.75, 0.82}, kPi / 2}, 0);
  EXPECT_TRUE(w.sees(1, int(ReceiverId::front), 0, 0, 0));
}

TEST_F(Beam, OutOfRangeAndOutOfTheReceiverCone) {
  WorldParams p;
  p.optics.led_range_m = 0.4;
  World near(p, 2);
  near.place(0, {{0.5, 0.75}, 0}, 0);
  near.place(1, {{1.0, 0.75}, kPi}, 0);
  near.set_leds(0, {LedState::bit(Quadrant::front), false});
  EXPECT_EQ(near.visible(1, 0), 0u);        // 0.42 m > 0.4 m
  w.place(1, {{1.0, 0.75}, kPi + 0.9}, 0);  // 51.6 deg off: outside the 45 deg reception cone
  EXPECT_FALSE(w.sees(1, int(ReceiverId::front), 0, 0, 0));
}

TEST_F(Beam, FineLedIsNarrow) {
  w.set_leds(0, {0, true});
  w.place(1, {{0.2, 0.75}, 0}, 0);  // behind A, facing it
  EXPECT_EQ(w.visible(1, 0), 1u << int(ReceiverId::front));
  w.place(1, {{0.2, 0.75 + 0.06}, 0}, 0);  // 6 cm off at 26 cm: 13 deg > 10 deg
  EXPECT_EQ(w.visible(1, 0), 0u);
}

TEST_F(Beam, OpticalEventsMatchBruteForceSampling) {
  // B drives across A's front beams, C crosses the line of sight: every change found.
  w.place(1, {{1.0, 0.35}, kPi / 2}, 0);
  w.set_motion(1, 0, 0.12, 0.4);
  w.place(2, {{0.75, 1.0}, -kPi / 2}, 0);
  w.set_motion(2, 0, 0.1, 0);
  double t = 0;
  int changes = 0;
  while (t < 6) {
    const WorldEvent e = w.next_optical_event(1, t);
    if (e.kind == WorldEventKind::none) break;
    const double bf = first_change([&](double s) { return w.visible(1, s); }, t, e.t + 1e-3, 5e-5);
    if (e.kind == WorldEventKind::optics) {
      EXPECT_NEAR(e.t, bf, 6e-5) << "at " << t;
      ++changes;
    } else {
      EXPECT_TRUE(std::isinf(bf) || bf > e.t) << "missed a change at " << bf;
    }
    t = e.t;
  }
  EXPECT_GE(changes, 2);
}

TEST(World, RobotsStopOnContactWithEachOther) {
  World w({}, 2);
  w.place(0, {{0.4, 0.7}, 0}, 0);
  w.place(1, {{0.7, 0.7}, kPi}, 0);
  w.set_motion(0, 0, 0.1, 0);
  WorldEvent e{0, 0, WorldEventKind::none};
  do e = w.next_motion_event(0, e.t);
  while (e.kind != WorldEventKind::contact);
  // Gap 0.3 - 0.12 = 0.18 m, minus the slop.
  EXPECT_NEAR(e.t, (0.18 - 5e-4) / 0.1, 1e-6);
  w.stop(0, e.before);
  const Bumpers b = w.bumpers(0, e.t);
  EXPECT_TRUE(b.front_left && b.front_right && !b.stair);
  std::vector<int> aff;
  w.affected_by(0, e.t, aff);
  EXPECT_EQ(aff, (std::vector<int>{0, 1}));
}

TEST(World, DrivingDeeperIntoAContactIsAContactAtOnce) {
  // Two robots stopped inside the contact slop of each other (their two predictions found
  // the same crossing a hair apart): driving on into the other is a contact straight away,
  // backing off is free.
  World w({}, 2);
  w.place(0, {{0.4, 0.7}, 0}, 0);
  w.place(1, {{0.4 + 0.12 + 2e-4, 0.7}, kPi}, 0);
  w.set_motion(0, 1, 0.1, 0);
  const WorldEvent e = w.next_motion_event(0, 1);
  EXPECT_EQ(e.kind, WorldEventKind::contact);
  EXPECT_EQ(e.t, 1.0);
  w.set_motion(0, 1, -0.1, 0);
  EXPECT_NE(w.next_motion_event(0, 1).kind, WorldEventKind::contact);
  // The one at rest is not in contact by its own motion: no event for it.
  EXPECT_NE(w.next_motion_event(1, 1).kind, WorldEventKind::contact);
}

TEST(World, AContactIsNotReportedTwiceAtTheSameInstant) {
  // A robot that a turn drives into a wall: the contact is reported once; the same command
  // again at that instant leaves it stopped and pressing (no second contact, which would
  // answer each re-command with another contact in zero time); a command away from the
  // wall at that instant, or the deeper one a moment later, is accepted.
  World w({}, 1);
  const double side = w.arena().side();
  w.place(0, {{side - 0.5, 0.3}, 0}, 0);
  ASSERT_TRUE(w.set_motion(0, 0, 0.1, 0));
  double t = 0;
  WorldEvent e = w.next_motion_event(0, t);
  while (e.kind != WorldEventKind::contact) e = w.next_motion_event(0, t = e.t);
  w.stop(0, e.t);
  const Pose at = w.pose(0, e.t);
  // Turning in place swings a front corner deeper into the wall: a contact at once when
  // commanded later, so the same command right at the contact would loop.
  EXPECT_FALSE(w.set_motion(0, e.t, 0, -0.5));
  EXPECT_TRUE(w.blocked(0));
  EXPECT_FALSE(w.segment(0).moving());
  EXPECT_EQ(w.next_motion_event(0, e.t).kind, WorldEventKind::none);
  EXPECT_FALSE(w.set_motion(0, e.t, 0.1, 0));
  EXPECT_EQ(w.pose(0, e.t + 5).p.x, at.p.x);
  // Reversing leaves the contact: accepted.
  EXPECT_TRUE(w.set_motion(0, e.t, -0.1, 0));
  EXPECT_FALSE(w.blocked(0));
  EXPECT_NE(w.next_motion_event(0, e.t).kind, WorldEventKind::contact);
  // Pressing again later: accepted, and a contact at once, reported once more.
  w.stop(0, e.t);
  const double later = e.t + 0.5;
  EXPECT_TRUE(w.set_motion(0, later, 0.1, 0));
  const WorldEvent again = w.next_motion_event(0, later);
  EXPECT_EQ(again.kind, WorldEventKind::contact);
  EXPECT_EQ(again.t, later);
  w.stop(0, later);
  EXPECT_FALSE(w.set_motion(0, later, 0.1, 0));
}

TEST(World, CoupledRobotMovesWithItsPartner) {
  World w({}, 2);
  const double slop = 5e-4;
  w.place(0, {{0.8, 0.7}, 0}, 0);
  // Follower 1.5 cm off the centre line, touching the rear plate.
  w.place(1, {{0.8 - 0.12 - slop, 0.7 + 0.015}, 0}, 0);
  const Alignment a = w.couple(1, 0, 0);
  ASSERT_TRUE(a.aligned) << a.reason;
  EXPECT_EQ(w.root(1), 0);
  const Pose p1 = w.pose(1, 0);
  EXPECT_NEAR(p1.p.x, 0.7, 1e-12);  // the taper centred it at the 10 cm pitch
  EXPECT_NEAR(p1.p.y, 0.7, 1e-12);
  w.set_motion(0, 1, 0.05, 0.2);
  const Pose l = w.pose(0, 5), f = w.pose(1, 5);
  const Pose rel = relative(l, f);
  EXPECT_NEAR(rel.p.x, -0.10, 1e-12);
  EXPECT_NEAR(rel.p.y, 0, 1e-12);
  EXPECT_NEAR(rel.theta, 0, 1e-12);
  w.decouple(1, 6);
  EXPECT_EQ(w.root(1), 1);
  EXPECT_FALSE(w.segment(1).moving());
}

TEST(World, CouplingFailsBeyondTheTaper) {
  World w({}, 2);
  w.place(0, {{0.8, 0.7}, 0}, 0);
  w.place(1, {{0.8 - 0.12 - 5e-4, 0.7 + 0.025}, 0}, 0);
  const Alignment a = w.couple(1, 0, 0);
  EXPECT_FALSE(a.aligned);
  EXPECT_EQ(w.root(1), 1);
}

}  // namespace
}  // namespace gremlins::world

namespace gremlins::world {
namespace {

// Drives `n` robots with random commands for `span` seconds, re-predicting only the bodies
// affected_by() lists (motion and optics apart), and checks before every command that each
// pending prediction still agrees with a fresh one: the lists are complete.
// A pending prediction `b` still holds if a fresh one `a` agrees with it, or if `b` is only a
// horizon event (a re-prediction then) where nothing is left to happen.
bool same(const WorldEvent& a, const WorldEvent& b) {
  if (b.kind == WorldEventKind::horizon && a.kind == WorldEventKind::none) return true;
  return a.kind == b.kind && (a.t == b.t || std::abs(a.t - b.t) <= 1e-6);
}

void check_affected_lists(int n, bool many_emitters, std::uint64_t seed, double span) {
  World w({}, n);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const double side = w.arena().side();
  std::vector<Vec2> placed;
  for (int i = 0; i < n; ++i) {
    Vec2 p;
    for (bool ok = false; !ok;) {
      p = {0.15 + (side - 0.3) * u(rng), 0.15 + (side - 0.3) * u(rng)};
      ok = true;
      for (const Vec2& q : placed) ok = ok && norm(p - q) > 0.17;
    }
    placed.push_back(p);
    w.place(i, {p, 2 * kPi * u(rng)}, 0);
    if (many_emitters && i % 2 == 0)
      w.set_leds(i, {static_cast<std::uint8_t>(1 + i % 15), i % 4 == 0});
    w.set_listening(i, static_cast<std::uint8_t>(i % 3 == 0 ? 0x0f : 1u << (i % 4)));
  }
  w.set_leds(0, {0x0f, true});
  std::vector<WorldEvent> motion(n), optics(n);
  std::vector<double> motion_at(n, 0), optics_at(n, 0);
  for (int i = 0; i < n; ++i) {
    motion[i] = w.next_motion_event(i, 0);
    optics[i] = w.next_optical_event(i, 0);
  }
  std::vector<int> am, ao;
  int checked = 0;
  for (double t = 0.05; t < span; t += 0.05 + 0.2 * u(rng)) {
    // Every pending prediction whose event lies ahead must be what a fresh prediction from
    // the same time gives in the current world.
    for (int i = 0; i < n; ++i) {
      if (motion[i].t > t + 1e-6) {
        const WorldEvent f = w.next_motion_event(i, motion_at[i]);
        ASSERT_TRUE(same(f, motion[i]))
            << "motion of " << i << " at " << t << ": " << f.t << " " << to_string(f.kind)
            << " instead of " << motion[i].t << " " << to_string(motion[i].kind);
        ++checked;
      }
      if (optics[i].t > t + 1e-6) {
        const WorldEvent f = w.next_optical_event(i, optics_at[i]);
        ASSERT_TRUE(same(f, optics[i]))
            << "optics of " << i << " at " << t << ": " << f.t << " " << to_string(f.kind)
            << " instead of " << optics[i].t << " " << to_string(optics[i].kind);
        ++checked;
      }
    }
    const int k = static_cast<int>(u(rng) * n);
    const double r = u(rng);
    if (r < 0.1 && k % 2 == 0) {
      w.set_leds(k, {static_cast<std::uint8_t>(u(rng) * 16), u(rng) < 0.5});
    } else {
      const double v = r < 0.4 ? 0 : 0.12 * (u(rng) - 0.2), om = 3 * (u(rng) - 0.5);
      w.set_motion(k, t, v, om);
    }
    w.affected_by(k, t, am, ao);
    for (int j : am) {
      motion[j] = w.next_motion_event(j, t);
      motion_at[j] = t;
    }
    for (int j : ao) {
      optics[j] = w.next_optical_event(j, t);
      optics_at[j] = t;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(World, AffectedListsKeepEveryPredictionValid) {
  check_affected_lists(6, false, 11, 20);
  check_affected_lists(12, true, 12, 20);
  check_affected_lists(30, true, 13, 8);
  check_affected_lists(30, false, 14, 8);
}

}  // namespace
}  // namespace gremlins::world

namespace gremlins::world {
namespace {

// visible() restricted to the listened receivers.
std::uint8_t heard(const World& w, int id, double t) {
  return w.visible(id, t) & w.listening(id);
}

TEST(World, OnlyListenedReceiversArePredicted) {
  // Leader at rest with all four quadrants; robot 1 spins in place 0.6 m away: each of its
  // receivers sees the leader in turn.
  World w({}, 2);
  w.place(0, {{0.5, 0.75}, 0}, 0);
  w.place(1, {{1.1, 0.75}, 0}, 0);
  w.set_leds(0, {0x0f, false});
  w.set_motion(1, 0, 0, 2.0);
  const WorldEvent all = w.next_optical_event(1, 0);
  ASSERT_EQ(all.kind, WorldEventKind::optics);
  // Listening to the front receiver only: the first event is the first change of bit 0.
  w.set_listening(1, 1u << int(ReceiverId::front));
  EXPECT_EQ(w.listening(1), 1u);
  const WorldEvent front = w.next_optical_event(1, 0);
  ASSERT_EQ(front.kind, WorldEventKind::optics);
  EXPECT_GE(front.t, all.t);
  const double bf = first_change([&](double s) { return heard(w, 1, s); }, 0, 4, 5e-5);
  EXPECT_NEAR(front.t, bf, 6e-5);
  // Nothing listened: nothing predicted.
  w.set_listening(1, 0);
  EXPECT_EQ(w.next_optical_event(1, 0).kind, WorldEventKind::none);
}

TEST(World, TurnInPlaceCrossingsAreFoundInFewEvaluations) {
  // A robot spinning in place against a leader at rest: the receiver cone crossings are
  // solved in closed form (centre_cone.hpp), so a prediction needs a handful of
  // evaluations, and every crossing matches brute-force sampling.
  World w({}, 2);
  w.place(0, {{0.5, 0.75}, 0}, 0);
  w.place(1, {{1.2, 0.9}, 0.3}, 0);
  w.set_leds(0, {0x0f, true});
  w.set_listening(1, 1u << int(ReceiverId::port));
  w.set_motion(1, 0, 0, -1.8);
  double t = 0;
  int events = 0;
  while (t < 8) {
    const auto before = w.stats().optical_evaluations;
    const WorldEvent e = w.next_optical_event(1, t);
    ASSERT_NE(e.kind, WorldEventKind::none);
    EXPECT_LE(w.stats().optical_evaluations - before, 8) << "at " << t;
    if (e.kind == WorldEventKind::optics) {
      const double bf = first_change([&](double s) { return heard(w, 1, s); }, t, e.t + 1e-3, 2e-5);
      EXPECT_NEAR(e.t, bf, 3e-5);
      ++events;
    }
    t = e.t;
  }
  EXPECT_GE(events, 4);
}

TEST(World, OpticalEventsMatchBruteForceWithManyEmitters) {
  // Random scenes of eight robots, half of them emitting random quadrants and fine LEDs,
  // all moving (spins, arcs, lines), each listening to a random set of receivers: the
  // first predicted change of the listened bits is the first sampled one.
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0, 1);
  int compared = 0;
  for (int scene = 0; scene < 24; ++scene) {
    World w({}, 8);
    for (int i = 0; i < 8; ++i) {
      w.place(i,
              {{0.2 + (i % 4) * 0.35 + 0.05 * u(rng), 0.3 + (i / 4) * 0.5 + 0.05 * u(rng)},
               2 * kPi * u(rng)},
              0);
      if (i % 2 == 0) w.set_leds(i, {static_cast<std::uint8_t>(1 + u(rng) * 15), u(rng) < 0.5});
      w.set_listening(i, static_cast<std::uint8_t>(1 + u(rng) * 15));
      const double kind = u(rng);
      const double v = kind < 0.3 ? 0 : 0.12 * (u(rng) - 0.3);
      w.set_motion(i, 0, v, kind < 0.6 ? 3 * (u(rng) - 0.5) : 0);
    }
    const int id = 1 + 2 * (scene % 4);
    double t = 0;
    for (int k = 0; k < 3 && t < 2; ++k) {
      const WorldEvent e = w.next_optical_event(id, t);
      const double end = e.kind == WorldEventKind::horizon ? e.t : e.t + 1e-3;
      const double bf = first_change([&](double s) { return heard(w, id, s); }, t, end, 2e-4);
      if (e.kind == WorldEventKind::optics) {
        EXPECT_NEAR(e.t, bf, 2.1e-4) << "scene " << scene << " from " << t;
        ++compared;
      } else {
        EXPECT_TRUE(std::isinf(bf) || bf >= e.t) << "scene " << scene << " missed " << bf;
        break;
      }
      t = e.t;
    }
  }
  EXPECT_GT(compared, 20);
}

}  // namespace
}  // namespace gremlins::world
