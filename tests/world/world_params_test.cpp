#include "sim/experiments/world_params.hpp"

#include <gtest/gtest.h>

#include "world/world.hpp"

namespace gremlins::sim {
namespace {

TEST(WorldParams, DefaultsRoundTripAndMatchTheStructs) {
  const ConfigSource src("test.json");
  const WorldConfig c = parse_world_config(Json::object(), src, "world");
  EXPECT_DOUBLE_EQ(c.arena.side_m, 1.524);
  EXPECT_DOUBLE_EQ(c.footprint.taper_tolerance_m, 0.02);
  const Json emitted = world_schema().emit(c);
  EXPECT_EQ(world_schema().emit(parse_world_config(emitted, src, "world")), emitted);
  // Every leaf is listed with a unit and a meaning.
  for (const auto& p : world_schema().params()) {
    if (p.type == "object") continue;
    EXPECT_FALSE(p.meaning.empty()) << p.path;
  }
}

TEST(WorldParams, SetsNestedValues) {
  const ConfigSource src("test.json");
  const Json j =
      Json::parse(R"({"optics": {"led_range_m": 0.8}, "drive": {"motor": {"gear_ratio": 100}}})");
  const WorldConfig c = parse_world_config(j, src, "world");
  EXPECT_DOUBLE_EQ(c.optics.led_range_m, 0.8);
  EXPECT_DOUBLE_EQ(c.drive.motor.gear_ratio, 100);
  world::World w(c.world(), 3);
  EXPECT_DOUBLE_EQ(w.optics().params().led_range_m, 0.8);
}

TEST(WorldParams, CrossFieldConstraintsNameTheKey) {
  const ConfigSource src("test.json");
  auto message = [&](const char* text) {
    try {
      parse_world_config(Json::parse(text), src, "world");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(R"({"footprint": {"taper_tolerance_m": 0.03}})")
                .find("world.footprint.taper_tolerance_m"),
            std::string::npos);
  EXPECT_NE(
      message(R"({"footprint": {"plate_overlap_m": 0.2}})").find("world.footprint.plate_overlap_m"),
      std::string::npos);
  EXPECT_NE(message(R"({"optics": {"ring_radius_m": 0.06}})").find("test.json"), std::string::npos);
  EXPECT_NE(
      message(R"({"optics": {"led_half_angle_deg": 95}})").find("world.optics.led_half_angle_deg"),
      std::string::npos);
  EXPECT_NE(message(R"({"prediction": {"min_step_s": 5}})").find("world.prediction.min_step_s"),
            std::string::npos);
}

// The constraints are the schema's own check: a kind that embeds world_schema() as a
// group catches them when its document is resolved, with the value that breaks one.
TEST(WorldParams, CrossFieldConstraintsHoldWhenEmbeddedAsAGroup) {
  struct Doc {
    WorldConfig world;
  };
  Schema<Doc> doc;
  doc.group("world", &Doc::world, world_schema(), "world");
  try {
    doc.parse(Json::parse(R"({"world": {"footprint": {"plate_overlap_m": 0.2}}})"),
              ConfigSource("test.json"));
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'world.footprint.plate_overlap_m': expected a plate "
                                         "overlap below footprint.length_m, got 0.2"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gremlins::sim
