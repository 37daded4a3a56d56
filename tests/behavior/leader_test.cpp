#include "behavior/leader.hpp"

#include <gtest/gtest.h>

#include "behavior/determine_relative_position.hpp"
#include "behavior/perform_dock.hpp"
#include "mission_fakes.hpp"

namespace gremlins::behavior {
namespace {

using testing::Harness;

// Requests of kind `what` the set sent to `to`.
int sent(const Harness& h, MissionRequest what, RobotId to) {
  int n = 0;
  for (const auto& c : h.world.requests())
    if (c.req == what && c.to == to) ++n;
  return n;
}

Leader& leader(Harness& h) {
  return static_cast<Leader&>(*h.set);
}

TEST(Leader, WithoutArbitrationEveryRequestIsAnswered) {
  Harness h(static_cast<Leader*>(nullptr));
  h.start();
  EXPECT_EQ(h.world.leds, kAllQuadrants);
  leader(h).request(3, MissionRequest::quadrants, kPort);
  EXPECT_EQ(h.world.leds, kPort);
  leader(h).request(5, MissionRequest::quadrants, kRear);
  EXPECT_EQ(h.world.leds, kRear);
  EXPECT_TRUE(h.world.requests().empty());
}

TEST(Leader, ServesOnePartnerAndAnswersASimultaneousClaimBusy) {
  Harness h(static_cast<Leader*>(nullptr));
  h.params.leader_arbitrates = true;
  h.start();
  leader(h).request(3, MissionRequest::partner_found, 0);
  ASSERT_TRUE(leader(h).serving());
  EXPECT_EQ(leader(h).partner(), 3);
  leader(h).request(3, MissionRequest::quadrants, kPort);
  EXPECT_EQ(h.world.leds, kPort);
  // Within tau (5 s) of the partner's claim: a simultaneous claim, refused.
  h.sim.run_until(des::Time::from_seconds(2));
  leader(h).request(5, MissionRequest::partner_found, 0);
  EXPECT_EQ(sent(h, MissionRequest::busy, 5), 1);
  leader(h).request(5, MissionRequest::quadrants, kRear);
  EXPECT_EQ(h.world.leds, kPort) << "a request of a robot that is not the partner is ignored";
  EXPECT_EQ(sent(h, MissionRequest::busy, 5), 1) << "busy is said once per robot and partner";
  leader(h).request(5, MissionRequest::abort, 0);
  EXPECT_EQ(h.world.leds, kPort) << "only the partner's attempt-over frees the leader";
  EXPECT_EQ(sent(h, MissionRequest::busy, 3), 0);
  // The partner's attempt over: all quadrants again, and the next robot is served.
  leader(h).request(3, MissionRequest::abort, 0);
  EXPECT_FALSE(leader(h).serving());
  EXPECT_EQ(h.world.leds, kAllQuadrants);
  leader(h).request(5, MissionRequest::quadrants, kStarboard);
  EXPECT_FALSE(leader(h).serving()) << "a late quadrant request of a refused robot";
  EXPECT_EQ(h.world.leds, kAllQuadrants);
  leader(h).request(5, MissionRequest::partner_found, 0);
  EXPECT_EQ(leader(h).partner(), 5);
  EXPECT_EQ(sent(h, MissionRequest::accept, 5), 1);
  EXPECT_EQ(sent(h, MissionRequest::accept, 3), 1);
}

TEST(Leader, ALaterClaimIsATakeover) {
  Harness h(static_cast<Leader*>(nullptr));
  h.params.leader_arbitrates = true;
  h.start();
  leader(h).request(3, MissionRequest::partner_found, 0);
  leader(h).request(3, MissionRequest::fine_led, 0);
  EXPECT_EQ(h.world.leds, 0);
  h.sim.run_until(des::Time::from_seconds(6));  // past tau = 5 s
  leader(h).request(7, MissionRequest::partner_found, 0);
  EXPECT_EQ(leader(h).partner(), 7);
  EXPECT_EQ(h.world.leds, kAllQuadrants) << "the newcomer starts from the beacon";
  EXPECT_EQ(sent(h, MissionRequest::busy, 7), 0);
  EXPECT_EQ(sent(h, MissionRequest::busy, 3), 1) << "the old partner is told to yield";
  leader(h).request(3, MissionRequest::quadrants, kFront);
  EXPECT_EQ(sent(h, MissionRequest::busy, 3), 1) << "once";
  EXPECT_EQ(sent(h, MissionRequest::accept, 7), 1);
  EXPECT_EQ(h.world.leds, kAllQuadrants);
}

TEST(Leader, ATakeoverWaitsUntilAnObserverCouldHaveGrownImpatient) {
  // The class's entry set: theta 128 / delta_slow 6.4 = 20 s, longer than tau (5 s). A
  // claim before that comes from a robot that had not heard the partner yet.
  Harness h(static_cast<Leader*>(nullptr), /*in_class=*/true);
  h.params.leader_arbitrates = true;
  h.start();
  leader(h).request(3, MissionRequest::partner_found, 0);
  h.sim.run_until(des::Time::from_seconds(6));
  leader(h).request(7, MissionRequest::partner_found, 0);
  EXPECT_EQ(leader(h).partner(), 3);
  EXPECT_EQ(sent(h, MissionRequest::busy, 7), 1);
  h.sim.run_until(des::Time::from_seconds(21));
  leader(h).request(9, MissionRequest::partner_found, 0);
  EXPECT_EQ(leader(h).partner(), 9);
}

TEST(MissionSet, ADockingClassSetYieldsToItsPartnersBusy) {
  Harness h(static_cast<DetermineRelativePosition*>(nullptr), /*in_class=*/true);
  h.start();
  h.mem.partner = 2;
  h.set->request(4, MissionRequest::busy, 0);
  EXPECT_FALSE(h.end) << "busy from a robot that is not the partner";
  h.set->request(2, MissionRequest::busy, 0);
  ASSERT_TRUE(h.end);
  EXPECT_EQ(*h.end, EndCause::failed);
}

TEST(MissionSet, BusyIsIgnoredOutsideAClassAndWhileCoupling) {
  Harness outside(static_cast<DetermineRelativePosition*>(nullptr));
  outside.start();
  outside.mem.partner = 2;
  outside.set->request(2, MissionRequest::busy, 0);
  EXPECT_FALSE(outside.end);
  Harness coupling(static_cast<PerformDock*>(nullptr), /*in_class=*/true);
  coupling.start();
  coupling.mem.partner = 0;
  coupling.set->request(0, MissionRequest::busy, 0);
  EXPECT_FALSE(coupling.end);
}

}  // namespace
}  // namespace gremlins::behavior
