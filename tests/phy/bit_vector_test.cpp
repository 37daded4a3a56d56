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

TEST(BitVector, AppendEqualsPushingEachBit) {
  // Word-level appends of every width at every offset, after a reserve or not, against
  // one push_back per bit: same words (bits past size() stay zero) and the same size.
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    BitVector fast, slow;
    if (trial % 2) fast.reserve(rng() % 400);
    for (int k = 0; k < 12; ++k) {
      const unsigned n = static_cast<unsigned>(rng() % 65);
      const std::uint64_t v = rng();
      fast.append(v, n);
      for (unsigned i = 0; i < n; ++i) slow.push_back((v >> i) & 1u);
      ASSERT_EQ(fast.size(), slow.size()) << trial << " " << k;
      ASSERT_EQ(fast.words(), slow.words()) << trial << " " << k << " n " << n;
    }
  }
}

}  // namespace
}  // namespace gremlins::phy
