#include "robot/distribution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace gremlins::robot {
namespace {

TEST(Distribution, ValidateNamesWhatIsWrong) {
  EXPECT_EQ(Distribution::fixed(2).validate(), "");
  EXPECT_EQ(Distribution::uniform(1, 2).validate(), "");
  EXPECT_EQ(Distribution::normal(1, 0.1, 0.8, 1.2).validate(), "");
  // lo > hi would reach std::clamp (undefined behaviour) in sample().
  EXPECT_EQ(Distribution::normal(1, 0.1, 1.2, 0.8).validate(), "hi >= lo");
  EXPECT_EQ(Distribution::uniform(2, 1).validate(), "hi >= lo");
  EXPECT_EQ(Distribution::normal(1, -1, 0, 2).validate(), "sd >= 0");
  EXPECT_NE(Distribution::fixed(std::nan("")).validate(), "");
  const Distribution unknown{"lognormal", 1, 1};
  EXPECT_NE(unknown.validate(), "");
}

TEST(Distribution, SamplesStayInTheSupport) {
  std::mt19937_64 rng(3);
  const auto d = Distribution::normal(1, 5, 0.9, 1.1);  // mostly rejected, then clamped
  for (int i = 0; i < 200; ++i) {
    const double x = d.sample(rng);
    EXPECT_GE(x, d.support_lo());
    EXPECT_LE(x, d.support_hi());
  }
  EXPECT_EQ(Distribution::uniform(0.2, 0.4).support_hi(), 0.4);
}

}  // namespace
}  // namespace gremlins::robot
