// Every built-in kind checks its constraints between fields when a document is resolved
// (Schema::check), so `gremlins validate` and a sweep's up-front check catch them, and a
// run never meets them as an error.

#include "sim/registry.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "sim/schema.hpp"

namespace gremlins::sim {
namespace {

using ::testing::HasSubstr;

// Resolves `params` as a document of `kind`; returns the error message, "" if it resolved.
std::string resolve_error(const std::string& kind, const Json& params) {
  const auto* k = builtin_registry().find(kind);
  if (!k) return "no kind " + kind;
  try {
    k->resolve(params, ConfigSource("t.json"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Registry, EveryKindResolvesItsDefaults) {
  for (const auto& name : builtin_registry().names())
    EXPECT_EQ(resolve_error(name, Json::object()), "") << name;
}

TEST(Registry, FailureDetectionNeedsTwoRobotsAtResolveTime) {
  // was a ConfigError thrown by the run, after `validate` had passed the document
  EXPECT_THAT(resolve_error("failure-detection", {{"robots", 1}}),
              HasSubstr("t.json: key 'robots': expected at least 2 robots"));
  EXPECT_EQ(resolve_error("failure-detection", {{"robots", 2}}), "");
}

TEST(Registry, TimeParametersStayInsideTheKernelClock) {
  // des::Time is int64 ns: a time beyond kMaxTimeS, or a positive one below a
  // nanosecond (it would round to zero), is rejected with its key.
  EXPECT_THAT(resolve_error("alliance-takeover", {{"alliance", {{"rho_s", 1e300}}}}),
              HasSubstr("key 'alliance.rho_s': expected a number in [1e-09, 1000000000]"));
  EXPECT_THAT(resolve_error("alliance-takeover", {{"alliance", {{"update_period_s", 1e-12}}}}),
              HasSubstr("key 'alliance.update_period_s'"));
  EXPECT_THAT(resolve_error("alliance-takeover", {{"alliance", {{"psi_s", 1e12}}}}),
              HasSubstr("key 'alliance.psi_s': expected a time in [1e-09, 1000000000] s"));
  EXPECT_THAT(resolve_error("alliance-takeover", {{"stage_durations_s", {1, 2, 3, 4, 1e300}}}),
              HasSubstr("key 'stage_durations_s[4]'"));
  EXPECT_THAT(resolve_error("alliance-tasks", {{"durations_s", {{1e-12, 1}, {1, 1}}}}),
              HasSubstr("key 'durations_s[0][0]'"));
  EXPECT_THAT(resolve_error("alliance-tasks", {{"failures", {{{"robot", 0}, {"time_s", 1e300}}}}}),
              HasSubstr("key 'failures[0].time_s'"));
  EXPECT_THAT(resolve_error("phold", {{"mean_delay_s", 1e300}}), HasSubstr("key 'mean_delay_s'"));
  EXPECT_THAT(resolve_error("phold", {{"lookahead_s", 1e300}}), HasSubstr("key 'lookahead_s'"));
  EXPECT_EQ(resolve_error("phold", {{"end_time_s", kMaxTimeS}}), "");
  EXPECT_THAT(resolve_error("phold", {{"end_time_s", 2 * kMaxTimeS}}),
              HasSubstr("key 'end_time_s'"));
}

TEST(Registry, ElectionPowerUpsMustEndBeforeTheRun) {
  EXPECT_THAT(resolve_error("election", {{"robots", 100}, {"interval_s", 40}}),
              HasSubstr("key 'interval_s': expected power-ups that end before duration_s"));
  EXPECT_THAT(
      resolve_error("election", {{"power_up", "window"}, {"window_s", 10}, {"duration_s", 5}}),
      HasSubstr("key 'window_s'"));
  EXPECT_EQ(resolve_error("election", {{"robots", 100}, {"interval_s", 30}}), "");
}

TEST(Registry, AllianceOverTheMacStaysInsideThePicosecondClock) {
  EXPECT_THAT(resolve_error("alliance-takeover", {{"medium", "mac"}, {"duration_s", 1e7}}),
              HasSubstr("key 'duration_s': expected less than 8640000 s with medium \"mac\""));
  EXPECT_EQ(resolve_error("alliance-takeover", {{"medium", "ideal"}, {"duration_s", 1e7}}), "");
}

TEST(Registry, MacWindowsGrowUpToTheirMaximum) {
  EXPECT_THAT(resolve_error("frame", {{"mac", {{"claim_slots_min", 64}, {"claim_slots_max", 8}}}}),
              HasSubstr("key 'mac.claim_slots_max': expected at least claim_slots_min (64)"));
  EXPECT_THAT(
      resolve_error("frame", {{"mac", {{"join_backoff_initial", 300}, {"join_backoff_max", 256}}}}),
      HasSubstr("key 'mac.join_backoff_max': expected at least join_backoff_initial (300)"));
  EXPECT_THAT(
      resolve_error("alliance-tasks", {{"medium", "mac"}, {"mac", {{"claim_slots_max", 4}}}}),
      HasSubstr("key 'mac.claim_slots_max'"));
}

}  // namespace
}  // namespace gremlins::sim
