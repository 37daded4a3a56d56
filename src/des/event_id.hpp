#pragma once
// Handle to a scheduled event. It names a kernel slot and the generation of that slot at
// scheduling time; once the event has run or been cancelled the slot's generation moves
// on, so an old handle can never cancel or observe an event that reuses the slot.
// (The generation is 32 bits: a handle goes stale-but-valid only after 2^32 reuses of one
// slot, far beyond any run we make.)

#include <cstdint>

namespace gremlins::des {

class EventId {
 public:
  constexpr EventId() = default;
  constexpr bool valid() const { return slot_ != kNone; }
  constexpr bool operator==(const EventId&) const = default;

 private:
  friend class Simulator;
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  constexpr EventId(std::uint32_t slot, std::uint32_t generation)
      : slot_(slot), generation_(generation) {}
  std::uint32_t slot_ = kNone;
  std::uint32_t generation_ = 0;
};

}  // namespace gremlins::des
