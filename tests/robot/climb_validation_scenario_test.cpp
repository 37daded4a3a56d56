// Whole-scenario check of what the climbing model predicts without having been fitted to
// it (docs/robot.md, "Validation"): climb-trials on a seed the calibration never saw
// (seed 101; the calibration used seed 1), its predictions tested against table C.1.

#include <gtest/gtest.h>

#include "sim/registry.hpp"

namespace gremlins::sim {
namespace {

TEST(ClimbValidationScenario, UncalibratedPredictionsOnAnUnseenSeed) {
  const auto* kind = builtin_registry().find("climb-trials");
  ASSERT_NE(kind, nullptr);
  const Json resolved = kind->resolve(Json{{"trials", 340}}, ConfigSource("<test>"));
  const auto r = kind->run(resolved, {101, 0});
  const auto& v = r.metrics.at("validation");
  // Not rejected after Holm's adjustment over the family of four predictions: the times
  // of the mechanical and sensor failures and the spread of the successful climbs.
  for (const char* t : {"mechanical_times", "sensor_times", "success_times"}) {
    EXPECT_GE(v.at(t).at("p_holm").get<double>(), 0.05) << t;
    EXPECT_FALSE(v.at(t).at("rejected_at_5pct").get<bool>()) << t;
  }
  // The stair reached by failed trials is the prediction the model does not meet: too
  // many failures while the rear robot is still below stair 1's tread (docs/robot.md says
  // what the model lacks). Should a model change fix it, this check tells to update them.
  const auto& stairs = v.at("failed_stair_reached");
  EXPECT_GT(stairs.at("model_shares")[0].get<double>(), 7.0 / 26 + 0.15);
  EXPECT_LT(stairs.at("p").get<double>(), 0.05);
  // Every successful trial's time is in the metrics, the thesis's in the reference block.
  EXPECT_EQ(r.metrics.at("success_times_s").size(),
            r.metrics.at("outcomes").at("success").get<std::size_t>());
  EXPECT_EQ(r.reference.at("table_c1").at("trials").size(), 34u);
  EXPECT_FALSE(r.metrics.contains("thesis_shares"));
}

}  // namespace
}  // namespace gremlins::sim
