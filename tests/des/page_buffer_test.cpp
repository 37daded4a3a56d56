#include "des/page_buffer.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <new>

namespace gremlins::des::detail {
namespace {

TEST(AddressReservation, ReservesTheRequestedSizeWhenItCan) {
  const AddressReservation r(std::size_t{64} << 20, std::size_t{1} << 20);
  EXPECT_EQ(r.size(), std::size_t{64} << 20);
  auto* p = static_cast<unsigned char*>(r.data());
  // Pages are committed on first touch: both ends are usable and read back as zero.
  EXPECT_EQ(p[0], 0);
  EXPECT_EQ(p[r.size() - 1], 0);
  p[0] = 1;
  p[r.size() - 1] = 2;
  EXPECT_EQ(p[0] + p[r.size() - 1], 3);
}

// 2^60 bytes exceeds any x86-64 or AArch64 user address space, so the reservation must
// fall back to a halved size, and say what it got.
TEST(AddressReservation, FallsBackToSmallerSizesWhenRefused) {
  const std::size_t huge = std::size_t{1} << 60;
  const AddressReservation r(huge, std::size_t{1} << 20);
  EXPECT_LT(r.size(), huge);
  EXPECT_GE(r.size(), std::size_t{1} << 20);
  EXPECT_EQ(r.size() & (r.size() - 1), 0u);  // a power of two: halvings of 2^60
  static_cast<unsigned char*>(r.data())[r.size() - 1] = 7;
}

TEST(AddressReservation, ThrowsWhenEvenTheMinimumIsRefused) {
  const std::size_t huge = std::size_t{1} << 60;
  EXPECT_THROW(AddressReservation(huge, huge / 2), std::bad_alloc);
}

}  // namespace
}  // namespace gremlins::des::detail
