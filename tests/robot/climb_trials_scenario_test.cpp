// Whole-scenario check (DESIGN tier 3): the default climb-trials experiment reproduces
// appendix C's table C.1 as a distribution (the project's acceptance figures).

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "des/parallel_for.hpp"
#include "sim/registry.hpp"

namespace gremlins::sim {
namespace {

TEST(ClimbTrialsScenario, DefaultsReproduceTableC1) {
  const auto* kind = builtin_registry().find("climb-trials");
  ASSERT_NE(kind, nullptr);
  const Json resolved = kind->resolve(Json::object(), ConfigSource("<test>"));
  EXPECT_EQ(resolved["trials"], 340);
  const auto r = kind->run(resolved, {1, 0});
  const auto& s = r.metrics["shares"];
  EXPECT_NEAR(s["success"].get<double>(), 8.0 / 34, 0.05);
  EXPECT_NEAR(s["power"].get<double>(), 13.0 / 34, 0.05);
  EXPECT_NEAR(s["mechanical"].get<double>(), 9.0 / 34, 0.05);
  EXPECT_NEAR(s["sensor"].get<double>(), 4.0 / 34, 0.05);
  EXPECT_EQ(r.metrics["outcomes"]["stalled"], 0);
  EXPECT_NEAR(r.metrics["mean_success_time_s"].get<double>(), 272.0, 27.2);
  EXPECT_EQ(r.metrics["trials"].size(), 340u);
}

TEST(ClimbTrialsScenario, FaultFreeWaveChainsClimbWithTheCalibratedVariation) {
  // The watchdogs derived from the gait no longer decide a long chain's climb: with the
  // hazards off (faults.scale 0), the calibrated robot variation (randomize) and full 700 mAh
  // packs, the travelling wave takes 10, 30 and 50 robots up the thesis's stairs on seeds
  // 1-5 (about 20 s of CPU on two threads).
  const auto* kind = builtin_registry().find("climb");
  ASSERT_NE(kind, nullptr);
  std::vector<std::pair<int, std::uint64_t>> cases;
  for (const int n : {10, 30, 50})
    for (std::uint64_t s = 1; s <= 5; ++s) cases.push_back({n, s});
  std::vector<std::string> outcome(cases.size());
  des::parallel_for(cases.size(), 2, [&](std::size_t i) {
    const auto [n, seed] = cases[i];
    Json cfg = {
        {"gait", "wave-" + std::to_string(n)},
        {"randomize", true},
        {"trace_dt_s", 0},
        {"faults", {{"scale", 0}}},
        {"body",
         {{"battery",
           {{"capacity_ah", 0.754}, {"exp_rate_per_ah", 21.43}, {"resistance_ohm", 0.0427}}}}},
        {"variation", {{"initial_dod", {{"dist", "fixed"}, {"value", 0.0}}}}},
        {"executor", {{"max_time_s", 100000}}}};
    const Json resolved = kind->resolve(cfg, ConfigSource("<test>"));
    const auto r = kind->run(resolved, {seed, 0});
    outcome[i] =
        r.metrics["outcome"].get<std::string>() + " " + r.metrics["cause"].get<std::string>();
  });
  for (std::size_t i = 0; i < cases.size(); ++i)
    EXPECT_EQ(outcome[i].rfind("success", 0), 0u)
        << "wave-" << cases[i].first << " seed " << cases[i].second << ": " << outcome[i];
}

TEST(ClimbTrialsScenario, ExactSpeedKeysOnAndOffGiveTheSameDocument) {
  // reuse_workspace and solver.own_ops are exact: switched off, one at a time, the
  // metrics (every trial's outcome, cause and time, the step count, the validation
  // block) are identical, on two threads and on one.
  const auto* kind = builtin_registry().find("climb-trials");
  ASSERT_NE(kind, nullptr);
  auto metrics = [&](Json cfg) {
    cfg["trials"] = 24;
    cfg["validation_draws"] = 200;
    return kind->run(kind->resolve(cfg, ConfigSource("<test>")), {5, 0}).metrics;
  };
  const Json on = metrics({{"threads", 2}});
  EXPECT_GT(on["solver_steps"].get<long>(), 24 * 100);
  EXPECT_EQ(metrics({{"threads", 2}, {"reuse_workspace", false}}), on);
  EXPECT_EQ(metrics({{"threads", 1}, {"solver", {{"own_ops", false}}}}), on);
}

}  // namespace
}  // namespace gremlins::sim
