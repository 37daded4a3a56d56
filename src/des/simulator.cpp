#include "des/simulator.hpp"

#include <string>

namespace gremlins::des {

Simulator::Simulator() = default;

Simulator::~Simulator() {
  for (std::size_t c = 0; c < chunks_.size(); ++c) {
    for (std::uint32_t i = 0; i < kChunkSize; ++i) chunks_[c][i].handler.reset();
  }
}

void Simulator::grow() {
  const auto base = static_cast<std::uint32_t>(chunks_.size()) * kChunkSize;
  chunks_.emplace_back(std::make_unique<Slot[]>(kChunkSize));
  Slot* chunk = chunks_.back().get();
  for (std::uint32_t i = 0; i < kChunkSize; ++i) {
    chunk[i].next_free = i + 1 < kChunkSize ? base + i + 1 : free_head_;
  }
  free_head_ = base;
}

bool Simulator::cancel(EventId id) {
  if (!id.valid() || (id.slot_ >> kChunkBits) >= chunks_.size()) return false;
  Slot& s = slot(id.slot_);
  if (s.generation != id.generation_ || s.handler.ops == nullptr) return false;
  s.handler.reset();
  ++tombstones_;
  ++stats_.cancelled;
  if (tombstones_ > 4096 && tombstones_ * 2 > queue_.size()) compact();
  return true;
}

bool Simulator::is_pending(EventId id) const {
  if (!id.valid() || (id.slot_ >> kChunkBits) >= chunks_.size()) return false;
  const Slot& s = slot(id.slot_);
  return s.generation == id.generation_ && s.handler.ops != nullptr;
}

void Simulator::compact() {
  queue_.remove_if([this](const detail::QueueEntry& e) {
    Slot& s = slot(e.slot);
    if (s.handler.ops != nullptr) return false;
    release_slot(e.slot, s);
    return true;
  });
  tombstones_ = 0;
}

bool Simulator::skip_tombstones() {
  while (!queue_.empty()) {
    const std::uint32_t i = queue_.top().slot;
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
  // The next event's slot is usually cold; fetch it while this handler runs.
  if (!queue_.empty()) __builtin_prefetch(&slot(queue_.top().slot));
  Slot& s = slot(e.slot);
  now_ = Time::ns(e.time_ns);
  ++s.generation;  // the running event's handle is stale from here on
  ++stats_.executed;
  // Slots live in fixed chunks, so `s` stays valid while the handler schedules more.
  s.handler.ops->invoke(s.handler.bytes);
  s.handler.reset();
  s.next_free = free_head_;
  free_head_ = e.slot;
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
  while (!stopped_ && skip_tombstones() && queue_.top().time_ns <= t.count_ns()) execute_top();
  if (!stopped_) now_ = t;
}

void Simulator::throw_past(Time t) const {
  throw SchedulingError("cannot schedule at " + std::to_string(t.count_ns()) + " ns: before now (" +
                        std::to_string(now_.count_ns()) + " ns)");
}

}  // namespace gremlins::des
