#include "behavior/determine_relative_position.hpp"

#include <gtest/gtest.h>

#include "mission_fakes.hpp"

namespace gremlins::behavior {
namespace {

using testing::Harness;

// The quadrant the leader was last asked to light, or -1 if the last request was another.
int lit(const Harness& h) {
  const auto r = h.world.requests();
  return r.back().req == MissionRequest::quadrants ? r.back().arg : -1;
}

TEST(DetermineRelativePosition, AsksPortStarboardFrontRearAndNotesTheFirstSeen) {
  Harness h(static_cast<DetermineRelativePosition*>(nullptr));
  h.start();
  // Only the leader's front quadrant is in view: the robot is in front of the leader.
  while (!h.end && h.sim.step()) h.world.visible = lit(h) == kFront ? kFront : 0;
  ASSERT_TRUE(h.end);
  EXPECT_EQ(*h.end, EndCause::completed);
  EXPECT_EQ(h.mem.side, kFront);
  const auto r = h.world.requests();
  ASSERT_GE(r.size(), 5u);
  EXPECT_EQ(r[0].req, MissionRequest::partner_found);
  EXPECT_EQ(r[1].arg, kPort);
  EXPECT_EQ(r[2].arg, kStarboard);
  EXPECT_EQ(r[3].arg, kFront);
  EXPECT_EQ(r.back().arg, kAllQuadrants);  // relit when done
}

TEST(DetermineRelativePosition, TheLookStartsOnlyOnceTheRequestHasGoneOnTheAir) {
  Harness h(static_cast<DetermineRelativePosition*>(nullptr));
  // The requests wait for a data slot and the leader still lights all four quadrants:
  // reading the latch now would take any quadrant for the one asked for.
  h.world.sent = false;
  h.world.visible = kAllQuadrants;
  h.start();
  while (!h.end && h.sim.step() && h.sim.now() < des::Time::from_seconds(5)) {
  }
  EXPECT_FALSE(h.end);
  ASSERT_EQ(h.world.requests().size(), 2u);  // partner found, port; nothing more yet
  h.world.sent = true;
  while (!h.end && h.sim.step()) h.world.visible = lit(h) == kFront ? kFront : 0;
  ASSERT_TRUE(h.end);
  EXPECT_EQ(*h.end, EndCause::completed);
  EXPECT_EQ(h.mem.side, kFront);
}

TEST(DetermineRelativePosition, AcquiescesWhenNoQuadrantIsSeen) {
  Harness h(static_cast<DetermineRelativePosition*>(nullptr));
  h.start();
  while (!h.end && h.sim.step()) {
  }
  ASSERT_TRUE(h.end);
  EXPECT_EQ(*h.end, EndCause::failed);
  EXPECT_EQ(h.world.requests().back().req, MissionRequest::abort);
}

TEST(DetermineRelativePosition, WithArbitrationItCompletesOnlyOnceTheLeaderAccepts) {
  Harness h(static_cast<DetermineRelativePosition*>(nullptr), /*in_class=*/true);
  h.params.leader_arbitrates = true;
  h.start();
  // The port quadrant is in view: the look ends at the first request.
  while (!h.end && h.sim.now() < des::Time::from_seconds(1.5) && h.sim.step())
    h.world.visible = lit(h) == kPort ? kPort : 0;
  EXPECT_FALSE(h.end) << "seen, but not yet served: the robot must not move";
  EXPECT_EQ(h.mem.side, kPort);
  h.set->request(5, MissionRequest::accept, 0);
  EXPECT_FALSE(h.end) << "an accept from a robot that is not the partner";
  h.set->request(h.mem.partner, MissionRequest::accept, 0);
  ASSERT_TRUE(h.end);
  EXPECT_EQ(*h.end, EndCause::completed);
}

TEST(DetermineRelativePosition, WithArbitrationNoAcceptMeansTheSetFails) {
  Harness h(static_cast<DetermineRelativePosition*>(nullptr), /*in_class=*/true);
  h.params.leader_arbitrates = true;
  h.start();
  while (!h.end && h.sim.step()) h.world.visible = lit(h) == kPort ? kPort : 0;
  ASSERT_TRUE(h.end);
  EXPECT_EQ(*h.end, EndCause::failed);
  EXPECT_EQ(h.world.requests().back().req, MissionRequest::abort);
  // After the look (about 1 s) and accept_wait_s (2 s).
  EXPECT_GE(h.sim.now().to_seconds(), h.params.accept_wait_s);
  EXPECT_LT(h.sim.now().to_seconds(), h.params.accept_wait_s + 2);
}

TEST(DetermineRelativePosition, AnAcceptBeforeTheLookEndsIsKept) {
  Harness h(static_cast<DetermineRelativePosition*>(nullptr), /*in_class=*/true);
  h.params.leader_arbitrates = true;
  h.start();
  h.set->request(h.mem.partner, MissionRequest::accept, 0);
  EXPECT_FALSE(h.end);
  while (!h.end && h.sim.step()) h.world.visible = lit(h) == kFront ? kFront : 0;
  ASSERT_TRUE(h.end);
  EXPECT_EQ(*h.end, EndCause::completed);
  EXPECT_EQ(h.mem.side, kFront);
}

}  // namespace
}  // namespace gremlins::behavior
