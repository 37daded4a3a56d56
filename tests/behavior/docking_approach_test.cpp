#include "behavior/docking_approach.hpp"

#include <gtest/gtest.h>

#include "mission_fakes.hpp"

namespace gremlins::behavior {
namespace {

using testing::Harness;

TEST(DockingApproach, DrivesWhileTheBeamIsSeenAndCompletesOnContact) {
  Harness h(static_cast<DockingApproach*>(nullptr));
  h.world.visible = kFront;
  h.start();
  while (h.sim.step() && h.sim.now() < des::Time::from_seconds(2)) {
  }
  ASSERT_FALSE(h.end);
  ASSERT_FALSE(h.world.log.empty());
  EXPECT_EQ(h.world.log.front().what, 'f');
  h.set->contact();
  ASSERT_TRUE(h.end);
  EXPECT_EQ(*h.end, EndCause::completed);
}

TEST(DockingApproach, TheBeamCountsAsLostOnlyOnceTheFineLedRequestIsOnTheAir) {
  Harness h(static_cast<DockingApproach*>(nullptr));
  h.world.sent = false;  // the fine-LED request still waits for a data slot
  h.start();
  while (h.sim.step() && h.sim.now() < des::Time::from_seconds(5)) {
  }
  EXPECT_FALSE(h.end) << "gave up before the leader could light the fine LED";
  h.world.sent = true;
  const des::Time from = h.sim.now();
  while (!h.end && h.sim.step()) {
  }
  ASSERT_TRUE(h.end);
  EXPECT_EQ(*h.end, EndCause::failed);
  EXPECT_NEAR((h.sim.now() - from).to_seconds(), h.params.beam_lost_s, 2 * h.params.poll_s);
  EXPECT_EQ(h.world.requests().back().req, MissionRequest::abort);
}

}  // namespace
}  // namespace gremlins::behavior
