#include "sim/schema.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace gremlins::sim {
namespace {

using ::testing::HasSubstr;

struct Inner {
  double rate_hz = 0;
  bool enabled = false;
};
struct Outer {
  std::int64_t count = 0;
  double level = 0;
  std::string mode;
  Inner inner;
  std::optional<Inner> extra;
  std::vector<int> bytes;
};

Schema<Inner> inner_schema() {
  Schema<Inner> s;
  s.number("rate_hz", &Inner::rate_hz, 2400, Bounds::above(0), "Hz", "bit rate");
  s.boolean("enabled", &Inner::enabled, true, "switch");
  return s;
}

const Schema<Outer>& outer_schema() {
  static const Schema<Outer> s = [] {
    Schema<Outer> s;
    s.integer("count", &Outer::count, std::int64_t{3}, std::int64_t{1}, std::int64_t{100}, "1",
              "how many");
    s.number("level", &Outer::level, 0.5, Bounds::between(0, 1), "1", "fraction");
    s.choice("mode", &Outer::mode, "fast", {"fast", "slow"}, "mode");
    s.group("inner", &Outer::inner, inner_schema(), "nested");
    s.optional_group("extra", &Outer::extra, inner_schema(), "optional nested");
    s.custom(
        "bytes", &Outer::bytes, std::vector<int>{1, 2}, "array of integers", "", "",
        [](const Json& v, const ConfigSource& src, const std::string& path) {
          if (!v.is_array()) src.fail(path, "an array", &v);
          return v.get<std::vector<int>>();
        },
        [](const std::vector<int>& b) { return Json(b); }, "payload");
    return s;
  }();
  return s;
}

std::string error_of(const Json& j) {
  try {
    outer_schema().parse(j, ConfigSource("f.json"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Schema, EmptyObjectGivesAllDefaults) {
  const Outer o = outer_schema().parse(Json::object(), ConfigSource("f.json"));
  EXPECT_EQ(o.count, 3);
  EXPECT_DOUBLE_EQ(o.level, 0.5);
  EXPECT_EQ(o.mode, "fast");
  EXPECT_DOUBLE_EQ(o.inner.rate_hz, 2400);
  EXPECT_TRUE(o.inner.enabled);
  EXPECT_FALSE(o.extra.has_value());
  EXPECT_EQ(o.bytes, (std::vector<int>{1, 2}));
}

TEST(Schema, EmitThenParseRoundTrips) {
  const Json in = Json::parse(
      R"({"count": 7, "level": 0.25, "mode": "slow", "inner": {"rate_hz": 1200},
          "extra": {"enabled": false}, "bytes": [5]})");
  const Json resolved = outer_schema().emit(outer_schema().parse(in, ConfigSource("f.json")));
  EXPECT_EQ(resolved["count"], 7);
  EXPECT_EQ(resolved["inner"]["rate_hz"], 1200.0);
  EXPECT_EQ(resolved["inner"]["enabled"], true);
  EXPECT_EQ(resolved["extra"]["enabled"], false);
  EXPECT_EQ(outer_schema().emit(outer_schema().parse(resolved, ConfigSource("g"))), resolved);
}

TEST(Schema, AbsentOptionalGroupIsLeftOutOfResolvedConfig) {
  const Json resolved =
      outer_schema().emit(outer_schema().parse(Json::object(), ConfigSource("f")));
  EXPECT_FALSE(resolved.contains("extra"));
  EXPECT_TRUE(resolved.contains("inner"));
}

TEST(Schema, UnknownKeySuggestsNearestValidOne) {
  const std::string e = error_of(Json::parse(R"({"cuont": 3})"));
  EXPECT_THAT(e, HasSubstr("f.json"));
  EXPECT_THAT(e, HasSubstr("unknown key 'cuont'"));
  EXPECT_THAT(e, HasSubstr("did you mean 'count'?"));
}

TEST(Schema, UnknownNestedKeyNamesFullPath) {
  const std::string e = error_of(Json::parse(R"({"inner": {"rate": 3}})"));
  EXPECT_THAT(e, HasSubstr("unknown key 'inner.rate'"));
  EXPECT_THAT(e, HasSubstr("did you mean 'rate_hz'?"));
}

TEST(Schema, WrongTypeNamesKeyAndExpectation) {
  const std::string e = error_of(Json::parse(R"({"count": "many"})"));
  EXPECT_THAT(e, HasSubstr("key 'count': expected an integer in [1, 100], got \"many\""));
  EXPECT_THAT(error_of(Json::parse(R"({"inner": {"enabled": 1}})")),
              HasSubstr("key 'inner.enabled': expected true or false, got 1"));
  EXPECT_THAT(error_of(Json::parse(R"({"inner": 5})")),
              HasSubstr("key 'inner': expected an object"));
}

TEST(Schema, OutOfRangeValuesAreRejected) {
  EXPECT_THAT(error_of(Json::parse(R"({"count": 0})")), HasSubstr("got 0"));
  EXPECT_THAT(error_of(Json::parse(R"({"count": 101})")), HasSubstr("got 101"));
  EXPECT_THAT(error_of(Json::parse(R"({"level": 1.5})")),
              HasSubstr("key 'level': expected a number in [0, 1], got 1.5"));
  EXPECT_THAT(error_of(Json::parse(R"({"inner": {"rate_hz": 0}})")),
              HasSubstr("expected a number > 0"));
}

TEST(Schema, IntegerAcceptsIntegralFloatsOnly) {
  EXPECT_EQ(outer_schema().parse(Json::parse(R"({"count": 1e1})"), ConfigSource("f")).count, 10);
  EXPECT_THAT(error_of(Json::parse(R"({"count": 2.5})")), HasSubstr("got 2.5"));
  EXPECT_THAT(error_of(Json::parse(R"({"count": true})")), HasSubstr("got true"));
}

TEST(Schema, ChoiceSuggestsNearestOption) {
  EXPECT_THAT(error_of(Json::parse(R"({"mode": "slwo"})")),
              HasSubstr("expected one of \"fast\", \"slow\" (did you mean \"slow\"?)"));
}

TEST(Schema, CustomParserReportsThroughSource) {
  EXPECT_THAT(error_of(Json::parse(R"({"bytes": 3})")),
              HasSubstr("key 'bytes': expected an array"));
}

TEST(Schema, ParamsListNestedPathsInDeclarationOrder) {
  std::vector<std::string> paths;
  for (const auto& p : outer_schema().params()) paths.push_back(p.path);
  EXPECT_EQ(paths,
            (std::vector<std::string>{"count", "level", "mode", "inner.rate_hz", "inner.enabled",
                                      "extra", "extra.rate_hz", "extra.enabled", "bytes"}));
  const auto params = outer_schema().params();
  EXPECT_EQ(params[3].unit, "Hz");
  EXPECT_EQ(params[3].default_value, 2400.0);
  EXPECT_EQ(params[0].constraint, "in [1, 100]");
}

// Shared groups: a shared schema's keys carry the path it is embedded at; an outer shared
// group wins over an inner one; an own group keeps its shared groups, prefixed.
struct Layer {
  Inner inner;
  double gain = 0;
};
struct Own {
  Inner inner;
  Layer layer;
};
struct Top {
  double x = 0;
  Layer layer;
  Own own;
  bool late = false;
};

Schema<Inner> shared_inner() {
  Schema<Inner> s = inner_schema();
  s.shared();
  return s;
}

Schema<Layer> layer_schema() {
  Schema<Layer> s;
  s.shared();
  s.group("inner", &Layer::inner, shared_inner(), "inner layer");
  s.number("gain", &Layer::gain, 1, Bounds::at_least(0), "1", "gain");
  return s;
}

Schema<Top> top_schema() {
  Schema<Own> own;
  own.group("inner", &Own::inner, inner_schema(), "own inner");
  own.group("layer", &Own::layer, layer_schema(), "a layer inside an own group");
  Schema<Top> s;
  s.number("x", &Top::x, 0, Bounds{}, "1", "x");
  s.group("layer", &Top::layer, layer_schema(), "the layer");
  s.group("own", &Top::own, own, "own group");
  s.boolean("late", &Top::late, false, "declared after the groups");
  return s;
}

TEST(Schema, SharedGroupsNameTheirKeys) {
  const auto params = top_schema().params();
  std::vector<std::pair<std::string, std::string>> got;
  for (const auto& p : params) got.emplace_back(p.path, p.group);
  EXPECT_EQ(got, (std::vector<std::pair<std::string, std::string>>{
                     {"x", ""},
                     {"layer.inner.rate_hz", "layer"},
                     {"layer.inner.enabled", "layer"},
                     {"layer.gain", "layer"},
                     {"own.inner.rate_hz", ""},
                     {"own.inner.enabled", ""},
                     {"own.layer.inner.rate_hz", "own.layer"},
                     {"own.layer.inner.enabled", "own.layer"},
                     {"own.layer.gain", "own.layer"},
                     {"late", ""}}));
  std::vector<std::string> groups;
  const Schema<Top> top = top_schema();
  for (const auto& g : top.param_groups()) groups.push_back(g.path + ": " + g.meaning);
  EXPECT_EQ(groups, (std::vector<std::string>{"layer: the layer",
                                              "own.layer: a layer inside an own group"}));
  // Marking a schema shared changes no parse.
  const Top t = top_schema().parse(Json::parse(R"({"layer": {"gain": 2}})"), ConfigSource("f"));
  EXPECT_EQ(t.layer.gain, 2);
}

TEST(Schema, OwnKeysFirstKeepsDeclarationOrderWithinGroups) {
  std::vector<std::string> paths;
  for (const auto& p : own_keys_first(top_schema().params())) paths.push_back(p.path);
  EXPECT_EQ(paths, (std::vector<std::string>{"x", "own.inner.rate_hz", "own.inner.enabled", "late",
                                             "layer.inner.rate_hz", "layer.inner.enabled",
                                             "layer.gain", "own.layer.inner.rate_hz",
                                             "own.layer.inner.enabled", "own.layer.gain"}));
}

TEST(ConfigSource, OverriddenKeysAreNamedInMessages) {
  const ConfigSource src("f.json", {{"inner.rate_hz", "--set inner.rate_hz"}});
  EXPECT_EQ(src.origin("inner.rate_hz"), "f.json (--set inner.rate_hz)");
  EXPECT_EQ(src.origin("inner"), "f.json (--set inner.rate_hz)");
  EXPECT_EQ(src.origin("count"), "f.json");
}

TEST(NearestKey, OnlySuggestsPlausibleNames) {
  EXPECT_EQ(nearest_key("lsp", {"lps", "end_time_s"}), "lps");
  EXPECT_EQ(nearest_key("zzzzzzzz", {"lps", "end_time_s"}), "");
}

}  // namespace
}  // namespace gremlins::sim
