#include "phy/bit_vector.hpp"

#include <gtest/gtest.h>

#include <random>

namespace gremlins::phy {
namespace {

TEST(BitVector, NextFallingEdgeMatchesANaiveScanAcrossWords) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + rng() % 300;
    BitVector v;
    for (std::size_t i = 0; i < n; ++i) v.push_back(rng() % 3 != 0);
    v.words().push_back(0);
    const bool before = rng() & 1;
    for (std::size_t from = 0; from <= n; ++from) {
      std::size_t naive = n;
      for (std::size_t k = from; k < n; ++k) {
        const bool prev = k == 0 ? before : v.get(k - 1);
        if (prev && !v.get(k)) {
          naive = k;
          break;
        }
      }
      ASSERT_EQ(detail::next_falling_edge(v.words().data(), n, from, before), naive)
          << trial << " " << from;
    }
  }
}

TEST(BitVector, ExtractReadsAcrossWordBoundaries) {
  BitVector v;
  v.append(0xFFFFFFFFFFFFFFF0ull, 64);
  v.append(0x5, 4);
  EXPECT_EQ(v.extract(60, 8), 0x5Fu);
  EXPECT_EQ(v.extract(0, 8), 0xF0u);
}

}  // namespace
}  // namespace gremlins::phy
