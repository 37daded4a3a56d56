#include "des/simulator.hpp"

#include <string>

namespace gremlins::des {

Simulator::Simulator() = default;

Simulator::Simulator(std::uint64_t sequence_space) : sequence_space_(sequence_space) {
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
  if (constructed_ == chunks_.size() * kChunkSize) {
    if (constructed_ > detail::kSlotMask - kChunkSize) {
      throw SchedulingError("more than 2^26 events pending at once");
    }
    chunks_.emplace_back(std::size_t{kChunkSize} * sizeof(Slot));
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

bool Simulator::skip_tombstones() {
  while (!queue_.empty()) {
    const std::uint32_t i = queue_.top().slot();
    Slot& s = slot(i);
    if (s.handler.ops != nullptr) return true;
    queue_.pop();
    --tombstones_;
    release_slot(i, s);
  }
  return false;
}

void Simulator::execute_top() {
  const detail::QueueEntry e = queue_.top();
  queue_.pop();
  // The next events' slots are usually cold: fetch them while this handler runs.
  std::size_t n = 0;
  const detail::QueueEntry* next = queue_.head(n);
  for (std::size_t k = 0; k < n; ++k) __builtin_prefetch(&slot(next[k].slot()));
  const std::uint32_t index = e.slot();
  Slot& s = slot(index);
  now_ = Time::ns(e.time());
  ++s.generation;  // the running event's handle is stale from here on
  ++stats_.executed;
  // Slots live in fixed chunks, so `s` stays valid while the handler schedules more.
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
}

bool Simulator::step() {
  if (!skip_tombstones()) return false;
  execute_top();
  return true;
}

void Simulator::run() {
  stopped_ = false;
  while (!stopped_ && skip_tombstones()) execute_top();
}

void Simulator::run_until(Time t) {
  if (t < now_) throw_past(t);
  stopped_ = false;
  while (!stopped_ && skip_tombstones() && queue_.top().time() <= t.count_ns()) execute_top();
  if (!stopped_) now_ = t;
}

void Simulator::throw_past(Time t) const {
  throw SchedulingError("cannot schedule at " + std::to_string(t.count_ns()) + " ns: before now (" +
                        std::to_string(now_.count_ns()) + " ns)");
}

}  // namespace gremlins::des
