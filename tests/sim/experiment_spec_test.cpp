#include "sim/experiment_spec.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace gremlins::sim {
namespace {

using ::testing::HasSubstr;

std::string error_of(std::string_view text, std::vector<Override> o = {}) {
  try {
    parse_experiment(text, "dir/exp.json", o);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ExperimentSpec, SplitsReservedKeysFromParameters) {
  const auto spec = parse_experiment(
      R"({"kind": "phold", "seed": 7, "run": 3, "description": "d", "lps": 10})", "dir/exp.json");
  EXPECT_EQ(spec.kind, "phold");
  EXPECT_EQ(spec.name, "exp");
  EXPECT_EQ(spec.seed, 7u);
  EXPECT_EQ(spec.run, 3u);
  EXPECT_EQ(spec.description, "d");
  EXPECT_EQ(spec.params, Json::parse(R"({"lps": 10})"));
}

TEST(ExperimentSpec, DefaultsSeedOneRunZero) {
  const auto spec = parse_experiment(R"({"kind": "phold", "experiment": "named"})", "x.json");
  EXPECT_EQ(spec.seed, 1u);
  EXPECT_EQ(spec.run, 0u);
  EXPECT_EQ(spec.name, "named");
}

TEST(ExperimentSpec, OverridesReachNestedAndReservedKeys) {
  const auto spec =
      parse_experiment(R"({"kind": "phold", "phy": {"bit_rate": 1}})", "x.json",
                       {parse_override("phy.bit_rate=2400"), parse_override("seed=9"),
                        parse_override("mac.name=abc"), parse_override("list=[1,2]")});
  EXPECT_EQ(spec.params["phy"]["bit_rate"], 2400);
  EXPECT_EQ(spec.params["mac"]["name"], "abc");
  EXPECT_EQ(spec.params["list"], Json::parse("[1,2]"));
  EXPECT_EQ(spec.seed, 9u);
  EXPECT_EQ(spec.source.origin("phy.bit_rate"), "x.json (--set phy.bit_rate)");
}

TEST(ExperimentSpec, OverrideValuesParseAsJsonElseString) {
  EXPECT_EQ(parse_override("a=1.5").value, 1.5);
  EXPECT_EQ(parse_override("a=true").value, true);
  EXPECT_EQ(parse_override("a=\"7\"").value, "7");
  EXPECT_EQ(parse_override("a=leader").value, "leader");
  EXPECT_EQ(parse_override("a=").value, "");
}

TEST(ExperimentSpec, MalformedOverrideIsAnError) {
  EXPECT_THROW(parse_override("novalue"), ConfigError);
  EXPECT_THROW(parse_override("=3"), ConfigError);
  EXPECT_THROW(parse_override("a..b=3"), ConfigError);
  EXPECT_THAT(error_of(R"({"kind": "phold", "lps": 3})", {parse_override("lps.x=1")}),
              HasSubstr("key 'lps' is not an object"));
}

TEST(ExperimentSpec, BadDocumentsNameFileAndKey) {
  EXPECT_THAT(error_of("{\"kind\": "), HasSubstr("dir/exp.json: malformed JSON"));
  EXPECT_THAT(error_of("[1]"), HasSubstr("dir/exp.json: expected a JSON object"));
  EXPECT_THAT(error_of("{}"), HasSubstr("dir/exp.json: key 'kind': expected a string"));
  EXPECT_THAT(error_of(R"({"kind": 3})"), HasSubstr("got 3"));
  EXPECT_THAT(error_of(R"({"kind": "phold", "seed": -1})"),
              HasSubstr("key 'seed': expected an unsigned integer, got -1"));
  EXPECT_THAT(error_of(R"({"kind": "phold", "run": 1.5})"), HasSubstr("key 'run'"));
}

TEST(ExperimentSpec, KeyGivenTwiceInOneObjectIsAnErrorNamingFileKeyAndLine) {
  // JSON leaves duplicate keys open and the library keeps the last one: a second "lps"
  // further down a file would silently replace the first.
  EXPECT_EQ(error_of("{\"kind\": \"phold\",\n  \"lps\": 10,\n  \"lps\": 20}"),
            "dir/exp.json: duplicate key 'lps' at line 3, column 3 (first at line 2, column 3)");
  // Nested objects, also inside arrays (a gait table's states), give the key path.
  EXPECT_THAT(error_of(R"({"kind": "climb", "gait": {"states": [{"lifts": [1]}, )"
                       R"({"lifts": [0], "next": [], "lifts": [1]}]}})"),
              HasSubstr("dir/exp.json: duplicate key 'gait.states[1].lifts' at line 1, column 82 "
                        "(first at line 1, column 56)"));
  // Escapes are decoded before keys are compared.
  EXPECT_THAT(error_of(R"({"kind": "phold", "lps": 1, "l\u0070s": 2})"),
              HasSubstr("duplicate key 'lps' at line 1, column 29 (first at line 1, column 19)"));
  // The same key in different objects is no duplicate.
  EXPECT_EQ(
      error_of(R"({"kind": "phold", "a": {"x": 1}, "b": {"x": 2}, "c": [{"x": 1}, {"x": 2}]})"),
      "");
}

TEST(ExperimentSpec, UnreadableFileIsAnError) {
  try {
    load_experiment("/nonexistent/exp.json");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/exp.json: cannot read file"));
  }
}

std::string override_error(std::string_view text) {
  try {
    parse_override(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ExperimentSpec, SetValueThatIsNotUtf8IsRejectedNamingTheKey) {
  // Once stored, such a string makes every later message or result throw a raw JSON
  // library error (json.exception.type_error.316) instead of ours.
  EXPECT_EQ(override_error("layout=\xff"),
            "--set layout: expected UTF-8 text, got \"\xEF\xBF\xBD\"");
  EXPECT_THAT(override_error("a.b=ok\xC3"), HasSubstr("--set a.b: expected UTF-8 text"));
  EXPECT_THAT(override_error("a\xff=1"), HasSubstr("expected UTF-8 text"));
  // Overlong forms and surrogates are not UTF-8 either.
  EXPECT_THAT(override_error("a=\xC0\xAF"), HasSubstr("expected UTF-8 text"));
  EXPECT_THAT(override_error("a=\xED\xA0\x80"), HasSubstr("expected UTF-8 text"));
  EXPECT_THAT(override_error("a=\xF4\x90\x80\x80"), HasSubstr("expected UTF-8 text"));
  // A quoted JSON string with such bytes is no JSON, so it is checked as a plain one.
  EXPECT_THAT(override_error("a=\"\xff\""), HasSubstr("expected UTF-8 text"));
}

TEST(ExperimentSpec, SetValueGivingAKeyTwiceIsAnErrorNotAPlainString) {
  EXPECT_EQ(override_error(R"(alliance={"tau_s": 1, "tau_s": 2})"),
            "--set alliance: duplicate key 'alliance.tau_s' at line 1, column 14 (first at line "
            "1, column 2)");
  EXPECT_EQ(parse_override(R"(a={"x": {"y": 1}, "y": 2})").value,
            Json::parse(R"({"x": {"y": 1}, "y": 2})"));
}

TEST(ExperimentSpec, SetValueInUtf8IsAccepted) {
  EXPECT_EQ(parse_override("name=caf\xC3\xA9").value, Json("caf\xC3\xA9"));
  EXPECT_EQ(parse_override("name=\xF0\x9F\xA4\x96").value, Json("\xF0\x9F\xA4\x96"));
  EXPECT_EQ(parse_override("name=\xE2\x82\xAC").value, Json("\xE2\x82\xAC"));
}

}  // namespace
}  // namespace gremlins::sim
