#include "des/simulator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace gremlins::des {
namespace {
using namespace literals;

// The width of a priority level is an implementation choice (it has been 16 and 8 bits);
// tests name levels through the public constants and their neighbours only.
using Level = decltype(Priority::level);
constexpr Level kFirst = priority::first.level;
constexpr Level kNormal = priority::normal.level;
constexpr Level kLast = priority::last.level;
constexpr Priority just_before_normal{static_cast<Level>(kNormal - 1)};
constexpr Priority just_after_normal{static_cast<Level>(kNormal + 1)};

// Constructs a Simulator with a reduced insertion-sequence space (so that renumbering
// happens every few events) if this kernel offers that test hook; nullptr otherwise.
template <class S = Simulator>
std::unique_ptr<S> make_simulator_with_sequence_space(std::uint64_t space) {
  if constexpr (std::is_constructible_v<S, std::uint64_t>) {
    return std::make_unique<S>(space);
  } else {
    (void)space;
    return nullptr;
  }
}

// A handler that appends `id` to `log` when it runs.
auto append(std::vector<int>& log, int id) {
  return [&log, id] { log.push_back(id); };
}

// Counts live instances (see handler_test.cpp): a double destruction drives the count
// negative, a leak leaves it positive.
struct InstanceCounter {
  explicit InstanceCounter(int* live) : live_(live) { ++*live_; }
  InstanceCounter(const InstanceCounter& o) : live_(o.live_) { ++*live_; }
  InstanceCounter(InstanceCounter&& o) noexcept : live_(o.live_) { ++*live_; }
  InstanceCounter& operator=(const InstanceCounter&) = delete;
  InstanceCounter& operator=(InstanceCounter&&) = delete;
  ~InstanceCounter() { --*live_; }
  int* live_;
};

// ---- Ordering -----------------------------------------------------------------------

TEST(Simulator, StartsAtTimeZeroWithNothingPending) {
  Simulator sim;
  EXPECT_EQ(sim.now(), Time::zero());
  EXPECT_EQ(sim.pending(), 0u);
  EXPECT_FALSE(sim.step());
  sim.run();
  EXPECT_EQ(sim.now(), Time::zero());
}

TEST(Simulator, RunsEventsInTimeOrderWithNowAtEachEventsTime) {
  Simulator sim;
  std::vector<std::int64_t> times;
  for (std::int64_t i = 0; i < 200; ++i) times.push_back(i * 3'000 + (i % 7));
  std::mt19937_64 rng(42);
  std::shuffle(times.begin(), times.end(), rng);
  std::vector<std::int64_t> seen;
  for (const std::int64_t t : times) {
    sim.schedule_at(Time::ns(t), [&sim, &seen, t] {
      EXPECT_EQ(sim.now().count_ns(), t);
      seen.push_back(sim.now().count_ns());
    });
  }
  EXPECT_EQ(sim.pending(), times.size());
  sim.run();
  std::sort(times.begin(), times.end());
  EXPECT_EQ(seen, times);
  EXPECT_EQ(sim.now().count_ns(), times.back());
  EXPECT_EQ(sim.pending(), 0u);
}

TEST(Simulator, SameTimeEventsRunByPriorityThenFifo) {
  Simulator sim;
  std::vector<int> log;
  const Time t = 5_ms;
  sim.schedule_at(t, append(log, 0));  // default priority is normal
  sim.schedule_at(t, priority::last, append(log, 1));
  sim.schedule_at(t, priority::first, append(log, 2));
  sim.schedule(t, priority::normal, append(log, 3));
  sim.schedule_at(t, priority::first, append(log, 4));
  sim.schedule_at(t, just_after_normal, append(log, 5));
  sim.schedule(t, priority::last, append(log, 6));
  sim.schedule_at(t, just_before_normal, append(log, 7));
  sim.schedule(t, append(log, 8));
  sim.run();
  EXPECT_EQ(log, (std::vector<int>{2, 4, 7, 0, 3, 8, 5, 1, 6}));
}

TEST(Simulator, FifoAmongManyEqualTimeEqualPriorityEvents) {
  Simulator sim;
  std::vector<int> log;
  for (int i = 0; i < 10'000; ++i) sim.schedule_at(1_us, append(log, i));
  sim.run();
  std::vector<int> expected(10'000);
  std::iota(expected.begin(), expected.end(), 0);
  EXPECT_EQ(log, expected);
}

// With a sequence space of 8 the kernel runs out of insertion sequences every few
// events and renumbers the pending ones (where it has that hook); FIFO must be exact
// across every renumbering. Four events are always pending at the same time and level;
// each one, when it runs, schedules its successor at the same time.
TEST(Simulator, FifoSurvivesInsertionSequenceRenumbering) {
  std::unique_ptr<Simulator> sim = make_simulator_with_sequence_space(8);
  if (!sim) GTEST_SKIP() << "this Simulator has no sequence-space test hook";
  std::vector<int> log;
  std::vector<Time> times;
  int next = 0;
  std::function<void(int)> body = [&](int id) {
    log.push_back(id);
    times.push_back(sim->now());
    if (next < 1'000) {
      const int successor = next++;
      sim->schedule(Time::zero(), [&body, successor] { body(successor); });
    }
  };
  for (; next < 4; ++next) {
    const int id = next;
    sim->schedule_at(1_us, [&body, id] { body(id); });
  }
  sim->run();
  std::vector<int> expected(1'000);
  std::iota(expected.begin(), expected.end(), 0);
  EXPECT_EQ(log, expected);
  EXPECT_TRUE(std::all_of(times.begin(), times.end(), [](Time t) { return t == 1_us; }));
}

TEST(Simulator, PriorityAndFifoSurviveRenumberingWithManyPendingEvents) {
  std::unique_ptr<Simulator> sim = make_simulator_with_sequence_space(16);
  if (!sim) GTEST_SKIP() << "this Simulator has no sequence-space test hook";
  // 200 events at 3 times and 3 levels, scheduled in a shuffled order: renumbering
  // happens while many are pending, and the order must still be (time, level, FIFO).
  std::vector<int> log;
  struct P {
    std::int64_t t;
    Level level;
    int seq;
    auto operator<=>(const P&) const = default;
  };
  std::vector<P> plan;
  std::mt19937_64 rng(99);
  constexpr Level levels[] = {kFirst, kNormal, kLast};
  for (int i = 0; i < 200; ++i) {
    const P p{static_cast<std::int64_t>(rng() % 3), levels[rng() % 3], i};
    plan.push_back(p);
    sim->schedule_at(Time::ns(p.t), Priority{p.level}, append(log, i));
  }
  sim->run();
  std::sort(plan.begin(), plan.end());
  std::vector<int> expected;
  for (const P& p : plan) expected.push_back(p.seq);
  EXPECT_EQ(log, expected);
}

TEST(Simulator, EarlierTimeWinsOverBetterPriority) {
  Simulator sim;
  std::vector<int> log;
  sim.schedule_at(2_ns, priority::first, append(log, 0));
  sim.schedule_at(1_ns, priority::last, append(log, 1));
  sim.run();
  EXPECT_EQ(log, (std::vector<int>{1, 0}));
}

TEST(Simulator, ScheduleDelayIsRelativeToNow) {
  Simulator sim;
  std::vector<Time> at;
  sim.schedule(3_ms, [&] {
    at.push_back(sim.now());
    sim.schedule(2_ms, [&] { at.push_back(sim.now()); });
  });
  sim.run_until(1_ms);
  sim.schedule(1_ms, [&] { at.push_back(sim.now()); });  // at 2 ms
  sim.run();
  EXPECT_EQ(at, (std::vector<Time>{2_ms, 3_ms, 5_ms}));
}

TEST(Simulator, EventsAtTimeMaxRun) {
  Simulator sim;
  int runs = 0;
  sim.schedule_at(Time::max(), [&] { ++runs; });
  sim.run_until(Time::max() - 1_ns);
  EXPECT_EQ(runs, 0);
  sim.run_until(Time::max());
  EXPECT_EQ(runs, 1);
  EXPECT_EQ(sim.now(), Time::max());
}

// ---- Scheduling into the past --------------------------------------------------------

TEST(Simulator, SchedulingAtNowIsAllowed) {
  Simulator sim;
  sim.run_until(10_ms);
  int runs = 0;
  EXPECT_NO_THROW(sim.schedule(Time::zero(), [&] { ++runs; }));
  EXPECT_NO_THROW(sim.schedule_at(10_ms, priority::last, [&] { ++runs; }));
  sim.run();
  EXPECT_EQ(runs, 2);
}

TEST(Simulator, SchedulingIntoThePastThrowsAndSchedulesNothing) {
  Simulator sim;
  sim.run_until(10_ms);
  auto token = std::make_shared<int>(0);
  bool ran = false;
  EXPECT_THROW(sim.schedule_at(10_ms - 1_ns, [&ran, token] { ran = true; }), SchedulingError);
  EXPECT_THROW(sim.schedule_at(Time::zero(), priority::first, [&ran] { ran = true; }),
               SchedulingError);
  EXPECT_THROW(sim.schedule(Time::ns(-1), [&ran] { ran = true; }), SchedulingError);
  EXPECT_THROW(sim.schedule(Time::zero() - 5_ms, priority::last, [&ran] { ran = true; }),
               SchedulingError);
  EXPECT_EQ(sim.pending(), 0u);
  EXPECT_EQ(sim.stats().scheduled, 0u);
  EXPECT_EQ(token.use_count(), 1);  // the rejected handler was not kept
  sim.run();
  EXPECT_FALSE(ran);
  EXPECT_EQ(sim.now(), 10_ms);
}

TEST(Simulator, SchedulingIntoThePastFromAHandlerThrowsOutOfRun) {
  Simulator sim;
  bool past_ran = false;
  bool later_ran = false;
  sim.schedule_at(5_ms, [&] { sim.schedule_at(4_ms, [&] { past_ran = true; }); });
  sim.schedule_at(6_ms, [&] { later_ran = true; });
  EXPECT_THROW(sim.run(), SchedulingError);
  EXPECT_EQ(sim.now(), 5_ms);
  EXPECT_EQ(sim.pending(), 1u);
  // The kernel stays usable: the remaining event runs on the next run().
  sim.run();
  EXPECT_TRUE(later_ran);
  EXPECT_FALSE(past_ran);
}

TEST(Simulator, SchedulingWithNegativeDelayFromAHandlerThrows) {
  Simulator sim;
  sim.schedule_at(5_ms, [&] { sim.schedule(Time::ns(-1), [] {}); });
  EXPECT_THROW(sim.run_until(1_s), SchedulingError);
}

// ---- run_until ----------------------------------------------------------------------

TEST(Simulator, RunUntilRunsEventsAtTheBoundaryButNotAfter) {
  Simulator sim;
  std::vector<int> log;
  sim.schedule_at(10_ms - 1_ns, append(log, 0));
  sim.schedule_at(10_ms, priority::last, append(log, 1));
  sim.schedule_at(10_ms + 1_ns, priority::first, append(log, 2));
  sim.run_until(10_ms);
  EXPECT_EQ(log, (std::vector<int>{0, 1}));
  EXPECT_EQ(sim.now(), 10_ms);
  EXPECT_EQ(sim.pending(), 1u);
  sim.run();
  EXPECT_EQ(log, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(sim.now(), 10_ms + 1_ns);
}

TEST(Simulator, RunUntilAdvancesNowToTheHorizonWhenIdle) {
  Simulator sim;
  sim.run_until(5_ms);
  EXPECT_EQ(sim.now(), 5_ms);
  sim.schedule_at(7_ms, [] {});
  sim.run_until(6_ms);  // nothing due: now still moves to the horizon
  EXPECT_EQ(sim.now(), 6_ms);
  EXPECT_EQ(sim.pending(), 1u);
  sim.run_until(20_ms);
  EXPECT_EQ(sim.now(), 20_ms);  // not left at the last event's time (7 ms)
  EXPECT_EQ(sim.pending(), 0u);
}

TEST(Simulator, RunUntilInThePastThrowsAndChangesNothing) {
  Simulator sim;
  sim.run_until(10_ms);
  sim.schedule_at(12_ms, [] {});
  EXPECT_THROW(sim.run_until(10_ms - 1_ns), SchedulingError);
  EXPECT_EQ(sim.now(), 10_ms);
  EXPECT_EQ(sim.pending(), 1u);
  EXPECT_NO_THROW(sim.run_until(10_ms));  // the present is not the past
}

TEST(Simulator, RunUntilNowRunsEventsScheduledForNow) {
  Simulator sim;
  sim.run_until(10_ms);
  int runs = 0;
  sim.schedule(Time::zero(), [&] { ++runs; });
  sim.run_until(sim.now());
  EXPECT_EQ(runs, 1);
}

TEST(Simulator, RunUntilRunsEventsScheduledByHandlersWithinTheHorizon) {
  Simulator sim;
  std::vector<int> log;
  sim.schedule_at(1_ms, [&] {
    log.push_back(0);
    sim.schedule(2_ms, append(log, 1));  // 3 ms: inside
    sim.schedule(4_ms, append(log, 2));  // 5 ms: exactly at the horizon
    sim.schedule(6_ms, append(log, 3));  // 7 ms: beyond
  });
  sim.run_until(5_ms);
  EXPECT_EQ(log, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(sim.pending(), 1u);
}

// ---- stop() and step() --------------------------------------------------------------

TEST(Simulator, StopFromAHandlerEndsRunAfterThatHandler) {
  Simulator sim;
  std::vector<int> log;
  sim.schedule_at(1_ms, append(log, 0));
  sim.schedule_at(2_ms, [&] {
    log.push_back(1);
    sim.stop();
    log.push_back(2);  // the handler itself runs to completion
  });
  sim.schedule_at(2_ms, append(log, 3));  // same time, but after the stop
  sim.schedule_at(3_ms, append(log, 4));
  sim.run();
  EXPECT_EQ(log, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(sim.now(), 2_ms);
  EXPECT_EQ(sim.pending(), 2u);
  sim.run();  // resumes
  EXPECT_EQ(log, (std::vector<int>{0, 1, 2, 3, 4}));
}

// The header says run_until "runs every event with time <= t (unless stopped), then
// advances now() to t". After a stop, events before t may still be pending, so now()
// must stay at the stopping event's time: advancing it would make the next run execute
// events in the past.
TEST(Simulator, StopFromAHandlerEndsRunUntilWithoutAdvancingNow) {
  Simulator sim;
  std::vector<int> log;
  sim.schedule_at(2_ms, [&] {
    log.push_back(0);
    sim.stop();
  });
  sim.schedule_at(3_ms, [&] {
    log.push_back(1);
    EXPECT_EQ(sim.now(), 3_ms);
  });
  sim.run_until(10_ms);
  EXPECT_EQ(log, (std::vector<int>{0}));
  EXPECT_EQ(sim.now(), 2_ms);
  sim.run_until(10_ms);
  EXPECT_EQ(log, (std::vector<int>{0, 1}));
  EXPECT_EQ(sim.now(), 10_ms);
}

TEST(Simulator, StopDuringStepDoesNotStopALaterRun) {
  Simulator sim;
  int runs = 0;
  sim.schedule_at(1_ms, [&] {
    ++runs;
    sim.stop();
  });
  sim.schedule_at(2_ms, [&] { ++runs; });
  sim.schedule_at(3_ms, [&] { ++runs; });
  EXPECT_TRUE(sim.step());
  sim.run();
  EXPECT_EQ(runs, 3);
}

TEST(Simulator, StepRunsExactlyOneEventAndReportsWhetherItDid) {
  Simulator sim;
  std::vector<int> log;
  sim.schedule_at(1_ms, append(log, 0));
  sim.schedule_at(1_ms, append(log, 1));
  sim.schedule_at(4_ms, append(log, 2));
  EXPECT_TRUE(sim.step());
  EXPECT_EQ(log, (std::vector<int>{0}));
  EXPECT_EQ(sim.now(), 1_ms);
  EXPECT_EQ(sim.pending(), 2u);
  EXPECT_TRUE(sim.step());
  EXPECT_TRUE(sim.step());
  EXPECT_EQ(log, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(sim.now(), 4_ms);
  EXPECT_FALSE(sim.step());
  EXPECT_EQ(sim.now(), 4_ms);
}

TEST(Simulator, StepSkipsCancelledEvents) {
  Simulator sim;
  std::vector<int> log;
  const EventId a = sim.schedule_at(1_ms, append(log, 0));
  const EventId b = sim.schedule_at(2_ms, append(log, 1));
  sim.schedule_at(3_ms, append(log, 2));
  sim.cancel(a);
  sim.cancel(b);
  EXPECT_TRUE(sim.step());
  EXPECT_EQ(log, (std::vector<int>{2}));
  EXPECT_EQ(sim.now(), 3_ms);
  EXPECT_FALSE(sim.step());
}

TEST(Simulator, StepReturnsFalseWhenOnlyCancelledEventsRemain) {
  Simulator sim;
  const EventId a = sim.schedule_at(1_ms, [] { ADD_FAILURE() << "cancelled event ran"; });
  sim.cancel(a);
  EXPECT_FALSE(sim.step());
  EXPECT_EQ(sim.now(), Time::zero());
}

// ---- cancel -------------------------------------------------------------------------

TEST(Simulator, CancelReturnsTrueOnceThenFalse) {
  Simulator sim;
  const EventId id = sim.schedule(1_ms, [] {});
  EXPECT_TRUE(sim.cancel(id));
  EXPECT_FALSE(sim.cancel(id));
  EXPECT_FALSE(sim.cancel(id));
  EXPECT_EQ(sim.stats().cancelled, 1u);
}

TEST(Simulator, CancelledEventNeverRuns) {
  Simulator sim;
  std::vector<int> log;
  sim.schedule_at(1_ms, append(log, 0));
  const EventId mid = sim.schedule_at(2_ms, append(log, 1));
  sim.schedule_at(3_ms, append(log, 2));
  std::vector<EventId> same_time;
  for (int i = 0; i < 5; ++i) same_time.push_back(sim.schedule_at(2_ms, append(log, 10 + i)));
  EXPECT_TRUE(sim.cancel(mid));
  EXPECT_TRUE(sim.cancel(same_time[0]));
  EXPECT_TRUE(sim.cancel(same_time[3]));
  sim.run();
  EXPECT_EQ(log, (std::vector<int>{0, 11, 12, 14, 2}));
}

TEST(Simulator, DefaultHandleIsNeitherPendingNorCancellable) {
  Simulator fresh;  // no slots allocated yet
  EXPECT_FALSE(EventId{}.valid());
  EXPECT_FALSE(fresh.is_pending(EventId{}));
  EXPECT_FALSE(fresh.cancel(EventId{}));
  Simulator sim;
  const EventId id = sim.schedule(1_ms, [] {});
  EXPECT_TRUE(id.valid());
  EXPECT_FALSE(sim.is_pending(EventId{}));
  EXPECT_FALSE(sim.cancel(EventId{}));
  EXPECT_TRUE(sim.is_pending(id));
  EXPECT_EQ(sim.stats().cancelled, 0u);
}

TEST(Simulator, IsPendingFollowsTheEventsLifecycle) {
  Simulator sim;
  EventId self;
  bool pending_inside = true;
  self = sim.schedule(1_ms, [&] { pending_inside = sim.is_pending(self); });
  const EventId other = sim.schedule(2_ms, [] {});
  EXPECT_TRUE(sim.is_pending(self));
  EXPECT_TRUE(sim.is_pending(other));
  EXPECT_FALSE(self == other);
  EXPECT_TRUE(sim.step());
  EXPECT_FALSE(pending_inside);  // stale while its own handler runs
  EXPECT_FALSE(sim.is_pending(self));
  EXPECT_TRUE(sim.is_pending(other));
  sim.cancel(other);
  EXPECT_FALSE(sim.is_pending(other));
}

TEST(Simulator, StaleHandleOfARunEventCannotTouchTheEventReusingItsSlot) {
  Simulator sim;
  int new_runs = 0;
  for (int i = 0; i < 100; ++i) {
    const EventId old_id = sim.schedule(1_ms, [] {});
    sim.run();
    // With a single slot in use, the free list hands the same slot out again.
    const EventId new_id = sim.schedule(1_ms, [&] { ++new_runs; });
    EXPECT_FALSE(old_id == new_id);
    EXPECT_FALSE(sim.is_pending(old_id));
    EXPECT_FALSE(sim.cancel(old_id));
    EXPECT_TRUE(sim.is_pending(new_id));
    EXPECT_EQ(sim.pending(), 1u);
    sim.run();
  }
  EXPECT_EQ(new_runs, 100);
  EXPECT_EQ(sim.stats().cancelled, 0u);
}

TEST(Simulator, StaleHandleOfACancelledEventCannotTouchTheEventReusingItsSlot) {
  Simulator sim;
  int new_runs = 0;
  for (int i = 0; i < 100; ++i) {
    const EventId old_id = sim.schedule(1_ms, [] { ADD_FAILURE() << "cancelled event ran"; });
    ASSERT_TRUE(sim.cancel(old_id));
    // Tombstone still queued: the handle is stale already.
    EXPECT_FALSE(sim.is_pending(old_id));
    EXPECT_FALSE(sim.cancel(old_id));
    sim.run();  // drops the tombstone and frees the slot
    const EventId new_id = sim.schedule(1_ms, [&] { ++new_runs; });
    EXPECT_FALSE(sim.is_pending(old_id));
    EXPECT_FALSE(sim.cancel(old_id));
    EXPECT_TRUE(sim.is_pending(new_id));
    sim.run();
  }
  EXPECT_EQ(new_runs, 100);
  EXPECT_EQ(sim.stats().cancelled, 100u);
}

TEST(Simulator, ManyStaleHandlesCannotTouchAReusedGenerationOfSlots) {
  Simulator sim;
  std::vector<EventId> old_ids;
  for (int i = 0; i < 5'000; ++i) old_ids.push_back(sim.schedule(Time::ns(i % 10), [] {}));
  for (int i = 0; i < 5'000; i += 2) ASSERT_TRUE(sim.cancel(old_ids[i]));
  sim.run();
  int runs = 0;
  std::vector<EventId> new_ids;
  for (int i = 0; i < 5'000; ++i) new_ids.push_back(sim.schedule(1_ms, [&] { ++runs; }));
  for (const EventId id : old_ids) {
    EXPECT_FALSE(sim.is_pending(id));
    EXPECT_FALSE(sim.cancel(id));
  }
  EXPECT_EQ(sim.pending(), 5'000u);
  for (const EventId id : new_ids) EXPECT_TRUE(sim.is_pending(id));
  sim.run();
  EXPECT_EQ(runs, 5'000);
}

TEST(Simulator, CancellingYourselfFromYourOwnHandlerIsANoOp) {
  Simulator sim;
  auto state = std::make_shared<int>(0);
  EventId self;
  bool cancel_result = true;
  long use_count_after_cancel = 0;
  self = sim.schedule(1_ms, [&sim, &self, &cancel_result, &use_count_after_cancel, state] {
    cancel_result = sim.cancel(self);
    // The captures must still be alive: the handler is still running.
    use_count_after_cancel = state.use_count();
    *state = 7;
  });
  sim.schedule(2_ms, [] {});
  sim.run_until(1_ms);
  EXPECT_FALSE(cancel_result);
  EXPECT_EQ(use_count_after_cancel, 2);
  EXPECT_EQ(*state, 7);
  EXPECT_EQ(state.use_count(), 1);  // destroyed after running
  EXPECT_EQ(sim.stats().cancelled, 0u);
  EXPECT_EQ(sim.pending(), 1u);  // the self-cancel left no phantom tombstone
  sim.run();
  EXPECT_EQ(sim.pending(), 0u);
}

TEST(Simulator, CancellingASameTimeEventFromAHandlerPreventsIt) {
  Simulator sim;
  std::vector<int> log;
  EventId victim;
  sim.schedule_at(1_ms, [&] {
    log.push_back(0);
    EXPECT_TRUE(sim.cancel(victim));
  });
  victim = sim.schedule_at(1_ms, append(log, 1));
  sim.schedule_at(1_ms, append(log, 2));
  sim.run();
  EXPECT_EQ(log, (std::vector<int>{0, 2}));
}

TEST(Simulator, CancelDestroysTheHandlersCapturesImmediately) {
  Simulator sim;
  auto state = std::make_shared<int>(0);
  int live = 0;
  const EventId id = sim.schedule(1_ms, [state, c = InstanceCounter(&live)] { (void)c; });
  EXPECT_EQ(state.use_count(), 2);
  EXPECT_EQ(live, 1);
  EXPECT_TRUE(sim.cancel(id));
  EXPECT_EQ(state.use_count(), 1);  // before any run: the tombstone holds nothing
  EXPECT_EQ(live, 0);
  sim.run();
  EXPECT_EQ(live, 0);  // and nothing is destroyed twice
}

TEST(Simulator, CapturesAreDestroyedRightAfterTheHandlerRuns) {
  Simulator sim;
  auto state = std::make_shared<int>(0);
  long count_in_next_event = 0;
  sim.schedule(1_ms, [state] { ++*state; });
  sim.schedule(2_ms, [&] { count_in_next_event = state.use_count(); });
  sim.run();
  EXPECT_EQ(*state, 1);
  EXPECT_EQ(count_in_next_event, 1);
}

TEST(Simulator, PendingExcludesCancelledEvents) {
  Simulator sim;
  std::vector<EventId> ids;
  for (int i = 0; i < 10; ++i) ids.push_back(sim.schedule(Time::ms(i + 1), [] {}));
  EXPECT_EQ(sim.pending(), 10u);
  sim.cancel(ids[0]);
  sim.cancel(ids[5]);
  sim.cancel(ids[9]);
  EXPECT_EQ(sim.pending(), 7u);
  sim.cancel(ids[5]);  // second cancel changes nothing
  EXPECT_EQ(sim.pending(), 7u);
  sim.run_until(5_ms);  // runs 2..5 ms (4 events), drops the tombstone at 1 ms
  EXPECT_EQ(sim.pending(), 3u);
  sim.run();
  EXPECT_EQ(sim.pending(), 0u);
  EXPECT_EQ(sim.stats().executed, 7u);
}

// ---- Compaction ---------------------------------------------------------------------

struct Planned {
  std::int64_t t;
  Level level;
  int seq;
  auto operator<=>(const Planned&) const = default;
};

// Schedules n events with heavily tied times and a few priority levels; returns their
// handles and (time, level, insertion order) so the expected order is a sort away.
std::vector<Planned> schedule_many(Simulator& sim, std::vector<EventId>& ids, std::vector<int>& log,
                                   int n, std::uint64_t seed, std::int64_t time_range) {
  std::mt19937_64 rng(seed);
  constexpr Level levels[] = {kFirst, kNormal, kNormal, kLast};
  std::vector<Planned> plan;
  for (int i = 0; i < n; ++i) {
    const Planned p{sim.now().count_ns() + static_cast<std::int64_t>(rng() % time_range),
                    levels[rng() % 4], static_cast<int>(ids.size())};
    plan.push_back(p);
    ids.push_back(sim.schedule_at(Time::ns(p.t), Priority{p.level}, append(log, p.seq)));
  }
  return plan;
}

std::vector<int> expected_order(std::vector<Planned> plan) {
  std::sort(plan.begin(), plan.end());
  std::vector<int> order;
  for (const Planned& p : plan) order.push_back(p.seq);
  return order;
}

TEST(Simulator, CompactionKeepsEveryRemainingEventInOrder) {
  Simulator sim;
  std::vector<EventId> ids;
  std::vector<int> log;
  std::vector<Planned> plan = schedule_many(sim, ids, log, 10'000, 9, 100);
  std::vector<int> order(10'000);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(10);
  std::shuffle(order.begin(), order.end(), rng);
  // 6000 cancels of 10000: past 5000 more than half the queue is tombstones (and more
  // than 4096), which triggers compaction; the last 1000 leave fresh tombstones behind.
  std::vector<bool> cancelled(10'000, false);
  for (int i = 0; i < 6'000; ++i) {
    ASSERT_TRUE(sim.cancel(ids[order[i]]));
    cancelled[order[i]] = true;
    ASSERT_EQ(sim.pending(), static_cast<std::size_t>(10'000 - i - 1));
  }
  for (int i = 0; i < 10'000; ++i) {
    ASSERT_EQ(sim.is_pending(ids[i]), !cancelled[i]) << i;
    if (cancelled[i]) {
      ASSERT_FALSE(sim.cancel(ids[i])) << i;
    }
  }
  std::erase_if(plan, [&](const Planned& p) { return cancelled[p.seq]; });
  sim.run();
  EXPECT_EQ(log, expected_order(plan));
  EXPECT_EQ(sim.stats().executed, 4'000u);
  EXPECT_EQ(sim.stats().cancelled, 6'000u);
}

TEST(Simulator, CompactionTriggeredFromAHandlerKeepsTheRunCorrect) {
  Simulator sim;
  std::vector<EventId> ids;
  std::vector<int> log;
  static constexpr int n = 12'000;
  std::vector<Planned> plan = schedule_many(sim, ids, log, n, 21, 100);
  const std::vector<Planned> original = plan;
  // At 50 ns with priority `first` (after only the level-0 events at 50 ns scheduled
  // before it), cancel 9 in 10 of all events: those that have run give false, the rest
  // (~5400: > 4096 and more than half the queue) become tombstones and force compaction
  // while this handler is running.
  auto has_run = [](const Planned& p) { return p.t < 50 || (p.t == 50 && p.level == kFirst); };
  struct Canceller {
    Simulator* sim;
    const std::vector<EventId>* ids;
    const std::vector<Planned>* original;
    std::vector<int>* log;
    int true_results = 0;
    int false_results = 0;
  } ctx{&sim, &ids, &original, &log};
  sim.schedule_at(50_ns, priority::first, [c = &ctx, has_run] {
    c->log->push_back(n);
    for (int i = 0; i < n; ++i) {
      if (i % 10 == 0) continue;
      const bool ok = c->sim->cancel((*c->ids)[i]);
      EXPECT_EQ(ok, !has_run((*c->original)[i])) << i;
      (ok ? c->true_results : c->false_results)++;
    }
  });
  plan.push_back({50, kFirst, n});
  std::erase_if(plan,
                [&](const Planned& p) { return p.seq < n && p.seq % 10 != 0 && !has_run(p); });
  sim.run();
  EXPECT_GT(ctx.true_results, 4'096);
  EXPECT_GT(ctx.false_results, 4'000);
  EXPECT_EQ(log, expected_order(plan));
  EXPECT_EQ(sim.pending(), 0u);
}

TEST(Simulator, StaleHandlesStayStaleAfterCompactionFreesTheirSlots) {
  Simulator sim;
  std::vector<EventId> ids;
  std::vector<int> log;
  schedule_many(sim, ids, log, 10'000, 33, 1'000);
  for (int i = 0; i < 6'000; ++i) ASSERT_TRUE(sim.cancel(ids[i]));  // compacts at 5001
  // Compaction freed thousands of slots; new events take them over.
  int new_runs = 0;
  std::vector<EventId> fresh;
  for (int i = 0; i < 6'000; ++i) fresh.push_back(sim.schedule(1_us, [&] { ++new_runs; }));
  for (int i = 0; i < 6'000; ++i) {
    ASSERT_FALSE(sim.is_pending(ids[i])) << i;
    ASSERT_FALSE(sim.cancel(ids[i])) << i;
  }
  for (const EventId id : fresh) ASSERT_TRUE(sim.is_pending(id));
  EXPECT_EQ(sim.pending(), 10'000u);
  sim.run();
  EXPECT_EQ(new_runs, 6'000);
  EXPECT_EQ(log.size(), 4'000u);
}

// Compaction that removes the whole near future while far-future events remain: 4097
// near events are cancelled, and the last cancel triggers compaction (4097 > 4096
// tombstones, more than half of the 7097 queued), so every queued near-future entry goes
// at once. A starter event runs first so that the queue has seen both kinds of events
// before. The far-future events must all still run, in order.
TEST(Simulator, CompactionOfTheWholeNearFutureKeepsTheFarFuture) {
  Simulator sim;
  std::vector<int> log;
  sim.schedule_at(Time::zero(), [] {});
  std::mt19937_64 rng(45);
  int live = 0;
  std::vector<EventId> near_ids;
  for (int i = 0; i < 4'097; ++i) {
    near_ids.push_back(sim.schedule_at(Time::ns(1 + static_cast<std::int64_t>(rng() % 100)),
                                       [c = InstanceCounter(&live)] {
                                         (void)c;
                                         ADD_FAILURE() << "cancelled event ran";
                                       }));
  }
  std::vector<Planned> far_plan;
  for (int i = 0; i < 3'000; ++i) {
    const std::int64_t t = 1'000'000'000 + static_cast<std::int64_t>(rng() % 1'000'000);
    far_plan.push_back({t, kNormal, i});
    sim.schedule_at(Time::ns(t), append(log, i));
  }
  ASSERT_TRUE(sim.step());  // the starter
  for (const EventId id : near_ids) ASSERT_TRUE(sim.cancel(id));
  EXPECT_EQ(live, 0);
  EXPECT_EQ(sim.pending(), 3'000u);
  sim.run();
  EXPECT_EQ(log, expected_order(far_plan));
  EXPECT_EQ(sim.now(), Time::ns(std::max_element(far_plan.begin(), far_plan.end())->t));
}

// ---- Scheduling from handlers -------------------------------------------------------

TEST(Simulator, ZeroDelayEventsScheduledFromAHandlerRunAfterItInFifoOrder) {
  Simulator sim;
  std::vector<int> log;
  sim.schedule_at(1_ms, [&] {
    log.push_back(0);
    sim.schedule(Time::zero(), append(log, 10));
    sim.schedule(Time::zero(), append(log, 11));
    sim.schedule_at(sim.now(), append(log, 12));
  });
  sim.schedule_at(1_ms, [&] {
    log.push_back(1);
    sim.schedule(Time::zero(), append(log, 13));
  });
  sim.schedule_at(1_ms + 1_ns, append(log, 2));
  sim.run();
  // Events already pending for 1 ms were scheduled first, so they run first.
  EXPECT_EQ(log, (std::vector<int>{0, 1, 10, 11, 12, 13, 2}));
}

TEST(Simulator, SameTimeHigherPriorityEventScheduledFromAHandlerRunsNext) {
  Simulator sim;
  std::vector<int> log;
  sim.schedule_at(1_ms, [&] {
    log.push_back(0);
    sim.schedule(Time::zero(), priority::first, append(log, 10));
    sim.schedule(Time::zero(), priority::last, append(log, 11));
  });
  sim.schedule_at(1_ms, append(log, 1));
  sim.run();
  EXPECT_EQ(log, (std::vector<int>{0, 10, 1, 11}));
}

TEST(Simulator, ChainOfSelfReschedulingEventsRunsInPlace) {
  Simulator sim;
  int count = 0;
  std::function<void()> tick = [&] {
    if (++count < 100'000) sim.schedule(1_ns, [&] { tick(); });
  };
  sim.schedule(Time::zero(), [&] { tick(); });
  sim.run();
  EXPECT_EQ(count, 100'000);
  EXPECT_EQ(sim.now(), Time::ns(99'999));
  EXPECT_EQ(sim.stats().executed, 100'000u);
  EXPECT_EQ(sim.stats().peak_pending, 1u);
}

// ---- Lifetime of captures -----------------------------------------------------------

TEST(Simulator, DestructorDestroysCapturesOfEventsThatNeverRan) {
  int live = 0;
  auto state = std::make_shared<int>(0);
  {
    Simulator sim;
    std::vector<EventId> ids;
    for (int i = 0; i < 10'000; ++i) {
      ids.push_back(sim.schedule(Time::ns(i), [state, c = InstanceCounter(&live)] { (void)c; }));
    }
    for (int i = 0; i < 10'000; i += 3) sim.cancel(ids[i]);
    sim.run_until(Time::ns(4'999));  // some ran, some cancelled, the rest never run
    EXPECT_GT(sim.pending(), 3'000u);
    EXPECT_EQ(live, static_cast<int>(sim.pending()));
    EXPECT_EQ(state.use_count(), 1 + static_cast<long>(sim.pending()));
  }
  EXPECT_EQ(live, 0);
  EXPECT_EQ(state.use_count(), 1);
}

TEST(Simulator, SchedulesHandlerObjectsAndConsumesThem) {
  Simulator sim;
  int live = 0;
  int runs = 0;
  Handler h = [&runs, c = InstanceCounter(&live)] {
    (void)c;
    ++runs;
  };
  const EventId id = sim.schedule(1_ms, std::move(h));
  EXPECT_FALSE(static_cast<bool>(h));  // NOLINT(bugprone-use-after-move)
  EXPECT_TRUE(sim.is_pending(id));
  EXPECT_EQ(sim.pending(), 1u);
  EXPECT_EQ(live, 1);
  sim.run();
  EXPECT_EQ(runs, 1);
  EXPECT_EQ(live, 0);

  Handler cancelled = [c = InstanceCounter(&live)] { (void)c; };
  const EventId id2 = sim.schedule_at(2_ms, priority::first, std::move(cancelled));
  EXPECT_EQ(live, 1);
  EXPECT_TRUE(sim.cancel(id2));
  EXPECT_EQ(live, 0);
}

TEST(Simulator, AcceptsMoveOnlyCaptures) {
  Simulator sim;
  int seen = 0;
  auto p = std::make_unique<int>(99);
  sim.schedule(1_ms, [p = std::move(p), &seen] { seen = *p; });
  sim.run();
  EXPECT_EQ(seen, 99);
}

// An empty Handler is rejected with SchedulingError and leaves the kernel untouched.
// (Before this was in the contract, the kernel queued the empty handler as an event that
// looked like an uncounted tombstone: skip_tombstones() then decremented the tombstone
// count below zero and pending() reported 1 on an empty queue from then on.)
TEST(Simulator, SchedulingAnEmptyHandlerThrowsAndChangesNothing) {
  Simulator sim;
  EXPECT_THROW(sim.schedule(1_ms, Handler{}), SchedulingError);
  Handler empty;
  EXPECT_THROW(sim.schedule_at(2_ms, priority::first, std::move(empty)), SchedulingError);
  EXPECT_EQ(sim.pending(), 0u);
  EXPECT_EQ(sim.stats().scheduled, 0u);
  sim.run();
  EXPECT_EQ(sim.pending(), 0u);
  int runs = 0;
  sim.schedule(1_ms, [&] { ++runs; });
  EXPECT_EQ(sim.pending(), 1u);
  sim.run();
  EXPECT_EQ(runs, 1);
  EXPECT_EQ(sim.pending(), 0u);
}

TEST(Simulator, StatsCountScheduledExecutedAndCancelledEvents) {
  Simulator sim;
  std::vector<EventId> ids;
  for (int i = 0; i < 10; ++i) ids.push_back(sim.schedule(Time::ms(i), [] {}));
  sim.cancel(ids[2]);
  sim.cancel(ids[2]);
  sim.cancel(ids[7]);
  sim.run();
  sim.cancel(ids[4]);  // already ran
  EXPECT_EQ(sim.stats().scheduled, 10u);
  EXPECT_EQ(sim.stats().executed, 8u);
  EXPECT_EQ(sim.stats().cancelled, 2u);
  EXPECT_EQ(sim.stats().peak_pending, 10u);
}

// ---- Parks ------------------------------------------------------------------------------
// (Their order against the reference model: the differential cases with parks below.)

TEST(SimulatorParks, ParkedEventsRunInTheOrderTheirSchedulingGaveThem) {
  Simulator sim;
  const ParkId park = sim.make_park();
  std::vector<int> log;
  // Parked events at the same time and priority as plain ones, scheduled in between, and
  // parked events earlier than the park's front.
  sim.schedule_parked(park, 5_ms, priority::normal, append(log, 0));
  sim.schedule_at(5_ms, append(log, 1));
  sim.schedule_parked(park, 5_ms, priority::normal, append(log, 2));
  sim.schedule_parked(park, 2_ms, priority::normal, append(log, 3));
  sim.schedule_parked(park, 5_ms, priority::first, append(log, 4));
  sim.schedule_at(5_ms, append(log, 5));
  sim.run();
  EXPECT_EQ(log, (std::vector<int>{3, 4, 0, 1, 2, 5}));
}

TEST(SimulatorParks, CancelledParkedEventsNeverRunAndPendingCountsTheRest) {
  Simulator sim;
  const ParkId park = sim.make_park();
  std::vector<int> log;
  std::vector<EventId> ids;
  for (int i = 0; i < 100; ++i)
    ids.push_back(sim.schedule_parked(park, Time::ms(10 + i), priority::normal, append(log, i)));
  EXPECT_EQ(sim.pending(), 100u);
  // The front (0) and every other of the rest: the next front must come from beside the
  // queue.
  for (int i = 0; i < 100; i += 2) EXPECT_TRUE(sim.cancel(ids[static_cast<std::size_t>(i)]));
  EXPECT_FALSE(sim.cancel(ids[0]));
  EXPECT_FALSE(sim.is_pending(ids[2]));
  EXPECT_TRUE(sim.is_pending(ids[3]));
  EXPECT_EQ(sim.pending(), 50u);
  sim.run_until(30_ms);
  std::vector<int> odd;
  for (int i = 1; i <= 19; i += 2) odd.push_back(i);
  EXPECT_EQ(log, odd);
  sim.run();
  EXPECT_EQ(log.size(), 50u);
  EXPECT_EQ(sim.pending(), 0u);
  EXPECT_EQ(sim.stats().scheduled, 100u);
  EXPECT_EQ(sim.stats().executed, 50u);
  EXPECT_EQ(sim.stats().cancelled, 50u);
}

TEST(SimulatorParks, SchedulingIntoAParkOfNoKernelThrowsAndSchedulesNothing) {
  Simulator sim;
  EXPECT_THROW(sim.schedule_parked(ParkId{}, 1_ms, priority::normal, [] {}), SchedulingError);
  EXPECT_EQ(sim.pending(), 0u);
  EXPECT_EQ(sim.stats().scheduled, 0u);
}

// ---- Two kernels side by side -----------------------------------------------------------

TEST(SimulatorSideBySide, NextEventNamesTheEventStepRunsNextAndRunsNothing) {
  Simulator sim;
  const ParkId park = sim.make_park();
  std::mt19937_64 rng(7);
  std::vector<EventId> ids;
  std::vector<std::pair<std::int64_t, int>> ran;  // (time, level) of each event that ran
  for (int i = 0; i < 400; ++i) {
    const auto t = Time::us(static_cast<std::int64_t>(rng() % 500));
    const Priority p{static_cast<Level>(rng() % 4)};
    auto f = [&sim, &ran, level = int{p.level}] { ran.emplace_back(sim.now().count_ns(), level); };
    ids.push_back(i % 3 == 0 ? sim.schedule_parked(park, t, p, f) : sim.schedule_at(t, p, f));
  }
  // Cancelled entries at the front of the queue and of the park.
  for (std::size_t i = 0; i < ids.size(); i += 2) sim.cancel(ids[i]);
  std::size_t steps = 0;
  while (const auto next = sim.next_event()) {
    const std::size_t pending = sim.pending();
    const std::uint64_t executed = sim.stats().executed;
    EXPECT_EQ(sim.next_event()->time, next->time);  // peeking twice changes nothing
    EXPECT_EQ(sim.pending(), pending);
    EXPECT_EQ(sim.stats().executed, executed);
    ASSERT_TRUE(sim.step());
    ASSERT_EQ(ran.size(), ++steps);
    EXPECT_EQ(ran.back().first, next->time.count_ns());
    EXPECT_EQ(ran.back().second, next->level);
  }
  EXPECT_EQ(steps, 200u);
  EXPECT_FALSE(sim.step());
}

TEST(SimulatorSideBySide, StepThroughRunsOnlyEventsUpToTheBoundAndNamesThem) {
  Simulator sim;
  std::vector<int> log;
  sim.schedule_at(5_ms, priority::first, append(log, 0));
  const EventId gone = sim.schedule_at(5_ms, priority::normal, append(log, 9));
  sim.schedule_at(5_ms, priority::normal, append(log, 1));
  sim.schedule_at(5_ms, priority::last, append(log, 2));
  sim.schedule_at(7_ms, priority::first, append(log, 3));
  sim.cancel(gone);  // a tombstone inside the bound, skipped
  const auto normal = priority::normal.level;
  auto ran = sim.step_through(5_ms, normal);
  ASSERT_TRUE(ran);
  EXPECT_EQ(ran->time, 5_ms);
  EXPECT_EQ(ran->level, priority::first.level);
  ran = sim.step_through(5_ms, normal);  // the tie at the bound's own level runs
  ASSERT_TRUE(ran);
  EXPECT_EQ(ran->level, normal);
  EXPECT_FALSE(sim.step_through(5_ms, normal));  // 5 ms at a later level: beyond the bound
  EXPECT_EQ(log, (std::vector<int>{0, 1}));
  EXPECT_TRUE(sim.step_through(6_ms, 0));  // 5 ms at the last level: before 6 ms at any
  EXPECT_FALSE(sim.step_through(6_ms, 0xFF));
  EXPECT_TRUE(sim.step_through(7_ms, 0));
  EXPECT_EQ(log, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_FALSE(sim.step_through(100_ms, 0xFF));  // nothing pending
}

TEST(SimulatorSideBySide, AdvanceClockMovesNowWithoutRunningAndNeverPastAnEvent) {
  Simulator sim;
  std::vector<int> log;
  sim.schedule_at(10_ms, append(log, 0));
  const EventId early = sim.schedule_at(4_ms, append(log, 1));
  sim.advance_clock(3_ms);
  EXPECT_EQ(sim.now(), 3_ms);
  EXPECT_THROW(sim.advance_clock(5_ms), SchedulingError);  // would skip the event at 4 ms
  EXPECT_EQ(sim.now(), 3_ms);
  EXPECT_THROW(sim.advance_clock(2_ms), SchedulingError);  // backwards
  sim.cancel(early);
  sim.advance_clock(10_ms);  // up to the pending event's own instant is allowed
  EXPECT_TRUE(log.empty());
  EXPECT_EQ(sim.pending(), 1u);
  sim.run();
  EXPECT_EQ(log, std::vector<int>{0});
  EXPECT_EQ(sim.now(), 10_ms);
}

// ---- Differential test against a reference model ------------------------------------
//
// The driver below runs the same random program against the real Simulator and against
// a reference model that is the contract restated in the most obvious way (a std::map
// keyed by (time, level, insertion sequence) holds the pending set). Events are named by
// dense ids in scheduling order. What an event's handler does when it runs (schedule
// children, cancel some other event or itself, query is_pending, stop the run) is derived
// from (seed, id) alone, so both kernels see the same script as long as they agree.

// What the driver needs from a kernel.
class Kernel {
 public:
  virtual ~Kernel() = default;
  virtual std::int64_t now() const = 0;
  // Schedule event `id` (== number of ids handed out so far); throws SchedulingError if
  // the time is before now(). When it runs, the kernel calls on_run(id).
  virtual void schedule_at(std::int64_t t, Level level, int id) = 0;
  virtual void schedule_in(std::int64_t delay, Level level, int id) = 0;
  virtual bool cancel(int id) = 0;
  virtual bool is_pending(int id) const = 0;
  virtual bool step() = 0;
  virtual void run_until(std::int64_t t) = 0;
  virtual void run() = 0;
  virtual void stop() = 0;
  virtual std::size_t pending() const = 0;
  std::function<void(int)> on_run;
};

class RealKernel final : public Kernel {
  // The event handler: 16 bytes, well within kHandlerCapacity.
  auto handler(int id) {
    return [this, id] { on_run(id); };
  }

 public:
  // sequence_space 0: a default Simulator. With parks > 0, three events in five are
  // scheduled into one of that many parks (schedule_parked), which must not change the
  // order.
  explicit RealKernel(std::uint64_t sequence_space, int parks = 0)
      : owned_(sequence_space == 0 ? std::make_unique<Simulator>()
                                   : make_simulator_with_sequence_space(sequence_space)),
        sim_(*owned_) {
    for (int i = 0; i < parks; ++i) parks_.push_back(sim_.make_park());
  }
  std::int64_t now() const override { return sim_.now().count_ns(); }
  // Varies the API path by id: plain lambda or a Handler object; explicit or default
  // priority for normal-level events; parked or not.
  void schedule_at(std::int64_t t, Level level, int id) override {
    const Time at = Time::ns(t);
    if (!parks_.empty() && id % 5 < 3) {
      const ParkId park = parks_[static_cast<std::size_t>(id) % parks_.size()];
      if (id % 2 == 0) {
        Handler h = handler(id);
        add(sim_.schedule_parked(park, at, Priority{level}, std::move(h)));
      } else {
        add(sim_.schedule_parked(park, at, Priority{level}, handler(id)));
      }
    } else if (id % 3 == 0) {
      Handler h = handler(id);
      add(sim_.schedule_at(at, Priority{level}, std::move(h)));
    } else if (level == kNormal && id % 2 == 0) {
      add(sim_.schedule_at(at, handler(id)));
    } else {
      add(sim_.schedule_at(at, Priority{level}, handler(id)));
    }
  }
  void schedule_in(std::int64_t delay, Level level, int id) override {
    const Time d = Time::ns(delay);
    if (!parks_.empty() && id % 5 < 3) {
      schedule_at(now() + delay, level, id);
    } else if (id % 3 == 1) {
      Handler h = handler(id);
      add(sim_.schedule(d, Priority{level}, std::move(h)));
    } else if (level == kNormal && id % 2 == 0) {
      add(sim_.schedule(d, handler(id)));
    } else {
      add(sim_.schedule(d, Priority{level}, handler(id)));
    }
  }
  bool cancel(int id) override { return sim_.cancel(handles_.at(id)); }
  bool is_pending(int id) const override { return sim_.is_pending(handles_.at(id)); }
  bool step() override { return sim_.step(); }
  void run_until(std::int64_t t) override { sim_.run_until(Time::ns(t)); }
  void run() override { sim_.run(); }
  void stop() override { sim_.stop(); }
  std::size_t pending() const override { return sim_.pending(); }
  const Simulator& sim() const { return sim_; }

 private:
  void add(EventId h) { handles_.push_back(h); }
  std::unique_ptr<Simulator> owned_;
  Simulator& sim_;
  std::vector<EventId> handles_;
  std::vector<ParkId> parks_;
};

class ModelKernel final : public Kernel {
 public:
  std::int64_t now() const override { return now_; }
  void schedule_at(std::int64_t t, Level level, int id) override {
    if (t < now_) throw SchedulingError("model: in the past");
    const Key k{t, level, seq_++};
    queue_.emplace(k, id);
    if (static_cast<std::size_t>(id) != key_of_.size()) throw std::logic_error("model: id gap");
    key_of_.push_back(k);
  }
  void schedule_in(std::int64_t delay, Level level, int id) override {
    schedule_at(now_ + delay, level, id);
  }
  bool cancel(int id) override {
    std::optional<Key>& k = key_of_.at(id);
    if (!k) return false;
    queue_.erase(*k);
    k.reset();
    return true;
  }
  bool is_pending(int id) const override { return key_of_.at(id).has_value(); }
  bool step() override {
    if (queue_.empty()) return false;
    const auto [k, id] = *queue_.begin();
    queue_.erase(queue_.begin());
    key_of_[id].reset();
    now_ = std::get<0>(k);
    on_run(id);
    return true;
  }
  void run_until(std::int64_t t) override {
    if (t < now_) throw SchedulingError("model: run_until in the past");
    stopped_ = false;
    while (!stopped_ && !queue_.empty() && std::get<0>(queue_.begin()->first) <= t) step();
    if (!stopped_) now_ = t;
  }
  void run() override {
    stopped_ = false;
    while (!stopped_ && step()) {
    }
  }
  void stop() override { stopped_ = true; }
  std::size_t pending() const override { return queue_.size(); }

 private:
  using Key = std::tuple<std::int64_t, Level, std::uint64_t>;
  std::int64_t now_ = 0;
  std::uint64_t seq_ = 0;
  bool stopped_ = false;
  std::map<Key, int> queue_;
  std::vector<std::optional<Key>> key_of_;  // per id; empty once run or cancelled
};

// Cheap deterministic generator (SplitMix64) for scripts and the driver's program.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t below(std::uint64_t n) { return next() % n; }
  bool chance(int percent) { return below(100) < static_cast<std::uint64_t>(percent); }
};

// Delays: many zeros and tiny values (heavy ties), some spread, a few long ones.
std::int64_t draw_delay(Rng& r) {
  const auto k = r.below(100);
  if (k < 30) return 0;
  if (k < 60) return static_cast<std::int64_t>(r.below(3));
  if (k < 90) return static_cast<std::int64_t>(r.below(100));
  return static_cast<std::int64_t>(r.below(20'000));
}

Level draw_level(Rng& r) {
  constexpr Level levels[] = {kFirst,  just_before_normal.level, kNormal, kNormal,
                              kNormal, just_after_normal.level,  kLast};
  return levels[r.below(std::size(levels))];
}

class Driver {
 public:
  struct Executed {
    int id;
    std::int64_t t;
    bool operator==(const Executed&) const = default;
  };

  Driver(Kernel& k, std::uint64_t seed) : k_(k), seed_(seed) {
    k_.on_run = [this](int id) { on_run(id); };
  }

  Kernel& kernel() { return k_; }
  int ids() const { return next_id_; }
  const std::vector<Executed>& executed() const { return executed_; }
  const std::vector<std::int64_t>& observations() const { return observations_; }
  std::uint64_t successful_cancels() const { return successful_cancels_; }
  std::uint64_t failed_cancels() const { return failed_cancels_; }

  void schedule_in(std::int64_t delay, Level level) {
    k_.schedule_in(delay, level, next_id_);  // delay >= 0: never throws
    ++next_id_;
  }
  void schedule_at(std::int64_t t, Level level) {
    try {
      k_.schedule_at(t, level, next_id_);
      ++next_id_;
      observe(1);
    } catch (const SchedulingError&) {
      observe(-1);
    }
  }
  void cancel(int id) {
    const bool ok = k_.cancel(id);
    (ok ? successful_cancels_ : failed_cancels_)++;
    observe(ok ? 1 : 0);
  }
  void is_pending(int id) { observe(k_.is_pending(id) ? 1 : 0); }
  void step() { observe(k_.step() ? 1 : 0); }
  void run_until(std::int64_t t) {
    try {
      k_.run_until(t);
      observe(2);
    } catch (const SchedulingError&) {
      observe(-2);
    }
  }
  void run() { k_.run(); }
  // When event `id` runs it cancels every event in [lo, hi).
  void make_mass_canceller(int id, int lo, int hi) { mass_cancel_[id] = {lo, hi}; }

  // A random id, biased towards recent ones (more likely to be live).
  int pick(Rng& r) const {
    if (next_id_ == 0) return -1;
    if (r.chance(50)) {
      const int window = std::min(next_id_, 48);
      return next_id_ - 1 - static_cast<int>(r.below(window));
    }
    return static_cast<int>(r.below(next_id_));
  }

 private:
  void observe(std::int64_t v) { observations_.push_back(v); }

  void on_run(int id) {
    executed_.push_back({id, k_.now()});
    Rng r{seed_ * 0x2545F4914F6CDD1Dull ^ static_cast<std::uint64_t>(id)};
    r.next();
    const auto kids = r.below(100);
    const int children = kids < 50 ? 0 : kids < 82 ? 1 : 2;
    for (int c = 0; c < children; ++c) {
      const std::int64_t d = draw_delay(r);
      const Level level = draw_level(r);
      if (r.chance(10)) {
        schedule_at(k_.now() + d, level);
      } else {
        schedule_in(d, level);
      }
    }
    if (r.chance(25)) cancel(pick(r));
    if (r.chance(5)) cancel(id);  // yourself: must be a no-op
    if (r.chance(5)) is_pending(pick(r));
    if (r.chance(3)) is_pending(id);
    if (r.chance(1)) k_.stop();
    if (const auto it = mass_cancel_.find(id); it != mass_cancel_.end()) {
      for (int i = it->second.first; i < it->second.second; ++i) cancel(i);
    }
  }

  Kernel& k_;
  std::uint64_t seed_;
  int next_id_ = 0;
  std::vector<Executed> executed_;
  std::vector<std::int64_t> observations_;
  std::map<int, std::pair<int, int>> mass_cancel_;
  std::uint64_t successful_cancels_ = 0;
  std::uint64_t failed_cancels_ = 0;
};

::testing::AssertionResult agree(const Driver& a, const Driver& b, Kernel& ka, Kernel& kb,
                                 std::size_t& checked_exec, std::size_t& checked_obs) {
  if (a.executed().size() != b.executed().size()) {
    return ::testing::AssertionFailure() << "executed " << a.executed().size() << " events vs "
                                         << b.executed().size() << " in the model";
  }
  for (; checked_exec < a.executed().size(); ++checked_exec) {
    const auto& x = a.executed()[checked_exec];
    const auto& y = b.executed()[checked_exec];
    if (!(x == y)) {
      return ::testing::AssertionFailure()
             << "event #" << checked_exec << ": ran id " << x.id << " at " << x.t
             << " ns, model ran id " << y.id << " at " << y.t << " ns";
    }
  }
  if (a.observations().size() != b.observations().size()) {
    return ::testing::AssertionFailure() << "observation counts differ";
  }
  for (; checked_obs < a.observations().size(); ++checked_obs) {
    if (a.observations()[checked_obs] != b.observations()[checked_obs]) {
      return ::testing::AssertionFailure()
             << "observation #" << checked_obs << ": " << a.observations()[checked_obs]
             << " vs model " << b.observations()[checked_obs]
             << " (0/1: cancel, is_pending or step result; +-1: schedule_at ok/threw; +-2: "
                "run_until ok/threw)";
    }
  }
  if (a.ids() != b.ids()) return ::testing::AssertionFailure() << "id counts differ";
  if (ka.now() != kb.now()) {
    return ::testing::AssertionFailure() << "now " << ka.now() << " vs model " << kb.now();
  }
  if (ka.pending() != kb.pending()) {
    return ::testing::AssertionFailure()
           << "pending " << ka.pending() << " vs model " << kb.pending();
  }
  return ::testing::AssertionSuccess();
}

struct DifferentialCase {
  std::uint64_t seed;
  int operations;
  // 0: the default Simulator. Otherwise a Simulator whose insertion sequence wraps after
  // this many values (renumbering the queue), where the kernel offers that hook.
  std::uint64_t sequence_space;
  // Keep the queue short (no bursts, more stepping): with a tiny sequence space this
  // makes the kernel renumber every few dozen events.
  bool small_queue;
  // Parks the real kernel schedules most events into (0: none).
  int parks = 0;
};

void PrintTo(const DifferentialCase& c, std::ostream* os) {
  *os << "{seed " << c.seed << ", " << c.operations << " operations, sequence space "
      << c.sequence_space << (c.small_queue ? ", small queue" : "") << ", " << c.parks << " parks}";
}

std::string case_name(const ::testing::TestParamInfo<DifferentialCase>& info) {
  std::string name = "seed" + std::to_string(info.param.seed);
  if (info.param.sequence_space != 0) {
    name += "_sequence_space" + std::to_string(info.param.sequence_space);
  }
  if (info.param.parks != 0) name += "_parks" + std::to_string(info.param.parks);
  return name;
}

class SimulatorDifferential : public ::testing::TestWithParam<DifferentialCase> {};

TEST_P(SimulatorDifferential, MatchesReferenceModelOverLongRandomPrograms) {
  const DifferentialCase c = GetParam();
  const std::uint64_t seed = c.seed;
  if (c.sequence_space != 0 && !make_simulator_with_sequence_space(c.sequence_space)) {
    GTEST_SKIP() << "this Simulator has no sequence-space test hook";
  }
  RealKernel real(c.sequence_space, c.parks);
  ModelKernel model;
  Driver a(real, seed);
  Driver b(model, seed);
  Rng r{seed};
  std::size_t checked_exec = 0;
  std::size_t checked_obs = 0;
  std::size_t max_pending = 0;

  // Apply one operation to both drivers.
  auto both = [&](auto&& op) {
    op(a);
    op(b);
  };

  for (int op = 0; op < c.operations; ++op) {
    // Phases of 4000 operations: build-up (queue grows into the thousands), balanced,
    // drain-heavy. A small-queue run is always drain-heavy.
    const int phase = c.small_queue ? 2 : (op / 4'000) % 3;
    const int schedule_w = phase == 0 ? 50 : phase == 1 ? 38 : 25;
    const int step_w = phase == 0 ? 8 : phase == 1 ? 22 : 30;
    const int run_until_w = phase == 0 ? 4 : 14;
    const std::int64_t now = real.now();
    const std::uint64_t k = r.below(100);
    std::uint64_t edge = static_cast<std::uint64_t>(schedule_w);

    if (!c.small_queue && op % 50'000 == 25'000) {
      // Burst: thousands of events, then most of them cancelled (by the driver or by a
      // handler that runs next), which drives the kernel through compaction.
      const int lo = a.ids();
      std::vector<std::pair<std::int64_t, Level>> burst;
      for (int i = 0; i < 6'000; ++i) {
        burst.emplace_back(static_cast<std::int64_t>(r.below(5'000)), draw_level(r));
      }
      both([&](Driver& d) {
        for (const auto& [delay, level] : burst) d.schedule_in(delay, level);
      });
      const int hi = a.ids();
      if ((op / 50'000) % 2 == 0) {
        std::vector<int> victims;
        for (int i = lo; i < hi; ++i) {
          if (r.below(6) != 0) victims.push_back(i);
        }
        both([&](Driver& d) {
          for (const int v : victims) d.cancel(v);
        });
      } else {
        both([&](Driver& d) {
          d.make_mass_canceller(d.ids(), lo + 500, hi);
          d.schedule_in(0, kFirst);
        });
      }
    } else if (k < edge) {
      const std::int64_t d = draw_delay(r);
      const Level level = draw_level(r);
      both([&](Driver& dr) { dr.schedule_in(d, level); });
    } else if (k < (edge += 3)) {
      const std::int64_t t = now + static_cast<std::int64_t>(r.below(11)) - 5;
      const Level level = draw_level(r);
      both([&](Driver& dr) { dr.schedule_at(t, level); });
    } else if (k < (edge += 15)) {
      const int id = a.pick(r);
      if (id >= 0) both([&](Driver& dr) { dr.cancel(id); });
    } else if (k < (edge += 4)) {
      const int id = a.pick(r);
      if (id >= 0) both([&](Driver& dr) { dr.is_pending(id); });
    } else if (k < (edge += static_cast<std::uint64_t>(step_w))) {
      both([&](Driver& dr) { dr.step(); });
    } else if (k < (edge += static_cast<std::uint64_t>(run_until_w))) {
      const auto h = r.below(100);
      const std::int64_t horizon = h < 20   ? 0
                                   : h < 60 ? static_cast<std::int64_t>(r.below(10))
                                   : h < 90 ? static_cast<std::int64_t>(r.below(1'000))
                                            : static_cast<std::int64_t>(r.below(100'000));
      both([&](Driver& dr) { dr.run_until(now + horizon); });
    } else if (k < (edge += 1)) {
      const std::int64_t t = now - 1 - static_cast<std::int64_t>(r.below(5));
      both([&](Driver& dr) { dr.run_until(t); });  // in the past unless now is tiny
    } else if (k < (edge += 1) && phase == 2) {
      both([&](Driver& dr) { dr.run(); });
    }
    max_pending = std::max(max_pending, real.pending());
    ASSERT_TRUE(agree(a, b, real, model, checked_exec, checked_obs))
        << "seed " << seed << ", after operation " << op;
  }
  // Sample is_pending over the whole id range, then drain.
  for (int i = 0; i < a.ids(); i += 7) {
    ASSERT_EQ(real.is_pending(i), model.is_pending(i)) << "id " << i;
  }
  // Drain (handlers may stop() a run, so keep running until nothing is left).
  for (int rounds = 0; model.pending() > 0 && rounds < 100'000; ++rounds) {
    both([](Driver& d) { d.run(); });
    ASSERT_TRUE(agree(a, b, real, model, checked_exec, checked_obs)) << "seed " << seed << " drain";
  }
  EXPECT_EQ(real.pending(), 0u);
  EXPECT_EQ(real.sim().stats().executed, a.executed().size());
  EXPECT_EQ(real.sim().stats().scheduled, static_cast<std::uint64_t>(a.ids()));
  EXPECT_EQ(real.sim().stats().cancelled, a.successful_cancels());

  // Guard against a vacuous run: the program must have exercised what it claims to.
  const auto ops = static_cast<std::uint64_t>(c.operations);
  EXPECT_GT(a.executed().size(), ops / 2);
  EXPECT_GT(a.successful_cancels(), ops / (c.small_queue ? 200 : 20));
  EXPECT_GT(a.failed_cancels(), ops / 20);
  if (c.small_queue) {
    EXPECT_GT(static_cast<std::uint64_t>(a.ids()), 50 * c.sequence_space);  // many wraps
  } else {
    EXPECT_GT(max_pending, 6'000u);
  }
}

INSTANTIATE_TEST_SUITE_P(FixedSeeds, SimulatorDifferential,
                         ::testing::Values(DifferentialCase{1, 200'000, 0, false},
                                           DifferentialCase{2, 200'000, 0, false},
                                           DifferentialCase{0xDEADBEEF, 200'000, 0, false},
                                           DifferentialCase{11, 60'000, 64, true},
                                           DifferentialCase{12, 60'000, 256, true},
                                           DifferentialCase{3, 200'000, 0, false, 1},
                                           DifferentialCase{4, 200'000, 0, false, 3},
                                           DifferentialCase{13, 60'000, 64, true, 1},
                                           DifferentialCase{14, 60'000, 256, true, 2}),
                         case_name);

}  // namespace
}  // namespace gremlins::des
