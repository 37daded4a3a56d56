// Whole-scenario check (DESIGN tier 3): the default climb-trials experiment reproduces
// appendix C's table C.1 as a distribution (the project's acceptance figures).

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace gremlins::sim
