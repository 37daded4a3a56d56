#pragma once
// Tie-break order of PHY events that share a timestamp (des::Priority, lower first):
//   1. delivery       a packet whose last stop-bit sample falls at t is handed up before
//                     anything else at t changes the line;
//   2. carrier_stop   transmissions ending at t end before
//   3. carrier_start  transmissions starting at t start (so back-to-back frames from one
//                     radio never overlap), and both before
//   4. radio          receiver-ready / turnaround / checkpoint events: a receiver that
//                     becomes ready at t already sees a carrier that starts at t.
// All sit just below des::priority::normal, so at an equal time the PHY settles before
// upper layers' normal events run.

#include "des/priority.hpp"

namespace gremlins::phy::priority {
inline constexpr des::Priority delivery{0x70};
inline constexpr des::Priority carrier_stop{0x71};
inline constexpr des::Priority carrier_start{0x72};
inline constexpr des::Priority radio{0x73};
}  // namespace gremlins::phy::priority
