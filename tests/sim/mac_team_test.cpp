#include "sim/experiments/mac_team_params.hpp"

#include <gtest/gtest.h>

#include <string>

#include "sim/registry.hpp"

namespace gremlins::sim {
namespace {

// Resolves a document of `kind`; returns the error message, "" if it resolved.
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

TEST(MacTeam, TeamSizeBeyondTheIdWidthIsRejectedAtResolveTime) {
  for (const char* kind : {"frame", "election", "failure-detection"}) {
    const std::string e = resolve_error(kind, {{"robots", 300}});
    EXPECT_NE(e.find("key 'robots'"), std::string::npos) << kind << ": " << e;
    EXPECT_NE(e.find("mac.id_bytes = 2"), std::string::npos) << e;
    EXPECT_EQ(resolve_error(kind, {{"robots", 300}, {"mac", {{"id_bytes", 2}}}}), "");
  }
}

TEST(MacTeam, AutoIdBytesTakeOneByteUpTo255RobotsAndTwoAbove) {
  EXPECT_EQ(mac::resolve_id_bytes(0, 255), 1);
  EXPECT_EQ(mac::resolve_id_bytes(0, 256), 2);
  EXPECT_EQ(mac::resolve_id_bytes(1, 1000), 1);  // as set: resolve-time check rejects it
  EXPECT_EQ(resolve_error("election", {{"robots", 1000}, {"mac", {{"id_bytes", "auto"}}}}), "");
  const std::string e = resolve_error("frame", {{"mac", {{"id_bytes", "two"}}}});
  EXPECT_NE(e.find("key 'mac.id_bytes'"), std::string::npos) << e;
  EXPECT_NE(e.find("1, 2 or \"auto\""), std::string::npos) << e;
  EXPECT_NE(resolve_error("frame", {{"mac", {{"id_bytes", 3}}}}), "");
}

TEST(MacTeam, JoinSchemeUnderSyncAssignedIsWarnedAndReportedAsRun) {
  for (const char* kind : {"frame", "election", "failure-detection"}) {
    const auto* k = builtin_registry().find(kind);
    ASSERT_NE(k, nullptr);
    const Json sa = {{"mac", {{"schedule", "sync_assigned"}, {"join_scheme", "adaptive"}}}};
    const auto w = k->overridden(sa);
    ASSERT_EQ(w.size(), 1u) << kind;
    EXPECT_EQ(w[0].rfind("mac.join_scheme:", 0), 0u) << w[0];
    EXPECT_TRUE(k->overridden({{"mac", {{"join_scheme", "adaptive"}}}}).empty()) << kind;
    EXPECT_TRUE(k->overridden({{"mac", {{"schedule", "sync_assigned"}}}}).empty()) << kind;
  }
  mac::MacParams m;
  m.join_scheme = mac::JoinScheme::adaptive;
  EXPECT_EQ(join_scheme_used(m), "adaptive");
  m.schedule = mac::Schedule::sync_assigned;
  EXPECT_EQ(join_scheme_used(m), "sync_assigned");
}

TEST(MacTeam, ListenTimeNotAboveTheLongestSilenceIsRejectedAtResolveTime) {
  // the first version's defaults: 0.5 s against 8 jitter slots of 73.8 ms
  const std::string e =
      resolve_error("frame", {{"mac", {{"listen_s", 0.5}, {"lone_jitter_slots", 8}}}});
  EXPECT_NE(e.find("key 'mac.listen_s'"), std::string::npos) << e;
  EXPECT_NE(e.find("longest silence"), std::string::npos) << e;
  // the thesis's one-second frame clock needs a longer listen
  EXPECT_NE(resolve_error("election", {{"mac", {{"min_frame_period_s", 1.0}}}}), "");
  EXPECT_EQ(resolve_error("election", {{"mac", {{"min_frame_period_s", 1.0}, {"listen_s", 4.5}}}}),
            "");
  EXPECT_EQ(resolve_error("frame", Json::object()), "");  // the defaults pass
}

TEST(MacTeam, DurationsBeyondThePicosecondClockAreRejected) {
  const std::string e = resolve_error("frame", {{"duration_s", 1e7}});
  EXPECT_NE(e.find("key 'duration_s'"), std::string::npos) << e;
}

TEST(MacTeam, MacExperimentsRunTheCrcWithEscaping) {
  const auto* k = builtin_registry().find("frame");
  const Json r = k->resolve(Json::object(), ConfigSource("t.json"));
  EXPECT_EQ(r["phy"]["framing"]["crc"], true);
  EXPECT_EQ(r["phy"]["framing"]["escaping"], true);
}

// A dead leader's successor leads, the revived victim rejoins, and a later trial may
// make the first leader lead again: its frames before and after are two leaderships,
// and the gap between them (elections, other leaders' frames) is no frame period.
TEST(MacTeam, LeaderVictimsFramePeriodIsMeasuredWithinOneLeadership) {
  const auto* k = builtin_registry().find("failure-detection");
  ASSERT_NE(k, nullptr);
  for (const int robots : {3, 10}) {
    const Json cfg =
        k->resolve({{"robots", robots}, {"victim", "leader"}, {"trials", 10}}, ConfigSource("t"));
    const Json m = k->run(cfg, RunContext{}).metrics;
    ASSERT_EQ(m["trials_done"], 10) << robots;
    const double predicted = m["predicted_frame_period_s"].get<double>();
    const Json& f = m["frame_period_s"];
    ASSERT_GT(f["n"].get<int>(), 10) << robots;
    // Longer than predicted only by the adaptive join slots and a new leader's jitter.
    EXPECT_GE(f["p50"].get<double>(), predicted) << robots;
    EXPECT_LT(f["max"].get<double>(), 2 * predicted) << robots;
    EXPECT_LT(f["mean"].get<double>(), 1.25 * predicted) << robots;
  }
}

}  // namespace
}  // namespace gremlins::sim
