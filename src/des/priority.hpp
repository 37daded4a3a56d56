#pragma once
// Tie-break rank of events that share a timestamp: lower levels run first; events with
// equal time and level run in the order they were scheduled (FIFO). Models name their
// own levels (e.g. "a UART byte ending on a slot edge is decoded before the slot timer
// fires") instead of relying on insertion order across layers.

#include <cstdint>

namespace gremlins::des {

struct Priority {
  std::uint16_t level = 0x8000;
  constexpr auto operator<=>(const Priority&) const = default;
};

namespace priority {
inline constexpr Priority first{0x0000};
inline constexpr Priority normal{0x8000};
inline constexpr Priority last{0xFFFF};
}  // namespace priority

}  // namespace gremlins::des
