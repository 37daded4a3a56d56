#pragma once
// Noise primitives of the receiver model.
//
// Bit errors and no-carrier noise are drawn from a counter-based generator: the n-th
// draw of a receiver for a given line piece is a hash of (receiver stream key, piece
// serial, n). Draws therefore depend only on what they are for, never on how far a
// receiver has decoded: a decode that is interrupted and redone (see transceiver.hpp)
// sees the same numbers. The receiver's key comes from des::RandomStreams, stream
// "phy/noise/rx/<id>", so adding a receiver never changes another's numbers.

#include <cmath>
#include <cstdint>

#include "des/random_streams.hpp"

namespace gremlins::phy {

// Gaussian tail probability Q(x) = P(N(0,1) > x).
inline double q_function(double x) {
  return 0.5 * std::erfc(x / std::sqrt(2.0));
}

namespace detail {
inline std::uint64_t draw(std::uint64_t key, std::uint64_t counter) {
  return des::detail::splitmix64(key ^ (counter * 0xD1B54A32D192ED03ull));
}
// Uniform in (0, 1].
inline double unit_open0(std::uint64_t r) {
  return (static_cast<double>(r >> 11) + 1.0) * (1.0 / 9007199254740992.0);
}
inline std::uint64_t piece_key(std::uint64_t rx_key, std::uint64_t serial) {
  return des::detail::splitmix64(rx_key + serial * 0x9E3779B97F4A7C15ull);
}
}  // namespace detail

}  // namespace gremlins::phy
