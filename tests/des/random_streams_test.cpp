#include "des/random_streams.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace gremlins::des {
namespace {

std::vector<std::uint64_t> draws(Engine e, int n) {
  std::vector<std::uint64_t> out;
  for (int i = 0; i < n; ++i) out.push_back(e());
  return out;
}

// Stability of a known value. Result files record (seed, run) and rely on common random
// numbers: the same stream name must give the same numbers in every version of the
// program, or comparisons against older result files silently stop being paired (no
// error, just different numbers). Any change to the derivation (FNV-1a of the name, the
// SplitMix64 mixing, the seed_seq expansion, the engine) shows up here. The values were
// computed once with this implementation and cross-checked against an independent
// Python re-implementation of std::seed_seq and std::mt19937_64 from the standard's
// definitions. Raw engine output is pinned, not a distribution's, because only the
// engine and seed_seq are fully specified by the standard. Do not "fix" these numbers
// to make the test pass: a changed derivation needs a new result-file format version.
TEST(RandomStreams, FirstDrawOfAKnownStreamIsPinned) {
  const RandomStreams streams(1, 0);
  EXPECT_EQ(streams.key("phold"), 0x5B1A3A3564983D17ull);
  Engine e = streams.stream("phold");
  EXPECT_EQ(e(), 0xBD1BC19C6B371902ull);
  EXPECT_EQ(e(), 0x8CBF9EB2A0ABE7DBull);
}

TEST(RandomStreams, NameHashIsStandardFnv1a64) {
  // Published FNV-1a 64-bit test vectors.
  EXPECT_EQ(detail::fnv1a64(""), 0xCBF29CE484222325ull);
  EXPECT_EQ(detail::fnv1a64("a"), 0xAF63DC4C8601EC8Cull);
  EXPECT_EQ(detail::fnv1a64("foobar"), 0x85944171F73967E8ull);
}

TEST(RandomStreams, RemembersSeedAndRun) {
  const RandomStreams streams(123, 7);
  EXPECT_EQ(streams.seed(), 123u);
  EXPECT_EQ(streams.run(), 7u);
}

TEST(RandomStreams, SameSeedRunAndNameGiveTheSameDraws) {
  const RandomStreams a(42, 3);
  const RandomStreams b(42, 3);
  EXPECT_EQ(a.key("robot/7/mac"), b.key("robot/7/mac"));
  EXPECT_EQ(draws(a.stream("robot/7/mac"), 1000), draws(b.stream("robot/7/mac"), 1000));
}

TEST(RandomStreams, CallingStreamAgainRestartsIt) {
  const RandomStreams streams(5, 0);
  Engine first = streams.stream("uart");
  std::vector<std::uint64_t> head;
  for (int i = 0; i < 10; ++i) head.push_back(first());
  // `first` has moved on; a fresh engine for the same name starts over.
  EXPECT_EQ(draws(streams.stream("uart"), 10), head);
  EXPECT_NE(first(), head[0]);
}

TEST(RandomStreams, DifferentNamesGiveDifferentStreams) {
  const RandomStreams streams(1, 0);
  EXPECT_NE(draws(streams.stream("a"), 4), draws(streams.stream("b"), 4));
  EXPECT_NE(draws(streams.stream("robot/1/mac"), 4), draws(streams.stream("robot/10/mac"), 4));
  EXPECT_NE(draws(streams.stream(""), 4), draws(streams.stream("phold"), 4));
  // Many similar names: all keys and all first draws distinct.
  std::set<std::uint64_t> keys;
  std::set<std::uint64_t> first_draws;
  constexpr int n = 2'000;
  for (int i = 0; i < n; ++i) {
    const std::string name = "robot/" + std::to_string(i) + "/mac";
    keys.insert(streams.key(name));
    first_draws.insert(streams.stream(name)());
  }
  EXPECT_EQ(keys.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(first_draws.size(), static_cast<std::size_t>(n));
}

TEST(RandomStreams, DifferentRunsAndSeedsGiveDifferentStreams) {
  std::set<std::uint64_t> keys;
  std::set<std::vector<std::uint64_t>> heads;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    for (std::uint64_t run = 0; run < 20; ++run) {
      const RandomStreams streams(seed, run);
      keys.insert(streams.key("phold"));
      heads.insert(draws(streams.stream("phold"), 2));
    }
  }
  EXPECT_EQ(keys.size(), 400u);
  EXPECT_EQ(heads.size(), 400u);
  // Seed and run are not interchangeable.
  EXPECT_NE(RandomStreams(1, 2).key("x"), RandomStreams(2, 1).key("x"));
  EXPECT_NE(RandomStreams(0, 1).key("x"), RandomStreams(1, 0).key("x"));
}

TEST(RandomStreams, OtherStreamsDoNotChangeAStream) {
  const std::vector<std::uint64_t> alone = draws(RandomStreams(9, 2).stream("channel"), 100);

  const RandomStreams streams(9, 2);
  Engine noise1 = streams.stream("robot/0/mac");
  for (int i = 0; i < 10'000; ++i) noise1();
  Engine channel = streams.stream("channel");
  Engine noise2 = streams.stream("robot/1/mac");
  std::vector<std::uint64_t> interleaved;
  for (int i = 0; i < 100; ++i) {
    interleaved.push_back(channel());
    noise1();
    noise2();
    (void)streams.stream("robot/" + std::to_string(i) + "/phy")();
  }
  EXPECT_EQ(interleaved, alone);
}

TEST(RandomStreams, UniformDrawsLookUniformAndUncorrelated) {
  const RandomStreams streams(2024, 0);
  Engine a = streams.stream("left");
  Engine b = streams.stream("right");
  Engine c = RandomStreams(2024, 1).stream("left");  // same name, next replication
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr int n = 100'000;
  double sa = 0, sb = 0, sc = 0, saa = 0, sbb = 0, scc = 0, sab = 0, sac = 0;
  int low_quarter = 0;
  for (int i = 0; i < n; ++i) {
    const double x = u(a);
    const double y = u(b);
    const double z = u(c);
    sa += x, sb += y, sc += z;
    saa += x * x, sbb += y * y, scc += z * z;
    sab += x * y, sac += x * z;
    if (x < 0.25) ++low_quarter;
  }
  const double ma = sa / n, mb = sb / n, mc = sc / n;
  EXPECT_NEAR(ma, 0.5, 0.01);
  EXPECT_NEAR(mb, 0.5, 0.01);
  EXPECT_NEAR(mc, 0.5, 0.01);
  const double va = saa / n - ma * ma, vb = sbb / n - mb * mb, vc = scc / n - mc * mc;
  EXPECT_NEAR(va, 1.0 / 12, 0.005);
  EXPECT_NEAR(vb, 1.0 / 12, 0.005);
  // Correlation of independent streams has a standard deviation of ~1/sqrt(n) = 0.003.
  const double r_ab = (sab / n - ma * mb) / std::sqrt(va * vb);
  const double r_ac = (sac / n - ma * mc) / std::sqrt(va * vc);
  EXPECT_LT(std::abs(r_ab), 0.02);
  EXPECT_LT(std::abs(r_ac), 0.02);
  EXPECT_NEAR(static_cast<double>(low_quarter) / n, 0.25, 0.01);
}

}  // namespace
}  // namespace gremlins::des
