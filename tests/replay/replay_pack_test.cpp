#include "replay/replay_pack.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "sim/json.hpp"

namespace gremlins::replay {
using sim::Json;

namespace {

const char* const kHeader =
    R"({"format":"gremlins-trace","version":2,"kind":"mission","robots":1})";

Json pack(const std::string& body, const ReplayOptions& o = {}, ReplayStats* st = nullptr) {
  std::istringstream in(std::string(kHeader) + "\n" + body);
  return Json::parse(pack_trace(in, "run.trace", o, st));
}

std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    pack_trace(in, "run.trace");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// Decodes a numeric column (delta-coded or not) to doubles.
std::vector<double> numbers(const Json& col) {
  std::vector<double> out;
  std::int64_t acc = 0;
  for (const auto& v : col.at("v")) {
    acc = col.contains("d") ? acc + v.get<std::int64_t>() : v.get<std::int64_t>();
    out.push_back(static_cast<double>(acc) / col.at("q").get<double>());
  }
  return out;
}

std::string pose(double t, double x, double y, double th, double v, double om) {
  std::ostringstream s;
  s.precision(17);
  s << R"({"t":)" << t << R"(,"ev":"pose","robot":0,"x":)" << x << R"(,"y":)" << y << R"(,"theta":)"
    << th << R"(,"v":)" << v << R"(,"omega":)" << om << "}\n";
  return s.str();
}

TEST(ReplayPack, RefusesUnknownVersionsAndNonTraces) {
  EXPECT_EQ(error_of(R"({"format":"gremlins-trace","version":3})"),
            "run.trace: line 1: key 'version': expected 1 or 2, got 3 (this replay is older than "
            "the trace)");
  EXPECT_EQ(error_of(R"({"format":"other","version":1})"),
            "run.trace: line 1: key 'format': expected \"gremlins-trace\"");
  EXPECT_EQ(error_of("not json"), "run.trace: line 1: expected the trace header (a JSON object)");
  EXPECT_EQ(error_of(""), "run.trace: empty file, expected a trace");
  EXPECT_EQ(error_of(std::string(kHeader) + "\n{\"t\":0,\"ev\":\"end\"}\n{\"ev\":\"x\"}\n"),
            "run.trace: line 3: expected an event object with a number 't' and a string 'ev'");
}

TEST(ReplayPack, RefusesAKeyGivenTwiceNamingTheLine) {
  EXPECT_EQ(error_of(R"({"format":"gremlins-trace","version":2,"version":1})"),
            "run.trace: duplicate key 'version' at line 1, column 40 (first at line 1, column 28)");
  EXPECT_EQ(error_of(std::string(kHeader) +
                     "\n{\"t\":0,\"ev\":\"end\"}\n{\"t\":1,\"ev\":\"a\",\"t\":2}\n"),
            "run.trace: duplicate key 't' at line 3, column 17 (first at line 3, column 2)");
}

TEST(ReplayPack, AcceptsVersionOneAndAHeaderOnlyTrace) {
  std::istringstream in(R"({"format":"gremlins-trace","version":1,"kind":"phold"})");
  const Json d = Json::parse(pack_trace(in, "x"));
  EXPECT_EQ(d.at("header").at("kind"), "phold");
  EXPECT_TRUE(d.at("streams").empty());
}

TEST(ReplayPack, DropsPoseSamplesOnTheArcAndKeepsChangesOfMotion) {
  // a circle at v = 0.1 m/s, omega = 0.5 rad/s sampled at 2 Hz, then a stop
  std::string body;
  const double v = 0.1, om = 0.5;
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.5 * k, th = om * t;
    body += pose(t, v / om * std::sin(th), -v / om * (std::cos(th) - 1), th, v, om);
  }
  body += pose(5.2, 0.1, 0.2, 2.6, 0, 0);
  ReplayStats st;
  const Json d = pack(body, {}, &st);
  const Json& p = d.at("streams").at("pose");
  EXPECT_EQ(p.at("n"), 2);  // the segment's start and the stop
  EXPECT_EQ(st.poses_dropped, 10u);
  EXPECT_EQ(numbers(p.at("cols").at("t")), (std::vector<double>{0, 5.2}));
  // a sample off the arc by 5 mm is kept
  body = pose(0, 0, 0, 0, 0.1, 0) + pose(1, 0.105, 0, 0, 0.1, 0) + pose(2, 0.2, 0, 0, 0, 0);
  EXPECT_EQ(pack(body).at("streams").at("pose").at("n"), 3);
}

TEST(ReplayPack, DropsBatterySamplesWithinTheToleranceOfTheLastKept) {
  // charge drawn at 0.033 mAh/s sampled at 2 Hz, the voltage held; then a 10 mV step
  std::string body;
  const auto battery = [](double t, double q, double v) {
    return "{\"t\":" + std::to_string(t) +
           ",\"ev\":\"battery\",\"robot\":0,\"charge_ah\":" + std::to_string(q) +
           ",\"v\":" + std::to_string(v) + "}\n";
  };
  for (int k = 0; k <= 20; ++k) body += battery(0.5 * k, 0.2 + 3.3e-5 * 0.5 * k, 7.3);
  body += battery(10.5, 0.2 + 3.3e-5 * 10.5, 7.29);
  const Json d = pack(body);
  const Json& b = d.at("streams").at("battery");
  // kept: the first, one every 0.1 mAh (every 3.5 s: t = 3.5, 7), the step and the last
  EXPECT_EQ(numbers(b.at("cols").at("t")), (std::vector<double>{0, 3.5, 7, 10.5}));
  EXPECT_EQ(d.at("pack").at("battery_tolerance_ah"), 1e-4);
  // with no tolerance every sample is kept
  ReplayOptions all;
  all.battery_tolerance_v = 0;
  all.battery_tolerance_ah = 0;
  EXPECT_EQ(pack(body, all).at("streams").at("battery").at("n"), 22);
}

TEST(ReplayPack, EncodesColumnsByType) {
  const Json d = pack(
      R"({"t":0.5,"ev":"leds","robot":0,"quadrants":5,"fine":true}
{"t":1.25,"ev":"leds","robot":0,"quadrants":1,"fine":false}
{"t":1.25,"ev":"fsm","robot":0,"state":"docking"}
{"t":2,"ev":"fsm","robot":0,"state":"climbing"}
{"t":3,"ev":"fsm","robot":0,"state":"docking"}
{"t":4,"ev":"climb","state":2,"lifts":[1,-1,0],"x_m":0.1234567}
)");
  const Json& s = d.at("streams");
  EXPECT_EQ(s.at("leds").at("cols").at("t").at("v"), (Json{500, 750}));
  EXPECT_EQ(s.at("leds").at("cols").at("quadrants").at("q"), 1);
  EXPECT_EQ(s.at("leds").at("cols").at("fine").at("v"), (Json{1, 0}));
  EXPECT_EQ(s.at("fsm").at("cols").at("state").at("s"), (Json{"docking", "climbing"}));
  EXPECT_EQ(s.at("fsm").at("cols").at("state").at("i"), (Json{0, 1, 0}));
  EXPECT_EQ(s.at("climb").at("cols").at("lifts").at("a"), (Json{Json{1, -1, 0}}));
  EXPECT_EQ(s.at("climb").at("cols").at("x_m").at("v"), (Json{123}));
  EXPECT_EQ(d.at("t0"), 0.5);
  EXPECT_EQ(d.at("t1"), 4);
}

TEST(ReplayPack, KeepsNumbersTooLargeForTheQuantumAsWritten) {
  const Json d = pack(R"({"t":1,"ev":"x","big":1e300,"n":12345678901234567}
)");
  EXPECT_EQ(d.at("streams").at("x").at("cols").at("big").at("a"), (Json{1e300}));
  EXPECT_EQ(d.at("streams").at("x").at("cols").at("n").at("a"), (Json{12345678901234567}));
}

TEST(ReplayPack, ThinsPosesUntilTheDocumentFitsTheBudget) {
  std::string body;
  for (int k = 0; k < 2000; ++k)  // a change of motion every 0.1 s: nothing is predicted
    body += pose(0.1 * k, 0.001 * k, 0, 0, (k % 2) ? 0.01 : 0.02, 0);
  ReplayStats full, thin;
  pack(body, {}, &full);
  EXPECT_EQ(full.min_interval_s, 0);
  ReplayOptions o;
  o.budget_bytes = static_cast<double>(full.bytes) / 4;
  const Json d = pack(body, o, &thin);
  EXPECT_LE(static_cast<double>(thin.bytes), o.budget_bytes);
  EXPECT_GE(thin.min_interval_s, 0.5);
  EXPECT_EQ(d.at("pack").at("min_interval_s"), thin.min_interval_s);
  EXPECT_GT(thin.pose_thin_m, 0);
  EXPECT_EQ(d.at("pack").at("pose_thin_tolerance_m"), thin.pose_thin_m);
  const auto t = numbers(d.at("streams").at("pose").at("cols").at("t"));
  EXPECT_DOUBLE_EQ(t.back(), 199.9);  // the last record is kept
}

TEST(ReplayPack, ThinsClimbSamplesToo) {
  std::string body;
  for (int k = 0; k < 2000; ++k)  // a sample every 0.1 s, three robots' values
    body += "{\"t\":" + std::to_string(0.1 * k) +
            ",\"ev\":\"climb_sample\",\"x_m\":" + std::to_string(0.001 * k) +
            ",\"base_z_m\":[0.1,0.2,0.3],\"bus_v\":[7.1,7.2,7.3]}\n";
  ReplayStats full, thin;
  const Json all = pack(body, {}, &full);
  EXPECT_EQ(all.at("streams").at("climb_sample").at("n"), 2000);
  ReplayOptions o;
  o.budget_bytes = static_cast<double>(full.bytes) / 4;
  const Json d = pack(body, o, &thin);
  EXPECT_LE(static_cast<double>(thin.bytes), o.budget_bytes);
  EXPECT_GE(thin.min_interval_s, 0.5);
  const auto t = numbers(d.at("streams").at("climb_sample").at("cols").at("t"));
  EXPECT_LT(t.size(), 500u);
  EXPECT_NEAR(t.back(), 199.9, 1e-9);  // the last sample is kept
}

}  // namespace
}  // namespace gremlins::replay
