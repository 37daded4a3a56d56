#include "sim/runner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/experiments/phold.hpp"

namespace gremlins::sim {
namespace {

using ::testing::HasSubstr;

ExperimentSpec small_phold(std::vector<Override> extra = {}) {
  std::vector<Override> o{parse_override("lps=50"), parse_override("end_time_s=20")};
  o.insert(o.end(), extra.begin(), extra.end());
  return parse_experiment(R"({"kind": "phold", "seed": 5})", "small.json", o);
}

TEST(Runner, DocumentHasTheDocumentedFieldsInOrder) {
  const Json doc = run_experiment(small_phold(), builtin_registry());
  std::vector<std::string> keys;
  for (auto it = doc.begin(); it != doc.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"experiment", "kind", "seed", "run", "config",
                                            "metrics", "build", "timing"}));
  EXPECT_EQ(doc["config"]["lps"], 50);
  EXPECT_EQ(doc["config"]["events_per_lp"], 16);  // default filled in
  EXPECT_GT(doc["metrics"]["events"].get<std::uint64_t>(), 0u);
  EXPECT_TRUE(doc["timing"].contains("wall_s"));
  EXPECT_TRUE(doc["timing"].contains("events_per_s"));
}

TEST(Runner, SameSpecGivesByteIdenticalResultsOutsideTiming) {
  const auto a = without_timing(run_experiment(small_phold(), builtin_registry())).dump();
  const auto b = without_timing(run_experiment(small_phold(), builtin_registry())).dump();
  EXPECT_EQ(a, b);
}

TEST(Runner, SeedAndRunChangeTheNumbers) {
  const Json base = run_experiment(small_phold(), builtin_registry());
  const Json other_run = run_experiment(small_phold({parse_override("run=1")}), builtin_registry());
  const Json other_seed =
      run_experiment(small_phold({parse_override("seed=6")}), builtin_registry());
  EXPECT_NE(base["metrics"]["fingerprint"], other_run["metrics"]["fingerprint"]);
  EXPECT_NE(base["metrics"]["fingerprint"], other_seed["metrics"]["fingerprint"]);
}

TEST(Runner, UnknownKindSuggestsNearest) {
  const auto spec = parse_experiment(R"({"kind": "phodl"})", "k.json");
  try {
    run_experiment(spec, builtin_registry());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("k.json: key 'kind'"));
    EXPECT_THAT(e.what(), HasSubstr("did you mean \"phold\"?"));
  }
}

TEST(Runner, OverriddenBadValueNamesTheOverride) {
  try {
    run_experiment(small_phold({parse_override("lps=0")}), builtin_registry());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("small.json (--set lps): key 'lps': expected an integer"));
  }
}

TEST(Phold, TieHeavyVariantRunsEveryEventAtQuantumMultiples) {
  PholdConfig cfg;
  cfg.lps = 20;
  cfg.end_time_s = 10;
  cfg.quantum_s = 0.001;
  const auto a = run_phold(cfg, 42);
  const auto b = run_phold(cfg, 42);
  EXPECT_EQ(a.events, b.events);
  EXPECT_EQ(a.fingerprint, b.fingerprint);
  EXPECT_GT(a.events, 20u * 16u * 5u);     // ~ 20*16/1.1 events per simulated second
  EXPECT_EQ(a.pending_at_end, 20u * 16u);  // PHOLD conserves its event population
}

}  // namespace
}  // namespace gremlins::sim
