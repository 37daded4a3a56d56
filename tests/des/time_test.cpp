#include "des/time.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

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

// round_half_away is an inline std::llround: identical on halves (both signs), on values
// next to halves, on large integers and on random values of every magnitude.
TEST(Time, RoundHalfAwayMatchesLlround) {
  std::vector<double> xs = {0.0,
                            -0.0,
                            0.5,
                            -0.5,
                            1.5,
                            -1.5,
                            2.5,
                            -2.5,
                            0.49999999999999994,
                            -0.49999999999999994,
                            4503599627370495.5,
                            -4503599627370495.5,
                            4503599627370497.0,
                            9.2e18,
                            -9.2e18,
                            1e9 * 0.1,
                            123456789.5};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 200'000; ++i) {
    const double scale = std::ldexp(1.0, static_cast<int>(rng() % 63));
    xs.push_back(unit(rng) * scale);
    const double half = std::floor(unit(rng) * 1e6) + 0.5;
    xs.push_back(half);
    xs.push_back(std::nextafter(half, 0.0));
    xs.push_back(std::nextafter(half, 1e300));
  }
  for (const double x : xs) {
    ASSERT_EQ(round_half_away(x), std::llround(x)) << "x = " << x;
  }
  static_assert(round_half_away(2.5) == 3 && round_half_away(-2.5) == -3);
}

}  // namespace gremlins::des
