#pragma once
// Tie-break order of MAC events (des::Priority, lower first). The MAC's slot timers run
// after every PHY event of the same instant (phy/priorities.hpp: 0x70-0x73): a packet
// whose arrival falls exactly on a slot edge is delivered, and counted in the slot that
// expected it, before that slot's timer closes the slot.

#include "des/priority.hpp"

namespace gremlins::mac::priority {
inline constexpr des::Priority slot{0x78};
}  // namespace gremlins::mac::priority
