#include "behavior/find_leader_wander.hpp"

#include <gtest/gtest.h>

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

TEST(FindLeaderWander, AContactReversesBeforeTheTurn) {
  Harness h(static_cast<FindLeaderWander*>(nullptr));
  h.start();
  ASSERT_EQ(last_motion(h.world).what, 'd');
  EXPECT_GT(last_motion(h.world).amount, 0);
  h.set->contact();
  ASSERT_EQ(last_motion(h.world).what, 'd');
  EXPECT_DOUBLE_EQ(last_motion(h.world).amount, -h.params.contact_back_m);
  h.set->boundary();  // no turn while backing off
  EXPECT_EQ(last_motion(h.world).what, 'd');
  h.set->motion_done();
  ASSERT_EQ(last_motion(h.world).what, 't');
  h.set->motion_done();
  ASSERT_EQ(last_motion(h.world).what, 'd');
  EXPECT_GT(last_motion(h.world).amount, 0);
  // Seeing the leader completes the set.
  h.world.visible = 1;
  h.sim.run_until(des::Time::from_seconds(1));
  ASSERT_TRUE(h.end);
  EXPECT_EQ(*h.end, EndCause::completed);
}

}  // namespace
}  // namespace gremlins::behavior
