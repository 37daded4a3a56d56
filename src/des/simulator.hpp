#pragma once
// The discrete-event kernel: a clock, a pending-event set and nothing else. It knows no
// model; models hold a reference to the Simulator they were built with (there is no
// global instance, so replications can run side by side in threads, one kernel each).
//
// Contract
// - Events run in total order of (time, priority level, insertion sequence): equal times
//   are broken by Priority (lower level first), then FIFO.
// - schedule()/schedule_at() never allocate per event once the kernel has warmed up:
//   handlers are constructed in place in slots that are recycled through a free list.
//   Handlers are move-only `void()` callables of at most kHandlerCapacity bytes.
// - Scheduling at a time before now(), or an empty Handler, throws SchedulingError (time
//   never runs backwards).
// - cancel() is O(1): it destroys the handler at once and leaves a tombstone that the
//   queue drops when it reaches it (lazy deletion; the queue is compacted when more than
//   half of it is tombstones). A handle whose event has run or been cancelled is stale:
//   cancel() on it returns false and touches nothing, even if its slot has been reused.
// - While a handler runs, its own handle is already stale (cancelling yourself is a
//   no-op) and now() is the event's time.
// - run_until(t) runs every event with time <= t, then sets now() to t. stop() from a
//   handler makes run()/run_until() return after that handler, leaving now() at that
//   handler's time (later events are still pending).
// - A handler that throws: its captures are destroyed and its slot freed, then the
//   exception leaves run()/run_until()/step(); the kernel stays usable.
// - Event budget (des/run_budget.hpp): a kernel constructed while a RunBudget::Scope is
//   installed on its thread draws its events from that budget (tombstones are free); when
//   it is spent, run()/run_until()/step() throw BudgetExceeded before the next live
//   event, which stays pending. Otherwise the kernel's budget is unlimited.
// - Limits: 2^26 (67 million) events pending at once (SchedulingError beyond; fewer, down
//   to 2^20, if the process may not reserve 4 GiB of address space), 256
//   priority levels; no limit on the number of events over a run (the insertion
//   sequence is renumbered in place when its 30 bits run out, keeping FIFO exact).
// - An EventId means something only to the Simulator that issued it. Passing a Handler
//   (even an lvalue) to schedule() takes its callable over and leaves it empty.
// - Not thread-safe: one kernel per thread.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "des/event_id.hpp"
#include "des/event_queue.hpp"
#include "des/handler.hpp"
#include "des/page_buffer.hpp"
#include "des/priority.hpp"
#include "des/run_budget.hpp"
#include "des/time.hpp"

namespace gremlins::des {

class SchedulingError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

struct KernelStats {
  std::uint64_t executed = 0;
  std::uint64_t scheduled = 0;
  std::uint64_t cancelled = 0;
  std::size_t peak_pending = 0;  // largest queue size, cancelled entries not yet dropped included
};

class Simulator {
 public:
  Simulator();
  // For tests of sequence renumbering only: a sequence space of `sequence_space`
  // (<= 2^30) values instead of 2^30.
  explicit Simulator(std::uint64_t sequence_space);
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;
  ~Simulator();

  Time now() const { return now_; }

  template <class F>
  EventId schedule(Time delay, F&& f) {
    return schedule_at(after(delay), priority::normal, std::forward<F>(f));
  }
  template <class F>
  EventId schedule(Time delay, Priority p, F&& f) {
    return schedule_at(after(delay), p, std::forward<F>(f));
  }
  template <class F>
  EventId schedule_at(Time t, F&& f) {
    return schedule_at(t, priority::normal, std::forward<F>(f));
  }
  template <class F>
  EventId schedule_at(Time t, Priority p, F&& f) {
    if (t < now_) throw_past(t);
    if constexpr (std::is_same_v<std::decay_t<F>, Handler>) {
      if (!f) throw SchedulingError("cannot schedule an empty Handler");
    }
    const std::uint32_t index = acquire_slot();
    Slot& s = slot(index);
    if constexpr (std::is_same_v<std::decay_t<F>, Handler>) {
      s.handler.relocate_from(f.storage_);
    } else {
      s.handler.emplace(std::forward<F>(f));
    }
    if (next_sequence_ >= sequence_space_) next_sequence_ = queue_.renumber();
    queue_.push(detail::QueueEntry::make(t.count_ns(), p.level, next_sequence_++, index));
    ++stats_.scheduled;
    if (queue_.size() > stats_.peak_pending) stats_.peak_pending = queue_.size();
    return EventId{index, s.generation};
  }

  // True if the event was pending and is now cancelled.
  bool cancel(EventId id);
  bool is_pending(EventId id) const;

  // Runs the next live event. Returns false if there was none.
  bool step();
  // Runs until the queue is empty or stop() is called.
  void run();
  // Runs every event with time <= t (unless stopped), then advances now() to t.
  void run_until(Time t);
  void stop() { stopped_ = true; }
  // The last run()/run_until() returned because of stop().
  bool stopped() const { return stopped_; }

  // Live events still to run (tombstones excluded).
  std::size_t pending() const { return queue_.size() - tombstones_; }
  const KernelStats& stats() const { return stats_; }

 private:
  // Slots live in one address-space reservation (2^26 slots of 64 bytes = 4 GiB of
  // address space, committed page by page as slots are first used), so a slot never
  // moves: a running handler's storage stays valid while it schedules more events, and
  // finding a slot is one index. Where address space is limited (ulimit -v), smaller
  // reservations down to 2^kMinSlotBits slots are tried, and the pending limit is lower.
  static constexpr unsigned kMinSlotBits = 20;
  static constexpr std::uint32_t kNoSlot = 0xFFFFFFFFu;
  // The slot of the event this many places after the next one is prefetched.
  static constexpr std::size_t kPrefetchAhead = 4;

  struct alignas(64) Slot {
    detail::HandlerStorage handler;
    std::uint32_t generation = 0;
    std::uint32_t next_free = kNoSlot;
  };
  static_assert(sizeof(Slot) == 64);

  Slot* slots() const { return static_cast<Slot*>(reservation_.data()); }
  Slot& slot(std::uint32_t i) { return slots()[i]; }
  const Slot& slot(std::uint32_t i) const { return slots()[i]; }

  std::uint32_t acquire_slot() {
    if (free_head_ == kNoSlot) return fresh_slot();
    const std::uint32_t i = free_head_;
    free_head_ = slot(i).next_free;
    return i;
  }
  std::uint32_t fresh_slot();
  void release_slot(std::uint32_t i, Slot& s) {
    ++s.generation;
    s.next_free = free_head_;
    free_head_ = i;
  }
  void compact();
  // Pops the top entry and runs its handler; false if it was a tombstone.
  bool dispatch_top();
  [[noreturn]] void throw_past(Time t) const;
  // now + delay; a delay that would overflow the clock is a SchedulingError.
  Time after(Time delay) const {
    if (delay > Time::max() - now_) throw SchedulingError("delay overflows the clock");
    return now_ + delay;
  }

  Time now_{};
  std::uint64_t next_sequence_ = 0;
  std::uint64_t sequence_space_ = detail::kSequenceMask + 1;
  bool stopped_ = false;
  std::size_t tombstones_ = 0;
  std::uint32_t free_head_ = kNoSlot;
  std::uint32_t constructed_ = 0;           // slots [0, constructed_) have been constructed
  detail::AddressReservation reservation_;  // the slots
  detail::EventQueue queue_;
  KernelStats stats_;
  // The event budget: events [grant_start_, grant_end_) of stats_.executed are granted.
  void renew_grant();
  std::uint64_t grant_end_ = 0;
  std::uint64_t grant_start_ = 0;
  std::uint64_t grant_ = 0;
  RunBudget own_budget_;  // unlimited; used when no budget was installed at construction
  RunBudget* budget_ = RunBudget::current() ? RunBudget::current() : &own_budget_;
};

}  // namespace gremlins::des
