#pragma once
// What a receiver hands upward: one whole packet as its deframer assembled it.
// `arrival` is the time of the EOM's stop-bit sample 10 (rounded up to the ns);
// `corrupt` is the receiver's own judgement (framing error inside the packet, bad escape,
// CRC mismatch; without CRC most corruption is undetectable, as on the real robots).

#include <cstdint>
#include <vector>

#include "des/time.hpp"

namespace gremlins::phy {

struct ReceivedPacket {
  int receiver = -1;
  std::uint8_t sender = 0;
  std::vector<std::uint8_t> data;
  des::Time arrival;
  bool corrupt = false;
};

}  // namespace gremlins::phy
