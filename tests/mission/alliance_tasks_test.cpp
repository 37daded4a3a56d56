// The task-allocation scenario of the mission layer on the ideal medium, without JSON: the
// typed result, the derived defaults and the exact optimum.
#include "mission/alliance/alliance_tasks.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace gremlins::mission {
namespace {

class Starts final : public ScenarioObserver {
 public:
  void started(const behavior::TaskTable& t) override { sets = t.set_count(); }
  int sets = 0;
};

TEST(AllianceTasksScenario, AllTasksDoneNearTheOptimumWithoutFailures) {
  const TasksResult r = run_alliance_tasks(TasksConfig{}, 1, 0);
  ASSERT_TRUE(r.makespan_s.has_value());
  EXPECT_EQ(r.tasks_done, 5);
  ASSERT_TRUE(r.optimal_makespan_s.has_value());
  EXPECT_DOUBLE_EQ(*r.optimal_makespan_s, 70);
  ASSERT_TRUE(r.ratio_to_optimal.has_value());
  EXPECT_DOUBLE_EQ(*r.ratio_to_optimal, *r.makespan_s / 70);
  EXPECT_GE(*r.ratio_to_optimal, 1.0);
  EXPECT_LT(*r.ratio_to_optimal, 2.0);
}

TEST(AllianceTasksScenario, ADeadRobotsTasksAreReallocated) {
  TasksConfig cfg;
  cfg.failures = {{0, 5.0}};
  for (std::uint64_t run = 0; run < 5; ++run) {
    Starts w;
    const TasksResult r = run_alliance_tasks(cfg, 1, run, &w);
    EXPECT_TRUE(r.makespan_s.has_value()) << "run " << run;
    EXPECT_EQ(r.tasks_done, 5);
    EXPECT_EQ(w.sets, 5);  // one set per task, no classes
  }
}

TEST(AllianceTasksScenario, DerivedDefaultsFollowTheDocumentedRule) {
  TasksConfig cfg;
  cfg.durations_s = {{10.0, std::nullopt}, {20.0, 40.0}};
  const auto tasks = cfg.durations_s[0].size();
  behavior::AllianceParams p = behavior::alliance_params_for(cfg.alliance, 1, tasks);
  derive_task_defaults(cfg, 1, tasks, p);
  const double theta = p.sets[0].theta;
  // Task 1: dmin 10, dmax 20; robot 1 takes 20 s, twice the fastest.
  EXPECT_DOUBLE_EQ(p.sets[0].delta_fast, theta / (cfg.fast_wait_s * 20 / 10));
  EXPECT_DOUBLE_EQ(p.sets[0].phi_s, cfg.slow_factor * 20);
  EXPECT_DOUBLE_EQ(p.sets[0].delta_slow, theta / p.sets[0].phi_s);
  EXPECT_DOUBLE_EQ(p.sets[0].psi_s, 20);
  EXPECT_DOUBLE_EQ(p.sets[0].lambda_s, cfg.lambda_factor * 20);
  // A robot that cannot do a task gets the slowest capable robot's values.
  behavior::AllianceParams q = behavior::alliance_params_for(cfg.alliance, 0, tasks);
  derive_task_defaults(cfg, 0, tasks, q);
  EXPECT_DOUBLE_EQ(q.sets[1].psi_s, 40);
  // A value the configuration gives is kept.
  cfg.alliance.psi_s = behavior::PerSetValue::scalar(3);
  behavior::AllianceParams g = behavior::alliance_params_for(cfg.alliance, 1, tasks);
  derive_task_defaults(cfg, 1, tasks, g);
  EXPECT_DOUBLE_EQ(g.sets[0].psi_s, 3);
}

TEST(OptimalMakespan, ExhaustiveOnSmallInstances) {
  using M = DurationMatrix;
  EXPECT_DOUBLE_EQ(*optimal_makespan(M{{3.0, 3.0, 2.0}}), 8);
  EXPECT_DOUBLE_EQ(*optimal_makespan(M{{3.0, 3.0}, {3.0, 3.0}}), 3);
  EXPECT_DOUBLE_EQ(*optimal_makespan(M{{1.0, std::nullopt}, {5.0, 2.0}}), 2);
  EXPECT_FALSE(optimal_makespan(M{{std::nullopt}}).has_value());
  EXPECT_FALSE(optimal_makespan(M(5, std::vector<std::optional<double>>(1, 1.0))).has_value());
}

}  // namespace
}  // namespace gremlins::mission
