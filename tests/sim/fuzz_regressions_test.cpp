// Inputs found or confirmed by the libFuzzer targets (fuzz/, docs/fuzzing.md), replayed
// through the public API; each input is also kept in fuzz/regressions/<target>/.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "behavior/gait_table.hpp"
#include "sim/experiment_spec.hpp"
#include "sim/registry.hpp"
#include "sim/runner.hpp"
#include "sim/sweep_spec.hpp"

namespace gremlins::sim {
namespace {

using ::testing::HasSubstr;

// The ConfigError message of resolving `doc` with `sets`, or "" if it resolves.
std::string resolve_error(const std::string& doc, const std::vector<std::string>& sets = {}) {
  try {
    std::vector<Override> o;
    for (const auto& s : sets) o.push_back(parse_override(s));
    resolve_experiment(parse_experiment(doc, "fuzz.json", o), builtin_registry());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// fuzz/regressions/fuzz_experiment/set-value-not-utf8: `--set layout=\xff` on frame.json
// escaped as json.exception.type_error.316 from the error message's dump.
TEST(FuzzRegressions, NumberBeyondDoubleRangeIsBadInputNotALibraryError) {
  // nlohmann-json throws out_of_range, not parse_error, for 61e30800 in a document;
  // found by fuzz_experiment.
  EXPECT_THROW(parse_experiment(R"({"kind": "phold", "lps": 61e30800})", "x.json", {}),
               ConfigError);
}

TEST(FuzzRegressions, SetValueNotUtf8GetsOurMessage) {
  const std::string msg = resolve_error(R"({"kind": "frame"})", {"layout=\xff"});
  EXPECT_THAT(msg, HasSubstr("--set layout: expected UTF-8 text"));
}

// fuzz/regressions/fuzz_experiment/deep-nesting: a value nested 100000 deep reaching a
// schema error was dumped recursively into the message and overflowed the stack.
TEST(FuzzRegressions, DeeplyNestedValueInABadKeyGetsAShortMessage) {
  const int depth = 100000;
  const std::string doc =
      R"({"kind": "phold", "lps": )" + std::string(depth, '[') + std::string(depth, ']') + "}";
  const std::string msg = resolve_error(doc);
  EXPECT_THAT(msg, HasSubstr("key 'lps': expected an integer"));
  EXPECT_LT(msg.size(), 200u);
}

// Bug in src/phy/transceiver.cpp:236 (noise cells rounded to 0 ps, then divided by):
// `gremlins run experiments/link.json --set phy.slicer.noise_cell_s=1e-13` dies with
// SIGFPE once the run starts. Input: fuzz/regressions/fuzz_experiment/noise-cell-1e-13.
// The fix must reject the value when the document is resolved.
TEST(FuzzRegressions, NoiseCellBelowOnePicosecondIsRejectedAtResolve) {
  EXPECT_THAT(resolve_error(R"({"kind": "link"})", {"phy.slicer.noise_cell_s=1e-13"}),
              HasSubstr("key 'phy.slicer.noise_cell_s'"));
}

// Bug in src/phy/transceiver.cpp (one event per 128 ps of noise): with
// noise_cell_s=1e-12 a link run does not end in any useful time (libFuzzer timeout).
// Input: fuzz/regressions/fuzz_experiment/noise-cell-1e-12.
TEST(FuzzRegressions, NoiseCellOfOnePicosecondIsRejectedAtResolve) {
  EXPECT_THAT(resolve_error(R"({"kind": "link"})", {"phy.slicer.noise_cell_s=1e-12"}),
              HasSubstr("key 'phy.slicer.noise_cell_s'"));
}

// Bug in src/sim/experiments/robot_params.cpp:135 and src/robot/distribution.cpp:22: a
// normal distribution with lo > hi is accepted and reaches std::clamp(a, lo, hi), which
// is undefined for lo > hi. Input: fuzz/regressions/fuzz_experiment/normal-lo-above-hi.
TEST(FuzzRegressions, NormalDistributionWithLoAboveHiIsRejected) {
  const std::string msg = resolve_error(
      R"({"kind": "climb-trials", "trials": 1, "variation": {"initial_dod":
          {"dist": "normal", "mean": 0.3, "sd": 0.1, "lo": 0.5, "hi": 0.2}}})");
  EXPECT_THAT(msg, HasSubstr("variation.initial_dod"));
}

// Bug in src/behavior/gait_table.cpp:11: the robot number of a condition is accumulated in
// an int without a bound (signed overflow, UBSan), so "4294967297F(1)" reads as robot 1.
// Input: fuzz/regressions/fuzz_gait/condition-robot-overflow.
TEST(FuzzRegressions, GaitConditionWithAHugeRobotNumberIsMalformed) {
  behavior::GaitCondition c;
  EXPECT_FALSE(behavior::parse_condition("4294967297F(1)", c));
  EXPECT_FALSE(behavior::parse_condition("99999999999S(0)", c));
}

// Bug in src/sim/sweep_spec.cpp:38-39: an integral range near INT64_MAX computes
// start + i * step in int64 and overflows (UBSan), giving values below start.
// Input: fuzz/regressions/fuzz_sweep/range-int64-overflow.
TEST(FuzzRegressions, IntegralSweepRangeNearInt64MaxDoesNotWrap) {
  const Json doc = Json::parse(R"({"base": {"kind": "phold"}, "grid": {"lps":
      {"start": 9223372036854775000, "stop": 9223372036854775807, "step": 1}}})");
  try {
    const SweepSpec s = parse_sweep(doc, "fuzz-sweep.json", ".");
    for (const auto& v : s.grid.at(0).values) {
      ASSERT_TRUE(v.is_number_integer());
      EXPECT_GE(v.get<std::int64_t>(), std::int64_t{9223372036854775000});
    }
  } catch (const ConfigError&) {
    SUCCEED();  // rejecting the range is a fix too
  }
}

}  // namespace
}  // namespace gremlins::sim
