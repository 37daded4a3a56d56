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
// - Parks (schedule_parked): for events that are usually cancelled before they run (a
//   thousand receivers' noise checkpoints, each cancelled by the next carrier). A parked
//   event takes its place in the order (time, priority, sequence) when it is scheduled,
//   like any other, but enters the queue only when it may be the next of its park to
//   run: each park keeps its earliest pending event in the queue and the rest beside it,
//   so cancelling one of those costs no queue operation (no push, no tombstone). The
//   order, the handles, pending(), stats().executed, scheduled and cancelled are those
//   of schedule_at(); only peak_pending counts fewer entries.
// - Two kernels side by side (next_event, step_through, advance_clock): a caller that
//   runs two kernels in one merged order peeks at each one's next live event (its time
//   and priority level), runs one kernel's events up to the other's next, and, when it
//   stops one kernel at an instant where the other ran last, moves the stopped kernel's
//   clock there without running anything.
// - An EventId means something only to the Simulator that issued it. Passing a Handler
//   (even an lvalue) to schedule() takes its callable over and leaves it empty.
// - Not thread-safe: one kernel per thread.

#include <cstdint>
#include <memory>
#include <optional>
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

// A park of a Simulator (see "Parks" above); only make_park() makes a usable one.
class ParkId {
 public:
  constexpr ParkId() = default;
  constexpr bool valid() const { return index_ != kNone; }

 private:
  friend class Simulator;
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  constexpr explicit ParkId(std::uint32_t i) : index_(i) {}
  std::uint32_t index_ = kNone;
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
    const std::uint32_t index = store(t, std::forward<F>(f));
    Slot& s = slot(index);
    s.next_free = kNoSlot;  // in no park
    queue_.push(next_entry(t, p, index));
    note_scheduled();
    return EventId{index, s.generation};
  }

  // A new park (see "Parks" above), valid for this Simulator's lifetime.
  ParkId make_park();
  // schedule_at(t, p, f) as a member of `park`: the same place in the order, the same
  // handle; see "Parks" above.
  template <class F>
  EventId schedule_parked(ParkId park, Time t, Priority p, F&& f) {
    if (park.index_ >= parks_.size()) throw_bad_park();
    const std::uint32_t index = store(t, std::forward<F>(f));
    park_entry(park.index_, next_entry(t, p, index));
    note_scheduled();
    return EventId{index, slot(index).generation};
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

  // The place in the order of the next live event, without running it: step() would run
  // an event at exactly this time and level (nullopt: nothing is pending). Drops the
  // cancelled entries in front of it, as step() would.
  struct NextEvent {
    Time time;
    std::uint8_t level;
  };
  std::optional<NextEvent> next_event();
  // step(), but only if the next live event comes no later than (t, level) in the order:
  // its time before t, or t with its level at most `level`. Returns the place of the
  // event it ran (nullopt: none ran).
  std::optional<NextEvent> step_through(Time t, std::uint8_t level);
  // Moves now() to t without running anything: for a caller that runs this kernel beside
  // another and stops it where the other one's last event ran. SchedulingError if t is
  // before now() or a live event is pending before t.
  void advance_clock(Time t);

  // Live events still to run (tombstones excluded, parked events included).
  std::size_t pending() const { return queue_.size() - tombstones_ + parked_; }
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

  // next_free links free slots; while the slot's event is pending it is the event's park
  // tag instead: kNoSlot (in no park), the park's index (in the queue) or the index |
  // kParkedBit (beside it).
  struct alignas(64) Slot {
    detail::HandlerStorage handler;
    std::uint32_t generation = 0;
    std::uint32_t next_free = kNoSlot;
  };
  static constexpr std::uint32_t kParkedBit = 0x80000000u;
  // A park: its pending events beside the queue (with entries of events cancelled since,
  // recognised by their slot's generation) and the earliest of its events known to be in
  // the queue and pending (`front`, none if front_slot is kNoSlot). Invariant, while the
  // park is not dirty: every event beside the queue comes after front. A park whose front
  // ran or was cancelled is dirty until settle() restores that before the next event.
  struct Parked {
    detail::QueueEntry entry;
    std::uint32_t generation;
  };
  struct Park {
    std::vector<Parked> beside;
    std::size_t live = 0;  // pending events among `beside`
    detail::QueueEntry front{};
    std::uint32_t front_slot = kNoSlot;
    std::uint32_t front_generation = 0;
    bool dirty = false;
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
  // Checks the time, takes a slot and moves the handler into it.
  template <class F>
  std::uint32_t store(Time t, F&& f) {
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
    return index;
  }
  // The queue entry of a new event: its place in the order is taken here.
  detail::QueueEntry next_entry(Time t, Priority p, std::uint32_t index) {
    if (next_sequence_ >= sequence_space_) next_sequence_ = renumber();
    return detail::QueueEntry::make(t.count_ns(), p.level, next_sequence_++, index);
  }
  void note_scheduled() {
    ++stats_.scheduled;
    const std::size_t held = queue_.size() + parked_;
    if (held > stats_.peak_pending) stats_.peak_pending = held;
  }
  void park_entry(std::uint32_t park, const detail::QueueEntry& e);
  // The event of slot s (entry e, in the queue) becomes the park's front.
  void make_front(std::uint32_t park, Slot& s, const detail::QueueEntry& e);
  // The event in slot `index` (generation `generation`, park tag `tag`) left the queue
  // by running or being cancelled.
  void left_park(std::uint32_t tag, std::uint32_t index, std::uint32_t generation);
  // Restores the invariant of every dirty park (see Park): before the next event.
  void settle() {
    if (!dirty_parks_.empty()) [[unlikely]]
      settle_parks();
  }
  void settle_parks();
  // Sequences 0..n-1 for the n pending events, parked ones included (they join the queue).
  std::uint64_t renumber();
  void release_slot(std::uint32_t i, Slot& s) {
    ++s.generation;
    s.next_free = free_head_;
    free_head_ = i;
  }
  void compact();
  // Pops the top entry and runs its handler; false if it was a tombstone.
  bool dispatch_top();
  [[noreturn]] void throw_past(Time t) const;
  [[noreturn]] static void throw_bad_park();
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
  std::vector<Park> parks_;
  std::vector<std::uint32_t> dirty_parks_;
  std::size_t parked_ = 0;  // pending events beside the queue, over all parks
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
