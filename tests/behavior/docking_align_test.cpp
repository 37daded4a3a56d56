#include "behavior/docking_align.hpp"

#include <gtest/gtest.h>

#include "mission_fakes.hpp"

namespace gremlins::behavior {
namespace {

using testing::Harness;

TEST(DockingAlign, BothSwitchesPressedCompletesAtOnce) {
  Harness h(static_cast<DockingAlign*>(nullptr));
  h.world.bump = {true, true, false};
  h.start();
  ASSERT_TRUE(h.end);
  EXPECT_EQ(*h.end, EndCause::completed);
}

TEST(DockingAlign, OneSwitchReversesTurnsTowardItAndApproachesAgain) {
  Harness h(static_cast<DockingAlign*>(nullptr));
  h.world.bump = {true, false, false};  // port switch only
  h.start();
  EXPECT_FALSE(h.end);
  ASSERT_EQ(h.world.log.back().what, 'd');
  EXPECT_LT(h.world.log.back().amount, 0);
  h.set->motion_done();
  ASSERT_EQ(h.world.log.back().what, 't');
  EXPECT_GT(h.world.log.back().amount, 0);  // counter-clockwise, toward port
  h.set->motion_done();
  EXPECT_EQ(h.world.log.back().what, 'f');
  h.world.bump = {true, true, false};
  h.set->contact();
  ASSERT_TRUE(h.end);
  EXPECT_EQ(*h.end, EndCause::completed);
}

TEST(DockingAlign, GivesUpAfterItsTriesOrWithNoSwitchPressed) {
  Harness h(static_cast<DockingAlign*>(nullptr));
  h.world.bump = {false, true, false};
  h.start();
  for (int k = 0; k < h.params.align_tries; ++k) {
    ASSERT_FALSE(h.end) << k;
    h.set->motion_done();
    h.set->motion_done();
    h.set->contact();
  }
  ASSERT_TRUE(h.end);
  EXPECT_EQ(*h.end, EndCause::failed);

  Harness none(static_cast<DockingAlign*>(nullptr));
  none.start();
  ASSERT_TRUE(none.end);
  EXPECT_EQ(*none.end, EndCause::failed);
}

}  // namespace
}  // namespace gremlins::behavior
