#include "behavior/key_set.hpp"

#include <gtest/gtest.h>

#include <random>
#include <unordered_set>

namespace gremlins::behavior {
namespace {

// Both sets answer every insert as std::unordered_set does, through growth and clears,
// on keys shaped like the controller's reset keys (peer << 32 | set << 16 | instance).
TEST(KeySet, AnswersEveryInsertAsTheStandardSetDoes) {
  std::mt19937_64 rng(5);
  for (int round = 0; round < 20; ++round) {
    KeySet a;
    PeerKeySet b;
    std::unordered_set<std::uint64_t> ref;
    const std::uint32_t peers = 1 + static_cast<std::uint32_t>(rng() % 300);
    for (int i = 0; i < 5000; ++i) {
      if (rng() % 997 == 0) {
        a.clear();
        b.clear();
        ref.clear();
      }
      const auto peer = static_cast<std::uint32_t>(rng() % peers);
      const std::uint64_t k = (std::uint64_t{peer} << 32) | ((rng() % 9) << 16) | (rng() % 3);
      const bool fresh = ref.insert(k).second;
      ASSERT_EQ(a.insert(k), fresh) << round << " " << i;
      ASSERT_EQ(b.insert(peer, k), fresh) << round << " " << i;
      ASSERT_TRUE(a.contains(k));
    }
    EXPECT_EQ(a.size(), ref.size());
  }
}

TEST(KeySet, ClearForgetsEveryKey) {
  PeerKeySet b;
  EXPECT_TRUE(b.insert(7, (7ull << 32) | 1));
  EXPECT_FALSE(b.insert(7, (7ull << 32) | 1));
  b.clear();
  EXPECT_TRUE(b.insert(7, (7ull << 32) | 1));
  KeySet a;
  EXPECT_FALSE(a.contains(0));
  EXPECT_TRUE(a.insert(0));
  EXPECT_TRUE(a.contains(0));
  a.clear();
  EXPECT_FALSE(a.contains(0));
}

}  // namespace
}  // namespace gremlins::behavior
