#include "behavior/find_leader_methodical.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "mission_fakes.hpp"

namespace gremlins::behavior {
namespace {

using testing::Harness;

// The last drive or turn of the log.
testing::World::Cmd last_motion(const testing::World& w) {
  for (auto it = w.log.rbegin(); it != w.log.rend(); ++it)
    if (it->what == 'd' || it->what == 't') return *it;
  return {};
}

TEST(FindLeaderMethodical, AContactReversesBeforeTheRightTurn) {
  Harness h(static_cast<FindLeaderMethodical*>(nullptr));
  h.start();
  h.sim.run_until(des::Time::from_seconds(0.2));  // the first look: a spin step
  ASSERT_EQ(last_motion(h.world).what, 't');
  h.set->contact();
  // Reverse first: a turn in place against the obstacle would only press harder.
  ASSERT_EQ(last_motion(h.world).what, 'd');
  EXPECT_DOUBLE_EQ(last_motion(h.world).amount, -h.params.contact_back_m);
  h.set->motion_done();
  ASSERT_EQ(last_motion(h.world).what, 't');
  EXPECT_DOUBLE_EQ(last_motion(h.world).amount, -std::numbers::pi / 2);
  // Backing into something on the way is a contact too: turn from there.
  h.set->contact();  // during the turn: reverse again
  ASSERT_EQ(last_motion(h.world).what, 'd');
  h.set->contact();  // while reversing
  ASSERT_EQ(last_motion(h.world).what, 't');
  // The second contact in a row: a jam, so the escape turns the other way.
  EXPECT_DOUBLE_EQ(last_motion(h.world).amount, std::numbers::pi / 2);
  EXPECT_FALSE(h.end);
}

TEST(FindLeaderMethodical, AJamAlternatesTheEscapeAndSometimesDrivesForward) {
  Harness h(static_cast<FindLeaderMethodical*>(nullptr));
  h.start();
  h.sim.run_until(des::Time::from_seconds(0.2));
  // Every move refused: contact, the back-off "completes" on its timer, the escape turn
  // touches at once, and so on.
  std::vector<double> backs, turns;
  for (int i = 0; i < 8; ++i) {
    h.set->contact();
    ASSERT_EQ(last_motion(h.world).what, 'd');
    backs.push_back(last_motion(h.world).amount);
    h.set->motion_done();
    ASSERT_EQ(last_motion(h.world).what, 't');
    turns.push_back(last_motion(h.world).amount);
  }
  const double b = h.params.contact_back_m, q = std::numbers::pi / 2;
  EXPECT_EQ(backs, (std::vector<double>{-b, -b, -b, b, -b, -b, -b, b}));
  EXPECT_EQ(turns, (std::vector<double>{-q, q, -q, q, -q, q, -q, q}));
  // A whole leg ends the jam: the next contact's escape is a right turn again.
  h.set->motion_done();  // the escape turn done: spin on
  for (int i = 0; i < 20; ++i) {
    h.sim.run_until(h.sim.now() + des::Time::from_seconds(0.1));  // the next look
    if (last_motion(h.world).what == 'd') break;
    h.set->motion_done();
  }
  ASSERT_EQ(last_motion(h.world).what, 'd');
  ASSERT_GT(last_motion(h.world).amount, 0) << "the spin is over: a leg";
  h.set->motion_done();  // the leg
  h.sim.run_until(h.sim.now() + des::Time::from_seconds(0.1));
  h.set->contact();
  h.set->motion_done();
  EXPECT_DOUBLE_EQ(last_motion(h.world).amount, -q);
}

}  // namespace
}  // namespace gremlins::behavior
