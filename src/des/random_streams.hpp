#pragma once
// Named, independent random streams for common random numbers.
//
// A stream is identified by (seed, run index, name). Its engine state is derived from
// those three alone, never from how many other streams exist or what they drew, so adding
// a robot ("robot/7/mac") or a new component leaves every other stream's numbers
// unchanged, and replication r of every grid point of a sweep sees the same numbers in
// the streams the grid points share.
//
// Derivation: the name is hashed with 64-bit FNV-1a; seed, run and name hash are mixed
// through SplitMix64 finalisers into a 64-bit key, which is expanded by std::seed_seq
// (fully specified by the standard, so identical on every platform) into the whole
// std::mt19937_64 state.

#include <cstdint>
#include <random>
#include <string_view>

namespace gremlins::des {

using Engine = std::mt19937_64;

namespace detail {
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
constexpr std::uint64_t fnv1a64(std::string_view s) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ull;
  }
  return h;
}
}  // namespace detail

class RandomStreams {
 public:
  RandomStreams(std::uint64_t seed, std::uint64_t run) : seed_(seed), run_(run) {}

  std::uint64_t seed() const { return seed_; }
  std::uint64_t run() const { return run_; }

  // The 64-bit key of a stream; equal keys mean equal streams.
  std::uint64_t key(std::string_view name) const {
    using detail::splitmix64;
    return splitmix64(splitmix64(splitmix64(seed_) ^ run_) ^ detail::fnv1a64(name));
  }

  // A fresh engine at the start of the named stream. Call once per component and keep
  // the engine: calling again restarts the stream.
  Engine stream(std::string_view name) const {
    const std::uint64_t k = key(name);
    const std::uint64_t k2 = detail::splitmix64(k);
    std::seed_seq seq{static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(k >> 32),
                      static_cast<std::uint32_t>(k2), static_cast<std::uint32_t>(k2 >> 32)};
    return Engine(seq);
  }

 private:
  std::uint64_t seed_;
  std::uint64_t run_;
};

}  // namespace gremlins::des
