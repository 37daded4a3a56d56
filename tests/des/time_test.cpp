#include "des/time.hpp"

#include <gtest/gtest.h>

namespace gremlins::des {
using namespace literals;

TEST(Time, ConstructorsAgreeOnUnits) {
  EXPECT_EQ(Time::s(2), Time::ms(2000));
  EXPECT_EQ(Time::ms(3), Time::us(3000));
  EXPECT_EQ(Time::us(5), Time::ns(5000));
  EXPECT_EQ(1_s + 1_ms, Time::ns(1'001'000'000));
}

TEST(Time, FromSecondsRoundsToNearestNanosecond) {
  EXPECT_EQ(Time::from_seconds(1.0 / 2400).count_ns(), 416'667);
  EXPECT_EQ(Time::from_seconds(-1.5e-9).count_ns(), -2);
  EXPECT_THROW(Time::from_seconds(1e12), std::out_of_range);
  EXPECT_THROW(Time::from_seconds(std::nan("")), std::out_of_range);
}

TEST(Time, RoundUpToQuantum) {
  EXPECT_EQ(round_up(Time::ns(0), 1_ms), Time::ns(0));
  EXPECT_EQ(round_up(Time::ns(1), 1_ms), 1_ms);
  EXPECT_EQ(round_up(1_ms, 1_ms), 1_ms);
  EXPECT_EQ(round_up(Time::ns(1'000'001), 1_ms), 2_ms);
}

TEST(Time, ArithmeticAndOrdering) {
  EXPECT_LT(1_ms, 2_ms);
  EXPECT_EQ((10_ms) / (3_ms), 3);
  EXPECT_EQ((10_ms) % (3_ms), 1_ms);
  EXPECT_EQ((3_ms) * 4, 12_ms);
  EXPECT_DOUBLE_EQ((250_ms).to_seconds(), 0.25);
}

}  // namespace gremlins::des
