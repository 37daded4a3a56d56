#include "behavior/mission_fsm.hpp"

#include <gtest/gtest.h>

namespace gremlins::behavior {
namespace {

using S = MissionState;

TEST(MissionFsm, FollowsTheArrowsOfFigure52) {
  MissionFsm f;
  for (S s : {S::election, S::placement, S::docking, S::climbing, S::decoupling, S::done}) {
    f.enter(s);
    EXPECT_EQ(f.state(), s);
  }
  EXPECT_THROW(f.enter(S::failed), std::logic_error);  // done is final
}

TEST(MissionFsm, FollowersSkipPlacementAndNothingGoesBack) {
  EXPECT_TRUE(allowed(S::election, S::docking));
  EXPECT_FALSE(allowed(S::docking, S::election));
  EXPECT_FALSE(allowed(S::power_up, S::docking));
  EXPECT_TRUE(allowed(S::docking, S::failed));
  MissionFsm f;
  EXPECT_THROW(f.enter(S::climbing), std::logic_error);
  EXPECT_STREQ(state_name(S::decoupling), "decoupling");
}

}  // namespace
}  // namespace gremlins::behavior
