#include "des/simulator.hpp"

#include <bit>
#include <string>
#include <vector>

namespace gremlins::des {

Simulator::Simulator()
    : reservation_(sizeof(Slot) << detail::kSlotBits, sizeof(Slot) << kMinSlotBits) {}

Simulator::Simulator(std::uint64_t sequence_space) : Simulator() {
  sequence_space_ = sequence_space;
  if (sequence_space < 2 || sequence_space > detail::kSequenceMask + 1) {
    throw std::invalid_argument("sequence space must be in [2, 2^30]");
  }
}

void Simulator::renew_grant() {
  budget_->release(grant_, stats_.executed - grant_start_);
  grant_ = 0;
  grant_start_ = stats_.executed;
  grant_ = budget_->acquire();
  grant_end_ = grant_ == RunBudget::kUnlimited ? RunBudget::kUnlimited : stats_.executed + grant_;
}

Simulator::~Simulator() {
  budget_->release(grant_, stats_.executed - grant_start_);
  for (std::uint32_t i = 0; i < constructed_; ++i) {
    slot(i).handler.reset();
    slot(i).~Slot();
  }
}

std::uint32_t Simulator::fresh_slot() {
  const std::size_t capacity = reservation_.size() / sizeof(Slot);
  if (constructed_ == capacity) {
    throw SchedulingError("more than " + std::to_string(capacity) + " events pending at once");
  }
  const std::uint32_t i = constructed_++;
  ::new (static_cast<void*>(&slot(i))) Slot();
  return i;
}

ParkId Simulator::make_park() {
  if (parks_.size() >= kParkedBit - 1) throw SchedulingError("too many parks");
  parks_.emplace_back();
  return ParkId{static_cast<std::uint32_t>(parks_.size() - 1)};
}

void Simulator::park_entry(std::uint32_t park, const detail::QueueEntry& e) {
  Park& k = parks_[park];
  Slot& s = slot(e.slot());
  if (k.front_slot != kNoSlot && detail::earlier(k.front, e)) {
    // After the park's front: beside the queue. Entries of cancelled events are dropped
    // once they outnumber the pending ones.
    if (k.beside.size() > 2 * k.live + 64) {
      std::erase_if(k.beside, [this](const Parked& b) {
        return slot(b.entry.slot()).generation != b.generation;
      });
    }
    k.beside.push_back({e, s.generation});
    ++k.live;
    ++parked_;
    s.next_free = park | kParkedBit;
    return;
  }
  queue_.push(e);
  make_front(park, s, e);
}

void Simulator::make_front(std::uint32_t park, Slot& s, const detail::QueueEntry& e) {
  Park& k = parks_[park];
  s.next_free = park;
  k.front = e;
  k.front_slot = e.slot();
  k.front_generation = s.generation;
}

void Simulator::left_park(std::uint32_t tag, std::uint32_t index, std::uint32_t generation) {
  Park& k = parks_[tag];
  if (k.front_slot != index || k.front_generation != generation) return;
  k.front_slot = kNoSlot;
  if (k.live > 0 && !k.dirty) {
    k.dirty = true;
    dirty_parks_.push_back(tag);
  }
}

void Simulator::settle_parks() {
  for (const std::uint32_t p : dirty_parks_) {
    Park& k = parks_[p];
    k.dirty = false;
    // Drop the entries of cancelled events and find the earliest pending one.
    std::size_t kept = 0, best = 0;
    for (const Parked& b : k.beside) {
      if (slot(b.entry.slot()).generation != b.generation) continue;
      if (kept == 0 || detail::earlier(b.entry, k.beside[best].entry)) best = kept;
      k.beside[kept++] = b;
    }
    k.beside.resize(kept);
    if (kept == 0) continue;
    const detail::QueueEntry e = k.beside[best].entry;
    if (k.front_slot != kNoSlot && detail::earlier(k.front, e)) continue;
    // It may run next: into the queue (first, so that a bad_alloc there leaves it beside
    // the queue), as the park's front.
    queue_.push(e);
    k.beside[best] = k.beside.back();
    k.beside.pop_back();
    --k.live;
    --parked_;
    make_front(p, slot(e.slot()), e);
  }
  dirty_parks_.clear();
}

std::uint64_t Simulator::renumber() {
  for (std::uint32_t p = 0; p < parks_.size(); ++p) {
    Park& k = parks_[p];
    // Each entry leaves the list only once it is in the queue (a bad_alloc leaves every
    // event in exactly one place).
    while (!k.beside.empty()) {
      const Parked b = k.beside.back();
      Slot& s = slot(b.entry.slot());
      const bool live = s.generation == b.generation;
      if (live) queue_.push(b.entry);
      k.beside.pop_back();
      if (!live) continue;
      s.next_free = p;
      --k.live;
      --parked_;
    }
    k.front_slot = kNoSlot;  // every event of the park is in the queue now
    k.dirty = false;
  }
  dirty_parks_.clear();
  return queue_.renumber();
}

bool Simulator::cancel(EventId id) {
  if (!id.valid() || id.slot_ >= constructed_) return false;
  Slot& s = slot(id.slot_);
  if (s.generation != id.generation_ || s.handler.ops == nullptr) return false;
  if (s.next_free != kNoSlot) [[unlikely]] {
    if (s.next_free & kParkedBit) {  // beside the queue: nothing to remove from it
      --parks_[s.next_free & ~kParkedBit].live;
      --parked_;
      s.handler.reset();
      ++stats_.cancelled;
      release_slot(id.slot_, s);
      return true;
    }
    left_park(s.next_free, id.slot_, id.generation_);
  }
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

// The dropped slots are released in index order, not in queue order, so the free list
// hands them out at ascending addresses: the schedules after a compaction then write
// neighbouring cache lines instead of one random line each (scheduling into a queue of
// 262 144 pending events with cancellations: 34 instead of 150 ns a schedule).
void Simulator::compact() {
  std::vector<std::uint64_t> dropped((constructed_ + 63) / 64, 0);
  queue_.remove_if([this, &dropped](const detail::QueueEntry& e) {
    const std::uint32_t i = e.slot();
    if (slot(i).handler.ops != nullptr) return false;
    dropped[i / 64] |= std::uint64_t{1} << (i % 64);
    return true;
  });
  for (std::size_t w = dropped.size(); w-- > 0;) {
    for (std::uint64_t bits = dropped[w]; bits != 0;) {
      const int b = 63 - std::countl_zero(bits);
      bits &= ~(std::uint64_t{1} << b);
      const auto i = static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(b));
      release_slot(i, slot(i));
    }
  }
  tombstones_ = 0;
}

// Inlined into the three loops below.
inline bool Simulator::dispatch_top() {
  const detail::QueueEntry e = queue_.top();
  const std::uint32_t index = e.slot();
  Slot& s = slot(index);
  if (s.handler.ops == nullptr) {  // cancelled
    queue_.pop();
    --tombstones_;
    release_slot(index, s);
    return false;
  }
  if (stats_.executed == grant_end_) [[unlikely]]
    renew_grant();  // may throw BudgetExceeded: the event stays pending
  queue_.pop();
  if (s.next_free != kNoSlot) [[unlikely]]
    left_park(s.next_free, index, s.generation);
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
  for (;;) {
    settle();
    if (queue_.empty()) return false;
    if (dispatch_top()) return true;
  }
}

void Simulator::run() {
  stopped_ = false;
  for (;;) {
    settle();
    if (stopped_ || queue_.empty()) return;
    dispatch_top();
  }
}

void Simulator::run_until(Time t) {
  if (t < now_) throw_past(t);
  stopped_ = false;
  const std::int64_t end = t.count_ns();
  for (;;) {
    settle();
    if (stopped_ || queue_.empty() || queue_.top().time() > end) break;
    dispatch_top();
  }
  if (!stopped_) now_ = t;
}

std::optional<Simulator::NextEvent> Simulator::next_event() {
  for (;;) {
    settle();
    if (queue_.empty()) return std::nullopt;
    const detail::QueueEntry e = queue_.top();
    Slot& s = slot(e.slot());
    if (s.handler.ops != nullptr) return NextEvent{Time::ns(e.time()), e.level()};
    queue_.pop();  // cancelled: dropped as dispatch_top() would
    --tombstones_;
    release_slot(e.slot(), s);
  }
}

std::optional<Simulator::NextEvent> Simulator::step_through(Time t, std::uint8_t level) {
  const std::int64_t end = t.count_ns();
  for (;;) {
    settle();
    if (queue_.empty()) return std::nullopt;
    const detail::QueueEntry e = queue_.top();
    if ((e.time() > end || (e.time() == end && e.level() > level)) &&
        slot(e.slot()).handler.ops != nullptr)
      return std::nullopt;
    if (dispatch_top()) return NextEvent{Time::ns(e.time()), e.level()};
    // A cancelled entry was dropped: look again.
  }
}

void Simulator::advance_clock(Time t) {
  if (t < now_) throw_past(t);
  if (const auto next = next_event(); next && next->time < t) {
    throw SchedulingError("advance_clock to " + std::to_string(t.count_ns()) +
                          " ns: an event is pending at " + std::to_string(next->time.count_ns()) +
                          " ns");
  }
  now_ = t;
}

void Simulator::throw_bad_park() {
  throw SchedulingError("schedule_parked: not a park of this Simulator");
}

void Simulator::throw_past(Time t) const {
  throw SchedulingError("cannot schedule at " + std::to_string(t.count_ns()) + " ns: before now (" +
                        std::to_string(now_.count_ns()) + " ns)");
}

}  // namespace gremlins::des
