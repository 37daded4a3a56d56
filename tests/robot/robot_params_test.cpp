// The robot plant's schemas (sim/experiments/robot_params.hpp): every constraint between
// fields is caught when a document is resolved (what `gremlins validate` and a sweep's
// up-front check run), with the key path of the field to change.

#include "sim/experiments/robot_params.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/registry.hpp"

namespace gremlins::sim {
namespace {

using ::testing::HasSubstr;

// The message of resolving `doc` with `kind`, or "" if it resolves.
std::string resolve_error(const std::string& kind, const Json& doc) {
  const auto* k = builtin_registry().find(kind);
  EXPECT_NE(k, nullptr) << kind;
  try {
    k->resolve(doc, ConfigSource("exp.json"));
    return "";
  } catch (const ConfigError& e) {
    return e.what();
  }
}

void expect_error(const std::string& kind, const char* doc, const std::string& what) {
  EXPECT_THAT(resolve_error(kind, Json::parse(doc)), HasSubstr(what)) << doc;
}

TEST(RobotParams, DefaultsResolve) {
  for (const char* kind : {"climb", "climb-trials", "battery-discharge", "motor-step"})
    EXPECT_EQ(resolve_error(kind, Json::object()), "") << kind;
}

TEST(RobotParams, NormalDistributionWithLoAboveHiIsRejected) {
  const Json doc = Json::parse(R"j({"variation": {"resistance_factor":
      {"dist": "normal", "mean": 1, "sd": 0.1, "lo": 1.2, "hi": 0.8}}})j");
  const auto e = resolve_error("climb-trials", doc);
  EXPECT_THAT(e, HasSubstr("variation.resistance_factor.hi"));
  EXPECT_THAT(e, HasSubstr("hi >= lo"));
  // The same with an infinite bound on the wrong side.
  const Json inf = Json::parse(R"j({"variation": {"torque_constant_factor":
      {"dist": "normal", "mean": 1, "sd": 0.1, "lo": 2, "hi": 1}}})j");
  EXPECT_THAT(resolve_error("climb", inf), HasSubstr("variation.torque_constant_factor"));
}

TEST(RobotParams, DistributionSamplesMustFitTheirQuantity) {
  // A depth of discharge beyond the pack, a factor that could make a resistance negative.
  expect_error("climb-trials", R"j({"variation": {"initial_dod":
      {"dist": "uniform", "lo": 0.5, "hi": 1.2}}})j",
               "variation.initial_dod");
  expect_error("climb-trials", R"j({"variation": {"resistance_factor":
      {"dist": "normal", "mean": 1, "sd": 0.5, "lo": -1, "hi": 2}}})j",
               "variation.resistance_factor");
}

TEST(RobotParams, HugeRobotNumbersInGaitConditionsAreRejectedWithoutOverflow) {
  for (const char* when : {"2147483648F(1)", "99999999999999999999999S(0)", "1001F(1)"}) {
    Json doc = Json::parse(R"j({"gait": {"states": [{"lifts": [0], "forward": 1,
        "transitions": [{"when": "", "next": 0}]}]}})j");
    doc["gait"]["states"][0]["transitions"][0]["when"] = when;
    EXPECT_THAT(resolve_error("climb", doc), HasSubstr("gait.states[0].transitions")) << when;
  }
  // Next-state indices and lift entries that would wrap when narrowed to int.
  expect_error("climb", R"j({"gait": {"states": [{"lifts": [0],
      "transitions": [{"when": "1F(1)", "next": 4294967296}]}]}})j",
               "next state index");
  expect_error("climb", R"j({"gait": {"states": [{"lifts":
      [4294967296], "done": true}]}})j",
               "gait.states[0].lifts");
  expect_error("climb", R"j({"gait": "single-leg-4294967297"})j", "gait");
  expect_error("climb", R"j({"gait": "wave-0"})j", "\"wave-N\"");
  expect_error("climb", R"j({"gait": "wave-1001"})j", "\"wave-N\"");
}

TEST(RobotParams, TravellingWaveIsSelectedByNameAndEmittedAsIt) {
  const auto* k = builtin_registry().find("climb");
  ASSERT_NE(k, nullptr);
  const Json r = k->resolve(Json{{"gait", "wave-50"}}, ConfigSource("exp.json"));
  EXPECT_EQ(r.at("gait"), "wave-50");
}

TEST(RobotParams, CrossFieldConstraintsAreCheckedAtResolve) {
  struct Case {
    const char* kind;
    const char* doc;
    const char* path;
  };
  const Case cases[] = {
      {"climb", R"j({"body": {"lift": {"theta_min_deg": 60, "theta_max_deg": 40}}})j",
       "body.lift.theta_max_deg"},
      {"climb-trials", R"j({"body": {"brownout_v": 9}})j", "body.brownout_v"},
      {"climb", R"j({"body": {"hbridge_drop_v": 12}})j", "body.hbridge_drop_v"},
      {"climb-trials", R"j({"executor": {"lift_timeout_s": 60, "state_timeout_s": 50}})j",
       "executor.lift_timeout_s"},
      {"climb", R"j({"executor": {"state_timeout_s": 500, "max_time_s": 100}})j",
       "executor.state_timeout_s"},
      {"climb", R"j({"executor": {"max_time_s": 1e12}})j", "executor.max_time_s"},
      {"climb", R"j({"faults": {"coupling_window_s": 4000}})j", "faults.coupling_window_s"},
      {"battery-discharge", R"j({"cutoff_v": 9})j", "cutoff_v"},
      {"battery-discharge", R"j({"current_a": 50, "cutoff_v": 6})j", "cutoff_v"},
  };
  for (const auto& c : cases) {
    const auto e = resolve_error(c.kind, Json::parse(c.doc));
    EXPECT_THAT(e, HasSubstr(std::string("key '") + c.path + "'")) << c.doc;
    EXPECT_THAT(e, HasSubstr("exp.json")) << c.doc;
  }
}

TEST(RobotParams, TableNamesSelectPrintedAndAdaptedTables) {
  const auto* k = builtin_registry().find("climb");
  for (const char* name : {"table-5.1", "table-5.1-adapted", "table-5.1-printed"}) {
    const Json r = k->resolve(Json{{"gait", name}}, ConfigSource("<test>"));
    EXPECT_EQ(r["gait"], name);
  }
}

}  // namespace
}  // namespace gremlins::sim
