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

}  // namespace
}  // namespace gremlins::sim
