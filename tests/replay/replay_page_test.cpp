#include "replay/replay_page.hpp"

#include <gtest/gtest.h>

#include <string>

namespace gremlins::replay {
namespace {

TEST(ReplayPage, InlinesTheDataAndNeverEndsTheScriptEarly) {
  const std::string page = replay_html(R"({"header":{"kind":"</script><b>"}})");
  EXPECT_NE(page.find(R"({"header":{"kind":"<\/script><b>"}})"), std::string::npos);
  EXPECT_EQ(page.find("/*GREMLINS_DATA*/"), std::string::npos);
  EXPECT_EQ(page.find("</script><b>"), std::string::npos);
}

TEST(ReplayPage, IsSelfContained) {
  const std::string page = replay_html("{}");
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("src="), std::string::npos);
  EXPECT_NE(page.find("window.gremlinsReplay"), std::string::npos);
}

}  // namespace
}  // namespace gremlins::replay
