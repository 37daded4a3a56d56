#include "sim/experiments/phy_params.hpp"

#include <gtest/gtest.h>

#include <string>

#include "sim/registry.hpp"

namespace gremlins::sim {
namespace {

std::string link_error(const Json& phy) {
  const auto* k = builtin_registry().find("link");
  try {
    k->resolve({{"phy", phy}}, ConfigSource("link.json"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(PhyParams, NoiseCellsBelowOneMicrosecondAreRejected) {
  // 1e-13 s rounded to 0 ps and divided by it (SIGFPE); 1e-12 s never finished
  for (const double v : {1e-13, 1e-12, 1e-9, 9.9e-7}) {
    const std::string e = link_error({{"slicer", {{"noise_cell_s", v}}}});
    EXPECT_NE(e.find("key 'phy.slicer.noise_cell_s'"), std::string::npos) << v << ": " << e;
  }
  EXPECT_EQ(link_error({{"slicer", {{"noise_cell_s", 0.0}}}}), "");
  EXPECT_EQ(link_error({{"slicer", {{"noise_cell_s", 1e-6}}}}), "");
}

TEST(PhyParams, FramingMarkersMustBeDistinct) {
  EXPECT_NE(link_error({{"framing", {{"eom", "0x02"}}}}).find("key 'phy.framing.eom'"),
            std::string::npos);
  EXPECT_NE(link_error({{"framing", {{"escaping", true}, {"esc", "0x03"}}}})
                .find("key 'phy.framing.esc'"),
            std::string::npos);
  // without escaping the escape byte is unused
  EXPECT_EQ(link_error({{"framing", {{"esc", "0x03"}}}}), "");
  // markers with bit 7 set would equal sender bytes
  EXPECT_NE(link_error({{"framing", {{"som", "0x81"}}}}).find("key 'phy.framing.som'"),
            std::string::npos);
  EXPECT_EQ(link_error({{"framing", {{"som", "0x81"}, {"escaping", true}}}}), "");
}

TEST(PhyParams, LinkRunsLongerThanThePicosecondClockAreRejected) {
  const auto* k = builtin_registry().find("link");
  std::string e;
  try {
    k->resolve({{"packets", 10'000'000}, {"gap_s", 100}}, ConfigSource("link.json"));
  } catch (const ConfigError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("key 'packets'"), std::string::npos) << e;
  EXPECT_EQ(link_error(Json::object()), "");
}

TEST(PhyParams, KindsCanChangeADefault) {
  phy::PhyParams d;
  d.framing.crc = true;
  const Json r = phy_schema(d).emit(phy_schema(d).parse(Json::object(), ConfigSource("x")));
  EXPECT_EQ(r["framing"]["crc"], true);
  EXPECT_EQ(
      phy_schema().emit(phy_schema().parse(Json::object(), ConfigSource("x")))["framing"]["crc"],
      false);
}

}  // namespace
}  // namespace gremlins::sim
