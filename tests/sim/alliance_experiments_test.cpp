// Scenario tests of the ALLIANCE experiments: properties that must hold over many seeds,
// whatever the exact timing (the science, not golden numbers).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "sim/runner.hpp"
#include "sim/trace.hpp"

namespace gremlins::sim {
namespace {

Json run(const std::string& doc, std::vector<std::string> sets = {}, std::uint64_t run = 0,
         TraceWriter* trace = nullptr) {
  std::vector<Override> o;
  for (const auto& s : sets) o.push_back(parse_override(s));
  ExperimentSpec spec = parse_experiment(doc, "test.json", o);
  spec.run = run;
  return run_experiment(spec, builtin_registry(), trace);
}

const char* const kTakeover = R"({"kind": "alliance-takeover"})";

TEST(AllianceTakeover, DefaultLooksLikeFigure78) {
  const Json m = run(kTakeover)["metrics"];
  // Last progress report at 84 s (stage 5 entered), 28 s of slow impatience after it.
  ASSERT_FALSE(m["takeover_time_s"].is_null());
  EXPECT_NEAR(m["takeover_time_s"].get<double>(), 112, 2);
  EXPECT_EQ(m["taker"], 1);
  EXPECT_EQ(m["performer_end"], "acquiesced_psi");
  EXPECT_EQ(m["class_activations"], 1);
  EXPECT_TRUE(m["task_done"].get<bool>());
  EXPECT_EQ(m["completed_by"], 1);
}

TEST(AllianceTakeover, StalledPerformerIsAlwaysTakenOver) {
  for (std::uint64_t r = 0; r < 40; ++r) {
    const int observers = 1 + static_cast<int>(r % 4);
    const int stall = 1 + static_cast<int>(r % 5);
    const Json m = run(kTakeover,
                       {"observers=" + std::to_string(observers),
                        "stall_stage=" + std::to_string(stall), "ideal.loss=0.2"},
                       r)["metrics"];
    ASSERT_FALSE(m["takeover_time_s"].is_null()) << "run " << r;
    EXPECT_NE(m["taker"], 0);
    // With 20 % loss the default stages leave 2 s of margin against the observers'
    // patience, so a robot that yielded can miss a reassurance and claim again: the task
    // is not always finished (a model outcome). Without loss it always is.
    const Json clean =
        run(kTakeover,
            {"observers=" + std::to_string(observers), "stall_stage=" + std::to_string(stall)},
            r)["metrics"];
    EXPECT_TRUE(clean["task_done"].get<bool>()) << "run " << r;
    EXPECT_NE(clean["completed_by"], 0);
  }
}

TEST(AllianceTakeover, PerformerFasterThanThePatienceIsNeverTakenOver) {
  for (std::uint64_t r = 0; r < 40; ++r) {
    // Stage patience is 20 s x (1 + 0.1 x completed) at least; every stage takes less.
    const Json m = run(kTakeover,
                       {"observers=" + std::to_string(1 + r % 5), "stall_stage=0",
                        "stage_durations_s=[15, 15, 15, 15, 15]", "ideal.loss=0.1"},
                       r)["metrics"];
    EXPECT_TRUE(m["takeover_time_s"].is_null()) << "run " << r;
    EXPECT_EQ(m["class_activations"], 0);
    EXPECT_EQ(m["completed_by"], 0);
  }
}

TEST(AllianceTakeover, TwoInTheClassOnlyDuringATakeoverAndForAtMostPsiPlusABroadcast) {
  for (std::uint64_t r = 0; r < 30; ++r) {
    const Json m = run(kTakeover, {"ideal.latency_s=0.05"}, r)["metrics"];
    EXPECT_LE(m["max_in_class"].get<int>(), 2);
    // psi (10 s) + one broadcast period (1 s) + latency + one update period.
    EXPECT_LE(m["overlap_s"].get<double>(), 10 + 1 + 0.05 + 0.1) << "run " << r;
    EXPECT_GT(m["overlap_s"].get<double>(), 0);
  }
}

TEST(AllianceTakeover, NoRobotEverHoldsTwoActiveSets) {
  const auto path = std::filesystem::temp_directory_path() / "alliance-two-sets.trace";
  {
    TraceWriter w(path.string());
    run(kTakeover, {"observers=6"}, 3, &w);
    w.commit();
  }
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(Json::parse(line)["format"], "gremlins-trace");
  std::map<int, int> active;
  int activations = 0;
  while (std::getline(in, line)) {
    const Json e = Json::parse(line);
    if (e["ev"] == "activate") {
      ++activations;
      EXPECT_EQ(active[e["robot"].get<int>()]++, 0) << line;
    } else if (e["ev"] == "deactivate") {
      EXPECT_EQ(--active[e["robot"].get<int>()], 0) << line;
    }
  }
  EXPECT_GT(activations, 10);
  std::filesystem::remove(path);
}

TEST(AllianceTakeover, SameSeedSameBytesAndTheMacMediumWorks) {
  const auto a = without_timing(run(kTakeover, {"observers=3"})).dump();
  const auto b = without_timing(run(kTakeover, {"observers=3"})).dump();
  EXPECT_EQ(a, b);
  const Json m = run(kTakeover, {"medium=mac", "observers=2"})["metrics"];
  EXPECT_EQ(m["medium"], "mac");
  EXPECT_FALSE(m["takeover_time_s"].is_null());
  EXPECT_GT(m["broadcast_period_s"].get<double>(), 0.1);  // the measured frame period
  EXPECT_TRUE(m["task_done"].get<bool>());
}

TEST(AllianceTasks, AllTasksDoneNearTheOptimumWithoutFailures) {
  const Json m = run(R"({"kind": "alliance-tasks"})")["metrics"];
  EXPECT_TRUE(m["all_done"].get<bool>());
  EXPECT_EQ(m["tasks_done"], 5);
  EXPECT_DOUBLE_EQ(m["optimal_makespan_s"].get<double>(), 70);
  EXPECT_GE(m["ratio_to_optimal"].get<double>(), 1.0);
  EXPECT_LT(m["ratio_to_optimal"].get<double>(), 2.0);
}

TEST(AllianceTasks, FailedRobotsTasksAreReallocated) {
  for (std::uint64_t r = 0; r < 20; ++r) {
    const Json m = run(R"({"kind": "alliance-tasks", "failures": [{"robot": 0, "time_s": 5}]})", {},
                       r)["metrics"];
    EXPECT_TRUE(m["all_done"].get<bool>()) << "run " << r;
  }
}

TEST(AllianceValidation, ContradictoryParametersAreRejectedWithTheKeyPath) {
  auto bad = [](const std::string& doc, const std::string& set, const std::string& key) {
    try {
      run(doc, {set});
      ADD_FAILURE() << set << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
    }
  };
  bad(kTakeover, "alliance.psi_s=90", "alliance.psi_s");
  bad(kTakeover, "alliance.delta_slow_per_s=0", "alliance.delta_slow_per_s");
  bad(kTakeover, "alliance.theta=[1,2,3,4,-5]", "alliance.theta[4]");
  bad(kTakeover, "alliance.update_period_s=9", "alliance.update_period_s");
  bad(kTakeover, "stage_durations_s=[1,2,3]", "stage_durations_s");
  bad(kTakeover, "alliance.lambda_s=[[1,2,3,4,5],[1,2,3,4,5],[1,2,3,4,5]]", "alliance.lambda_s");
  bad(R"({"kind": "alliance-tasks"})", "durations_s=[[null, null], [1, 2]]", "durations_s[0]");
  bad(R"({"kind": "alliance-tasks"})", "durations_s=[[1, 2], [1]]", "durations_s[1]");
}

}  // namespace
}  // namespace gremlins::sim
