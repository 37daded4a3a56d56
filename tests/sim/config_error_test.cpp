#include "sim/config_error.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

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

}  // namespace
}  // namespace gremlins::sim
