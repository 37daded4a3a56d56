// Observing a mission changes no result: with an observer the climb keeps its trace
// samples for it, without one it takes the same samples (the same kernel events and
// states) and keeps none.
#include <gtest/gtest.h>

#include "mission/mission.hpp"
#include "mission/observer.hpp"

namespace gremlins::mission {
namespace {

class ClimbSamples final : public MissionObserver {
 public:
  void climb_progress(const ClimbResult& r, double, double, const behavior::GaitTable&,
                      const std::vector<int>&, const std::vector<double>&) override {
    samples = r.trace.size();
  }
  std::size_t samples = 0;
};

TEST(ObservedClimb, AnObserverSeesTheSamplesAndChangesNoResult) {
  const MissionConfig cfg;  // the default mission: three robots dock and climb
  ClimbSamples seen;
  const MissionResult watched = run_mission(cfg, 1, 0, &seen);
  const MissionResult alone = run_mission(cfg, 1, 0);
  ASSERT_TRUE(watched.climb.has_value());
  ASSERT_TRUE(alone.climb.has_value());
  EXPECT_EQ(watched.climb->outcome, "success");
  // 2 Hz over a climb of about 270 s, and a sample at every plant event.
  EXPECT_GT(seen.samples, 500u);
  EXPECT_EQ(alone.climb->outcome, watched.climb->outcome);
  EXPECT_EQ(alone.climb->time_s, watched.climb->time_s);
  EXPECT_EQ(alone.kernel_events, watched.kernel_events);
  EXPECT_EQ(alone.simulated_s, watched.simulated_s);
  ASSERT_EQ(alone.charge_used_ah.size(), watched.charge_used_ah.size());
  for (std::size_t k = 0; k < alone.charge_used_ah.size(); ++k)
    EXPECT_EQ(alone.charge_used_ah[k].climbing, watched.charge_used_ah[k].climbing);
}

}  // namespace
}  // namespace gremlins::mission
