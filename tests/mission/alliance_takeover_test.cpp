// The takeover scenario of the mission layer on the ideal medium, without JSON: the typed
// result and what the observer hears.
#include "mission/alliance/alliance_takeover.hpp"

#include <gtest/gtest.h>

#include <map>

namespace gremlins::mission {
namespace {

// Counts what a scenario reports and checks that no robot holds two sets at once.
class Watcher final : public ScenarioObserver {
 public:
  void started(const behavior::TaskTable& t) override {
    ++starts;
    sets = t.set_count();
    EXPECT_EQ(events, 0);
  }
  void activated(behavior::RobotId r, behavior::SetId, des::Time,
                 behavior::ActivationCause) override {
    ++events;
    EXPECT_EQ(active[r]++, 0);
  }
  void deactivated(behavior::RobotId r, behavior::SetId, des::Time, behavior::EndCause) override {
    ++events;
    EXPECT_EQ(--active[r], 0);
  }
  int starts = 0, sets = 0, events = 0;
  std::map<behavior::RobotId, int> active;
};

TEST(AllianceTakeoverScenario, AStalledPerformerIsTakenOverAndTheTaskDone) {
  TakeoverConfig cfg;
  Watcher w;
  const TakeoverResult r = run_alliance_takeover(cfg, 1, 0, &w);
  ASSERT_TRUE(r.takeover_time_s.has_value());
  EXPECT_NEAR(*r.takeover_time_s, 112, 2);  // as the experiment kind's default
  EXPECT_EQ(r.taker, behavior::RobotId{1});
  EXPECT_EQ(r.performer_end, behavior::EndCause::acquiesced_psi);
  ASSERT_TRUE(r.performer_acquiesce_time_s.has_value());
  EXPECT_GT(*r.performer_acquiesce_time_s, *r.takeover_time_s);
  EXPECT_TRUE(r.task_done);
  EXPECT_EQ(r.completed_by, behavior::RobotId{1});
  EXPECT_EQ(r.max_in_class, 2);
  EXPECT_GT(r.overlap_s, 0);
  EXPECT_EQ(r.medium.medium, MediumKind::ideal);
  EXPECT_DOUBLE_EQ(r.broadcast_period_s, cfg.alliance.rho_s);
  EXPECT_EQ(w.starts, 1);
  EXPECT_EQ(w.sets, 5);
  EXPECT_GT(w.events, 0);
}

TEST(AllianceTakeoverScenario, AFastPerformerIsNeverTakenOver) {
  TakeoverConfig cfg;
  cfg.observers = 3;
  cfg.stall_stage = 0;
  cfg.stage_durations_s = {15, 15, 15, 15, 15};
  for (std::uint64_t run = 0; run < 5; ++run) {
    const TakeoverResult r = run_alliance_takeover(cfg, 1, run);
    EXPECT_FALSE(r.takeover_time_s.has_value());
    EXPECT_FALSE(r.taker.has_value());
    EXPECT_EQ(r.class_activations, 0u);
    EXPECT_EQ(r.max_in_class, 1);
    EXPECT_EQ(r.overlap_s, 0);
    EXPECT_TRUE(r.task_done);
    EXPECT_EQ(r.completed_by, behavior::RobotId{0});
    ASSERT_TRUE(r.task_done_s.has_value());
    EXPECT_NEAR(*r.task_done_s, 75, 1e-9);
  }
}

TEST(AllianceTakeoverScenario, TheSameSeedGivesTheSameResult) {
  TakeoverConfig cfg;
  cfg.observers = 3;
  cfg.ideal.loss = 0.2;
  const TakeoverResult a = run_alliance_takeover(cfg, 4, 2);
  const TakeoverResult b = run_alliance_takeover(cfg, 4, 2);
  EXPECT_EQ(a.takeover_time_s, b.takeover_time_s);
  EXPECT_EQ(a.overlap_s, b.overlap_s);
  EXPECT_EQ(a.kernel_events, b.kernel_events);
  EXPECT_EQ(a.simulated_s, b.simulated_s);
}

// The result says which path ran: event-driven over the ideal medium unless switched off,
// every update over the MAC (its boards arrive with the frames), with the same outcome.
TEST(AllianceTakeoverScenario, TheResultCountsTheRobotsThatRanEventDriven) {
  TakeoverConfig cfg;
  cfg.observers = 3;
  const TakeoverResult on = run_alliance_takeover(cfg, 1, 0);
  EXPECT_EQ(on.event_driven_robots, 4u);
  cfg.alliance.event_driven = false;
  const TakeoverResult off = run_alliance_takeover(cfg, 1, 0);
  EXPECT_EQ(off.event_driven_robots, 0u);
  EXPECT_EQ(off.takeover_time_s, on.takeover_time_s);
  cfg.alliance.event_driven = true;
  cfg.medium = MediumKind::mac;
  cfg.duration_s = 60;
  EXPECT_EQ(run_alliance_takeover(cfg, 1, 0).event_driven_robots, 0u);
}

}  // namespace
}  // namespace gremlins::mission
