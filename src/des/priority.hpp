#pragma once
// Tie-break rank of events that share a timestamp: lower levels run first; events with
// equal time and level run in the order they were scheduled (FIFO). Models name their
// own levels (e.g. "a UART byte ending on a slot edge is decoded before the slot timer
// fires") instead of relying on insertion order across layers. 256 levels: the level
// shares a 64-bit queue word with the insertion sequence and the slot (event_queue.hpp).

#include <cstdint>

namespace gremlins::des {

struct Priority {
  std::uint8_t level = 0x80;
  constexpr auto operator<=>(const Priority&) const = default;
};

namespace priority {
inline constexpr Priority first{0x00};
inline constexpr Priority normal{0x80};
inline constexpr Priority last{0xFF};
}  // namespace priority

}  // namespace gremlins::des
