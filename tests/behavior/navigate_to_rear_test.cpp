#include "behavior/navigate_to_rear.hpp"

#include <gtest/gtest.h>

#include "mission_fakes.hpp"

namespace gremlins::behavior {
namespace {

using testing::Harness;

TEST(NavigateToRear, AContactBacksOffAndReplansThenFailsAfterItsReplans) {
  Harness h(static_cast<NavigateToRear*>(nullptr));
  h.world.estimate = RelativePose{0.6, 0.2, 0.0};  // leader ahead, to port
  h.start();
  auto* set = static_cast<NavigateToRear*>(h.set.get());
  for (int k = 0; k < h.params.nav_contact_replans; ++k) {
    const std::size_t before = h.world.log.size();
    set->contact();
    ASSERT_FALSE(h.end) << "replan " << k;
    ASSERT_GE(h.world.log.size(), before + 2);
    EXPECT_EQ(h.world.log[before].what, 'h');
    EXPECT_EQ(h.world.log[before + 1].what, 'd');
    EXPECT_DOUBLE_EQ(h.world.log[before + 1].amount, -h.params.contact_back_m);
    set->motion_done();  // backed off: a fresh plan starts driving again
    ASSERT_GT(h.world.log.size(), before + 2);
    EXPECT_NE(h.world.log.back().what, 'h');
  }
  set->contact();
  ASSERT_TRUE(h.end);
  EXPECT_EQ(*h.end, EndCause::failed);
  EXPECT_EQ(h.world.requests().back().req, MissionRequest::abort);
}

}  // namespace
}  // namespace gremlins::behavior
