#include "sim/config_error.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <string_view>

namespace gremlins::sim {
namespace {

using ::testing::HasSubstr;

std::string message_of(const Json& got) {
  try {
    ConfigSource("exp.json").fail("a.b", "a number", &got);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigError, FailNamesFileKeyExpectationAndValue) {
  EXPECT_EQ(message_of(Json(-3)), "exp.json: key 'a.b': expected a number, got -3");
  EXPECT_EQ(message_of(Json::parse(R"([1, "x", {"k": 2}, [3]])")),
            R"(exp.json: key 'a.b': expected a number, got [1,"x",{...},[...]])");
}

TEST(ConfigError, NonUtf8StringIsQuotedWithReplacementCharacterInsteadOfThrowing) {
  const std::string msg = message_of(Json(std::string("\xff")));
  EXPECT_EQ(msg, "exp.json: key 'a.b': expected a number, got \"\xEF\xBF\xBD\"");
}

TEST(ConfigError, DeeplyNestedValueIsAbbreviatedNotDumpedRecursively) {
  // 100000 levels: dumping this recursively would exhaust the stack of a small thread.
  Json v = Json::array();
  for (int i = 0; i < 100000; ++i) v = Json::array({std::move(v)});
  EXPECT_EQ(message_of(v), "exp.json: key 'a.b': expected a number, got [[...]]");
}

TEST(ConfigError, LongValuesAreCutSoTheMessageStaysOneShortLine) {
  const std::string msg = message_of(Json(std::string(10000, 'x')));
  EXPECT_LT(msg.size(), 200u);
  EXPECT_THAT(msg, HasSubstr("xxx..."));
  Json big = Json::array();
  for (int i = 0; i < 10000; ++i) big.push_back(i);
  const std::string list = message_of(big);
  EXPECT_LT(list.size(), 300u);
  EXPECT_THAT(list, HasSubstr("(10000 in all)]"));
}

TEST(ConfigError, CutNeverSplitsAMultiByteCharacter) {
  std::string s;
  for (int i = 0; i < 100; ++i) s += "\xC3\xA9";  // é
  const std::string d = describe_value(Json(s));
  EXPECT_NO_THROW((void)Json(d).dump());
  EXPECT_THAT(d, HasSubstr("..."));
}

std::string parse_error(std::string_view text, const JsonOrigin& where = {"f.json"}) {
  try {
    (void)parse_json(text, where);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ParseJson, GivesWhatJsonParseGivesInTheSameOrder) {
  const std::string text = R"({"z": 1, "a": [1.5, -2, "x\u00e9", null, true, {"k": {}}],
    "m": {"b": [], "a": {"z": [[1], [2]]}}, "big": 18446744073709551615})";
  const Json j = parse_json(text, {"f.json"});
  EXPECT_EQ(j, Json::parse(text));
  EXPECT_EQ(j.dump(), Json::parse(text).dump());
  EXPECT_EQ(parse_json(" 3 ", {"f.json"}), Json(3));
  EXPECT_EQ(parse_json("[]", {"f.json"}), Json::array());
}

TEST(ParseJson, AKeyGivenTwiceNamesTheKeyPathAndBothPlaces) {
  EXPECT_EQ(parse_error(R"({"a": 1, "a": 2})"),
            "f.json: duplicate key 'a' at line 1, column 10 (first at line 1, column 2)");
  EXPECT_EQ(parse_error("{\n  \"m\": {\"b\": [],\n         \"b\": 1}}"),
            "f.json: duplicate key 'm.b' at line 3, column 10 (first at line 2, column 9)");
  // Array elements count the objects, arrays and scalars before them.
  EXPECT_THAT(parse_error(R"({"a": [[{"k": 1}], [3, {"k": 1}, {"k": 1, "k": 2}]]})"),
              HasSubstr("duplicate key 'a[1][2].k'"));
  EXPECT_THAT(parse_error(R"([{"k": 1, "k": 2}])"), HasSubstr("duplicate key '[0].k'"));
  // A key is compared within its own object only, also after a nested one closes.
  EXPECT_EQ(parse_error(R"({"a": {"x": 1}, "x": 2, "b": [{"x": 1}, {"x": 2}]})"), "");
  EXPECT_THAT(parse_error(R"({"a": {"x": 1}, "b": 2, "a": 3})"),
              HasSubstr("duplicate key 'a' at line 1, column 25 (first at line 1, column 2)"));
}

TEST(ParseJson, PlacesStartAtTheKeysOpeningQuoteWhateverItsEscapes) {
  EXPECT_THAT(parse_error(R"({"a\"b": 1, "a\"b": 2})"), HasSubstr("at line 1, column 13"));
  EXPECT_THAT(parse_error(R"({"x\\": 1, "x\\": 2})"), HasSubstr("at line 1, column 12"));
  EXPECT_THAT(parse_error(R"({"\u00e9": 1, "é": 2})"),
              HasSubstr("duplicate key 'é' at line 1, column 15 (first at line 1, column 2)"));
}

TEST(ParseJson, OriginGivesTheSourceTheKeyPathAndTheFirstLine) {
  EXPECT_EQ(parse_error(R"({"t": 1, "t": 2})", {"run.trace", "", 7}),
            "run.trace: duplicate key 't' at line 7, column 10 (first at line 7, column 2)");
  EXPECT_EQ(parse_error(R"({"x": {"y": 1, "y": 2}})", {"--set a.b", "a.b"}),
            "--set a.b: duplicate key 'a.b.x.y' at line 1, column 16 (first at line 1, column 8)");
}

TEST(ParseJson, MalformedTextIsAConfigErrorNamingTheSource) {
  EXPECT_THAT(parse_error(R"({"a": )"),
              HasSubstr("f.json: malformed JSON: [json.exception.parse_error"));
  EXPECT_THAT(parse_error(R"({"a": 1e999})"), HasSubstr("f.json: malformed JSON"));
}

TEST(ParseJson, IfValidGivesNothingForTextThatIsNoJsonButStillRefusesDuplicates) {
  EXPECT_EQ(parse_json_if_valid("leader", {"--set a", "a"}), std::nullopt);
  EXPECT_EQ(parse_json_if_valid(R"({"a": )", {"--set a", "a"}), std::nullopt);
  EXPECT_EQ(parse_json_if_valid("[1, 2]", {"--set a", "a"}), Json::parse("[1, 2]"));
  EXPECT_THROW((void)parse_json_if_valid(R"({"k": 1, "k": 2})", {"--set a", "a"}), ConfigError);
}

TEST(ParseJson, DeepNestingNeedsNoDeepStack) {
  const int depth = 100000;
  const std::string text = std::string(depth, '[') + std::string(depth, ']');
  // Walked without recursion (nlohmann's == and dump recurse, and overflow the stack at
  // this depth in the sanitizer build).
  const Json doc = parse_json(text, {"f.json"});
  int levels = 0;
  for (const Json* p = &doc; p->is_array(); p = &p->front()) {
    ++levels;
    if (p->empty()) break;
  }
  EXPECT_EQ(levels, depth);
  std::string objects;
  for (int i = 0; i < depth; ++i) objects += R"({"a": )";
  objects += R"({"b": 1, "b": 2})" + std::string(depth, '}');
  EXPECT_THAT(parse_error(objects), HasSubstr("duplicate key 'a.a.a."));
}

}  // namespace
}  // namespace gremlins::sim
