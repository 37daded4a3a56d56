#include "des/simulator.hpp"

#include <string>

namespace gremlins::des {

Simulator::Simulator()
    : reservation_(sizeof(Slot) << detail::kSlotBits, sizeof(Slot) << kMinSlotBits),
      slots_(static_cast<Slot*>(reservation_.data())),
      slot_capacity_(static_cast<std::uint32_t>(reservation_.size() / sizeof(Slot))) {}

Simulator::Simulator(std::uint64_t sequence_space) : Simulator() {
  sequence_space_ = sequence_space;
  if (sequence_space < 2 || sequence_space > detail::kSequenceMask + 1) {
    throw std::invalid_argument("sequence space must be in [2, 2^30]");
  }
}

Simulator::~Simulator() {
  for (std::uint32_t i = 0; i < constructed_; ++i) {
    slot(i).handler.reset();
    slot(i).~Slot();
  }
}

std::uint32_t Simulator::fresh_slot() {
  if (constructed_ == slot_capacity_) {
    throw SchedulingError("more than " + std::to_string(slot_capacity_) +
                          " events pending at once");
  }
  const std::uint32_t i = constructed_++;
  ::new (static_cast<void*>(&slot(i))) Slot();
  return i;
}

bool Simulator::cancel(EventId id) {
  if (!id.valid() || id.slot_ >= constructed_) return false;
  Slot& s = slot(id.slot_);
  if (s.generation != id.generation_ || s.handler.ops == nullptr) return false;
  s.handler.reset();
  ++tombstones_;
  ++stats_.cancelled;
  if (tombstones_ > 4096 && tombstones_ * 2 > queue_.size()) compact();
  return true;
}

bool Simulator::is_pending(EventId id) const {
  if (!id.valid() || id.slot_ >= constructed_) return false;
  const Slot& s = slot(id.slot_);
  return s.generation == id.generation_ && s.handler.ops != nullptr;
}

void Simulator::compact() {
  queue_.remove_if([this](const detail::QueueEntry& e) {
    Slot& s = slot(e.slot());
    if (s.handler.ops != nullptr) return false;
    release_slot(e.slot(), s);
    return true;
  });
  tombstones_ = 0;
}

// Inlined into the three loops below.
inline bool Simulator::dispatch_top() {
  const detail::QueueEntry e = queue_.top();
  const std::uint32_t index = e.slot();
  Slot& s = slot(index);
  queue_.pop();
  if (s.handler.ops == nullptr) {  // cancelled
    --tombstones_;
    release_slot(index, s);
    return false;
  }
  // The slots of the events a few places ahead are usually cold: fetch one per event.
  if (const detail::QueueEntry* next = queue_.ahead(kPrefetchAhead)) {
    __builtin_prefetch(&slot(next->slot()));
  }
  now_ = Time::ns(e.time());
  ++s.generation;  // the running event's handle is stale from here on
  ++stats_.executed;
  try {
    s.handler.ops->invoke(s.handler.bytes);
  } catch (...) {
    s.handler.reset();
    s.next_free = free_head_;
    free_head_ = index;
    throw;
  }
  s.handler.reset();
  s.next_free = free_head_;
  free_head_ = index;
  return true;
}

bool Simulator::step() {
  while (!queue_.empty()) {
    if (dispatch_top()) return true;
  }
  return false;
}

void Simulator::run() {
  stopped_ = false;
  while (!stopped_ && !queue_.empty()) dispatch_top();
}

void Simulator::run_until(Time t) {
  if (t < now_) throw_past(t);
  stopped_ = false;
  const std::int64_t end = t.count_ns();
  while (!stopped_ && !queue_.empty() && queue_.top().time() <= end) dispatch_top();
  if (!stopped_) now_ = t;
}

void Simulator::throw_past(Time t) const {
  throw SchedulingError("cannot schedule at " + std::to_string(t.count_ns()) + " ns: before now (" +
                        std::to_string(now_.count_ns()) + " ns)");
}

}  // namespace gremlins::des
