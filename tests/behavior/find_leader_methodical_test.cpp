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
  EXPECT_DOUBLE_EQ(last_motion(h.world).amount, -std::numbers::pi / 2);
  EXPECT_FALSE(h.end);
}

}  // namespace
}  // namespace gremlins::behavior
