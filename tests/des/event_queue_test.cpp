#include "des/event_queue.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace gremlins::des::detail {
namespace {

// ---- Entry layout -------------------------------------------------------------------
//
// The queue's contract is the order (time, priority level, insertion sequence); how an
// entry packs those (and the slot it names) is an implementation detail that has changed
// (a 24-byte {time_ns, key = level << 48 | seq, slot} and a 16-byte {time_ns, word} with
// accessors). The tests build and read entries only through these helpers, and use only
// values every layout can hold: times >= 0, levels < 256, sequences < 2^30, slots < 2^26.

template <class E = QueueEntry>
E entry(std::int64_t t, std::uint8_t level, std::uint32_t seq, std::uint32_t slot) {
  if constexpr (requires { E::make(t, level, seq, slot); }) {
    return E::make(t, level, seq, slot);
  } else {
    return E{t, (std::uint64_t{level} << 48) | seq, slot};
  }
}
template <class E>
std::int64_t time_of(const E& e) {
  if constexpr (requires { e.time(); }) {
    return e.time();
  } else {
    return e.time_ns;
  }
}
template <class E>
std::uint32_t level_of(const E& e) {
  if constexpr (requires { e.level(); }) {
    return e.level();
  } else {
    return static_cast<std::uint32_t>(e.key >> 48);
  }
}
template <class E>
std::uint64_t sequence_of(const E& e) {
  if constexpr (requires { e.sequence(); }) {
    return e.sequence();
  } else {
    return e.key & ((std::uint64_t{1} << 48) - 1);
  }
}
template <class E>
std::uint32_t slot_of(const E& e) {
  if constexpr (requires { e.slot(); }) {
    return e.slot();
  } else {
    return e.slot;
  }
}

// (time, level, sequence, slot): sorting these tuples is the contract's order.
using Tuple = std::tuple<std::int64_t, std::uint32_t, std::uint64_t, std::uint32_t>;
Tuple as_tuple(const QueueEntry& e) {
  return {time_of(e), level_of(e), sequence_of(e), slot_of(e)};
}

constexpr std::uint32_t kMaxSlot = (1u << 26) - 1;

// ---- Naive oracle -------------------------------------------------------------------
//
// One contract, run against every implementation of the pending-event set: the real
// queue and a naive oracle (an unsorted vector whose top is found by linear scan). The
// randomised tests additionally check each of them against a third, independent model (a
// std::set of tuples), so a bug in the naive oracle cannot hide a bug in the queue.
class NaiveQueue {
 public:
  bool empty() const { return v_.empty(); }
  std::size_t size() const { return v_.size(); }
  const QueueEntry& top() const { return v_[min_index()]; }
  void reserve(std::size_t n) { v_.reserve(n); }
  void push(const QueueEntry& e) { v_.push_back(e); }
  void pop() { v_.erase(v_.begin() + static_cast<std::ptrdiff_t>(min_index())); }
  template <class Pred>
  void remove_if(Pred drop) {
    std::vector<QueueEntry> kept;
    for (const QueueEntry& e : v_) {
      if (!drop(e)) kept.push_back(e);
    }
    v_ = std::move(kept);
  }

 private:
  std::size_t min_index() const {
    std::size_t best = 0;
    for (std::size_t i = 1; i < v_.size(); ++i) {
      if (earlier(v_[i], v_[best])) best = i;
    }
    return best;
  }
  std::vector<QueueEntry> v_;
};

template <class Q>
std::vector<Tuple> drain(Q& q) {
  std::vector<Tuple> out;
  while (!q.empty()) {
    out.push_back(as_tuple(q.top()));
    q.pop();
  }
  return out;
}

template <class Q>
class EventQueueContract : public ::testing::Test {};

using Implementations = ::testing::Types<EventQueue, NaiveQueue>;
class ImplementationNames {
 public:
  template <class T>
  static std::string GetName(int) {
    if constexpr (std::is_same_v<T, EventQueue>) return "EventQueue";
    return "NaiveQueue";
  }
};
TYPED_TEST_SUITE(EventQueueContract, Implementations, ImplementationNames);

TYPED_TEST(EventQueueContract, StartsEmpty) {
  TypeParam q;
  EXPECT_TRUE(q.empty());
  EXPECT_EQ(q.size(), 0u);
  q.reserve(100);
  EXPECT_TRUE(q.empty());
}

TYPED_TEST(EventQueueContract, PushAndPopTrackSize) {
  TypeParam q;
  q.push(entry(5, 0, 0, 0));
  q.push(entry(3, 0, 1, 1));
  EXPECT_FALSE(q.empty());
  EXPECT_EQ(q.size(), 2u);
  EXPECT_EQ(slot_of(q.top()), 1u);
  q.pop();
  EXPECT_EQ(q.size(), 1u);
  EXPECT_EQ(slot_of(q.top()), 0u);
  q.pop();
  EXPECT_TRUE(q.empty());
}

TYPED_TEST(EventQueueContract, PopsInTimeOrderRegardlessOfPushOrder) {
  TypeParam q;
  std::vector<std::int64_t> times;
  for (std::int64_t t = 0; t < 250; ++t) times.push_back(t * 7);
  std::mt19937_64 rng(11);
  std::shuffle(times.begin(), times.end(), rng);
  std::uint32_t slot = 0;
  for (const std::int64_t t : times) {
    q.push(entry(t, 0x80, slot, slot));
    ++slot;
  }
  std::vector<std::int64_t> popped;
  while (!q.empty()) {
    popped.push_back(time_of(q.top()));
    q.pop();
  }
  std::sort(times.begin(), times.end());
  EXPECT_EQ(popped, times);
}

TYPED_TEST(EventQueueContract, EqualTimesAreOrderedByPriorityThenSequence) {
  TypeParam q;
  // Pushed out of order; all but one at the same time.
  q.push(entry(10, 0xFF, 0, 0));
  q.push(entry(10, 0x80, 3, 1));
  q.push(entry(10, 0x00, 5, 2));
  q.push(entry(10, 0x80, 1, 3));
  q.push(entry(9, 0xFF, 9, 4));  // an earlier time beats any priority
  q.push(entry(10, 0x00, 4, 5));
  q.push(entry(10, 0x7F, 8, 6));
  std::vector<std::uint32_t> slots;
  while (!q.empty()) {
    slots.push_back(slot_of(q.top()));
    q.pop();
  }
  EXPECT_EQ(slots, (std::vector<std::uint32_t>{4, 5, 2, 6, 3, 1, 0}));
}

TYPED_TEST(EventQueueContract, SlotNeverDecidesTheOrder) {
  TypeParam q;
  // Same time and level; the sequence alone decides, whatever the slots are.
  q.push(entry(1, 0x80, 2, 0));
  q.push(entry(1, 0x80, 1, kMaxSlot));
  q.push(entry(1, 0x80, 0, 5));
  EXPECT_EQ(slot_of(q.top()), 5u);
  q.pop();
  EXPECT_EQ(slot_of(q.top()), kMaxSlot);
  q.pop();
  EXPECT_EQ(slot_of(q.top()), 0u);
}

TYPED_TEST(EventQueueContract, RemoveIfDropsExactlyTheMatchingEntriesAndKeepsOrder) {
  TypeParam q;
  std::vector<Tuple> kept;
  std::mt19937_64 rng(5);
  for (std::uint32_t i = 0; i < 1000; ++i) {
    const QueueEntry e = entry(static_cast<std::int64_t>(rng() % 50), 0x80, i, i);
    q.push(e);
    if (i % 3 != 0) kept.push_back(as_tuple(e));
  }
  q.remove_if([](const QueueEntry& e) { return slot_of(e) % 3 == 0; });
  EXPECT_EQ(q.size(), kept.size());
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(drain(q), kept);
}

TYPED_TEST(EventQueueContract, RemoveIfCallsThePredicateOncePerEntry) {
  // The kernel's compaction releases a slot inside the predicate, so a second call on
  // the same entry would corrupt its free list. Spread over a wide time range so that a
  // tiered queue holds entries in every tier.
  TypeParam q;
  constexpr std::uint32_t n = 9'000;
  std::mt19937_64 rng(8);
  for (std::uint32_t i = 0; i < n; ++i) {
    q.push(entry(static_cast<std::int64_t>(rng() % 1'000'000), 0, i, i));
  }
  for (int i = 0; i < 100; ++i) q.pop();  // let the queue set up its tiers
  std::vector<int> calls(n, 0);
  q.remove_if([&calls](const QueueEntry& e) {
    ++calls[slot_of(e)];
    return slot_of(e) % 2 == 0;
  });
  int called = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    ASSERT_LE(calls[i], 1) << "slot " << i;
    called += calls[i];
  }
  EXPECT_EQ(called, static_cast<int>(n) - 100);
}

TYPED_TEST(EventQueueContract, RemoveIfAllAndNoneAndOnEmpty) {
  TypeParam q;
  q.remove_if([](const QueueEntry&) { return true; });
  EXPECT_TRUE(q.empty());
  for (std::uint32_t i = 0; i < 100; ++i) q.push(entry(std::int64_t{100 - i}, 0, i, i));
  q.remove_if([](const QueueEntry&) { return false; });
  EXPECT_EQ(q.size(), 100u);
  EXPECT_EQ(time_of(q.top()), 1);
  q.remove_if([](const QueueEntry&) { return true; });
  EXPECT_TRUE(q.empty());
  q.push(entry(4, 0, 0, 7));  // still usable afterwards
  EXPECT_EQ(slot_of(q.top()), 7u);
}

TYPED_TEST(EventQueueContract, RemoveIfRestoresOrderForEverySmallSizeAndMask) {
  // Exhaustive over sizes 0..12 and all 2^n masks: covers every boundary of a heapify
  // loop (last parent, partial last child group).
  for (std::uint32_t n = 0; n <= 12; ++n) {
    for (std::uint32_t mask = 0; mask < (1u << n); ++mask) {
      TypeParam q;
      std::vector<Tuple> kept;
      for (std::uint32_t i = 0; i < n; ++i) {
        // Descending times so the heap is far from its sorted layout.
        const QueueEntry e = entry(static_cast<std::int64_t>((n - i) / 2), 0, i, i);
        q.push(e);
        if (!(mask & (1u << i))) kept.push_back(as_tuple(e));
      }
      q.remove_if([mask](const QueueEntry& e) { return (mask & (1u << slot_of(e))) != 0; });
      std::sort(kept.begin(), kept.end());
      ASSERT_EQ(drain(q), kept) << "n=" << n << " mask=" << mask;
    }
  }
}

TYPED_TEST(EventQueueContract, DuplicateTimeLevelAndSequenceStillComeOutInOrder) {
  // The kernel never has two pending entries with the same sequence, but the queue must
  // still keep its order with them: (time, level, sequence) non-decreasing and every
  // pushed slot popped exactly once.
  TypeParam q;
  std::mt19937_64 rng(3);
  std::multiset<std::uint32_t> pushed;
  for (std::uint32_t i = 0; i < 3000; ++i) {
    q.push(
        entry(static_cast<std::int64_t>(rng() % 4), 0, static_cast<std::uint32_t>(rng() % 3), i));
    pushed.insert(i);
  }
  q.remove_if([](const QueueEntry& e) { return slot_of(e) % 5 == 0; });
  for (std::uint32_t i = 0; i < 3000; i += 5) pushed.erase(i);
  std::multiset<std::uint32_t> popped;
  std::tuple<std::int64_t, std::uint32_t, std::uint64_t> prev{-1, 0, 0};
  while (!q.empty()) {
    const auto& e = q.top();
    const std::tuple<std::int64_t, std::uint32_t, std::uint64_t> cur{time_of(e), level_of(e),
                                                                     sequence_of(e)};
    ASSERT_LE(prev, cur);
    prev = cur;
    popped.insert(slot_of(e));
    q.pop();
  }
  EXPECT_EQ(popped, pushed);
}

// Long randomised sequences of push/pop/remove_if checked after every operation against
// a std::set of tuples. Times come from a tiny range most of the time (heavy ties on the
// time, broken by level and sequence), sometimes from a wider or a huge range; the push
// probability alternates between phases so that the queue grows to several hundred
// entries and drains back to empty many times.
template <class Q>
void run_randomised(std::uint64_t seed, int operations) {
  std::mt19937_64 rng(seed);
  Q q;
  std::set<Tuple> model;
  std::uint32_t seq = 0;
  constexpr std::uint8_t levels[] = {0x00, 0x7F, 0x80, 0x81, 0xFF};
  std::uniform_int_distribution<int> percent(0, 99);
  for (int op = 0; op < operations; ++op) {
    const bool growing = (op / 1500) % 2 == 0;
    const int r = percent(rng);
    const int push_below = growing ? 65 : 35;
    if (r < push_below || model.empty()) {
      std::int64_t t = 0;
      const int shape = percent(rng);
      if (shape < 70) {
        t = static_cast<std::int64_t>(rng() % 4);
      } else if (shape < 95) {
        t = static_cast<std::int64_t>(rng() % 1000);
      } else {
        t = static_cast<std::int64_t>(rng() >> 2);
      }
      const std::uint8_t level = levels[rng() % std::size(levels)];
      const auto slot = static_cast<std::uint32_t>(rng() & kMaxSlot);
      const QueueEntry e = entry(t, level, seq++, slot);
      q.push(e);
      model.insert(as_tuple(e));
    } else if (r < 98) {
      q.pop();
      model.erase(model.begin());
    } else {
      // Drop a random fraction (1/1 .. 1/8) of the entries, chosen by slot.
      const std::uint32_t modulus = 1 + static_cast<std::uint32_t>(rng() % 8);
      const std::uint32_t residue = static_cast<std::uint32_t>(rng() % modulus);
      q.remove_if([&](const QueueEntry& e) { return slot_of(e) % modulus == residue; });
      std::erase_if(model, [&](const Tuple& t) { return std::get<3>(t) % modulus == residue; });
    }
    ASSERT_EQ(q.size(), model.size()) << "seed " << seed << " op " << op;
    ASSERT_EQ(q.empty(), model.empty());
    if (!model.empty()) {
      ASSERT_EQ(as_tuple(q.top()), *model.begin()) << "seed " << seed << " op " << op;
    }
  }
  const std::vector<Tuple> rest(model.begin(), model.end());
  EXPECT_EQ(drain(q), rest);
}

TYPED_TEST(EventQueueContract, MatchesOrderedSetOverLongRandomSequences) {
  for (const std::uint64_t seed : {1ull, 2ull, 0xC0FFEEull}) {
    run_randomised<TypeParam>(seed, 30'000);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

// Direct differential run: the queue and the naive oracle fed the same operations must
// agree entry by entry. Only two times and two levels, so nearly everything ties on time
// and the order rests on level and sequence; sequences are unique, so there is exactly
// one right answer.
TEST(EventQueue, AgreesWithNaiveOracleUnderHeavyTies) {
  std::mt19937_64 rng(77);
  EventQueue queue;
  NaiveQueue naive;
  std::uint32_t seq = 0;
  for (int op = 0; op < 40'000; ++op) {
    const auto r = rng() % 100;
    if (r < 52 || naive.empty()) {
      const QueueEntry e = entry(static_cast<std::int64_t>(rng() % 2),
                                 static_cast<std::uint8_t>(rng() % 2), seq, seq & kMaxSlot);
      ++seq;
      queue.push(e);
      naive.push(e);
    } else if (r < 99) {
      queue.pop();
      naive.pop();
    } else {
      const std::uint64_t bit = rng() % 8;
      auto drop = [bit](const QueueEntry& e) { return ((slot_of(e) >> bit) & 1u) != 0; };
      queue.remove_if(drop);
      naive.remove_if(drop);
    }
    ASSERT_EQ(queue.size(), naive.size()) << "op " << op;
    if (!naive.empty()) {
      ASSERT_EQ(as_tuple(queue.top()), as_tuple(naive.top())) << "op " << op;
    }
  }
}

// Large queues, used the way the kernel uses them: the "clock" is the time of the last
// pop and most pushes are at or after it (zero and tiny delays for ties, long delays and
// rare huge ones for far-future events); a few land before the clock. Sizes reach about
// ten thousand, so a queue with internal tiers (a heap of the near future in front of
// buckets) is driven through all of them: refills, re-bucketing, removal in every tier.
TEST(EventQueue, MatchesOrderedSetWithLargeQueuesAndAMovingClock) {
  for (const std::uint64_t seed : {4ull, 5ull}) {
    std::mt19937_64 rng(seed);
    EventQueue q;
    std::set<Tuple> model;
    std::uint32_t seq = 0;
    std::int64_t clock = 0;
    std::size_t max_size = 0;
    constexpr int kOps = 120'000;
    for (int op = 0; op < kOps; ++op) {
      const int phase = (op / 20'000) % 3;  // grow, churn, drain
      const auto r = rng() % 100;
      const std::uint64_t push_below = phase == 0 ? 80 : phase == 1 ? 50 : 15;
      if (op % 7'919 == 7'918) {
        // Now and then drop a fraction of the entries (1/2 .. 1/5), in every tier.
        const std::uint32_t modulus = 2 + static_cast<std::uint32_t>(rng() % 4);
        q.remove_if([&](const QueueEntry& e) { return slot_of(e) % modulus == 0; });
        std::erase_if(model, [&](const Tuple& t) { return std::get<3>(t) % modulus == 0; });
      } else if (r < push_below || model.empty()) {
        const auto shape = rng() % 100;
        std::int64_t t = clock;
        if (shape < 25) {
          // same time as the clock
        } else if (shape < 50) {
          t += static_cast<std::int64_t>(rng() % 4);
        } else if (shape < 80) {
          t += static_cast<std::int64_t>(rng() % 100'000);
        } else if (shape < 97) {
          t += static_cast<std::int64_t>(rng() % 100'000'000);
        } else if (shape < 99) {
          t += static_cast<std::int64_t>(rng() % (std::int64_t{1} << 50));
        } else {
          t = static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(clock + 1));
        }
        const QueueEntry e =
            entry(t, static_cast<std::uint8_t>(rng() % 3 * 0x7F), seq, seq & kMaxSlot);
        ++seq;
        q.push(e);
        model.insert(as_tuple(e));
      } else {
        clock = std::get<0>(*model.begin());
        q.pop();
        model.erase(model.begin());
      }
      max_size = std::max(max_size, model.size());
      ASSERT_EQ(q.size(), model.size()) << "seed " << seed << " op " << op;
      if (!model.empty()) {
        ASSERT_EQ(as_tuple(q.top()), *model.begin()) << "seed " << seed << " op " << op;
      }
    }
    const std::vector<Tuple> rest(model.begin(), model.end());
    EXPECT_EQ(drain(q), rest);
    EXPECT_GT(max_size, 8'000u);  // the test did reach large sizes
  }
}

// Thousands of entries on few distinct times, the typical shape of a synchronous model
// (every robot's timer on the same slot edges): a tiered queue ends up with buckets one
// time unit wide, and pushes at "now" and "now + 1" land exactly on a tier boundary,
// where an entry must still queue behind the earlier-scheduled entries of its time.
TEST(EventQueue, KeepsFifoOnFewDistinctTimesAcrossTierBoundaries) {
  for (const std::uint64_t seed : {8ull, 9ull}) {
    std::mt19937_64 rng(seed);
    EventQueue q;
    std::set<Tuple> model;
    std::uint32_t seq = 0;
    auto push = [&](std::int64_t t) {
      const QueueEntry e =
          entry(t, static_cast<std::uint8_t>(rng() % 2 * 0x80), seq, seq & kMaxSlot);
      ++seq;
      q.push(e);
      model.insert(as_tuple(e));
    };
    // One entry at 0 first: popping it soon makes a tiered queue sort the other 12000
    // into its tiers. Then pops slightly outpace pushes, so the clock walks through all
    // the times.
    push(0);
    for (int i = 0; i < 12'000; ++i) push(static_cast<std::int64_t>(rng() % 100));
    std::int64_t clock = 0;
    std::int64_t max_clock = 0;
    for (int op = 0; op < 60'000 && !model.empty(); ++op) {
      const auto r = rng() % 100;
      if (r < 52) {
        clock = std::get<0>(*model.begin());
        q.pop();
        model.erase(model.begin());
      } else if (r < 96) {
        push(clock + static_cast<std::int64_t>(rng() % 3));
      } else {
        push(clock + static_cast<std::int64_t>(rng() % 200));
      }
      max_clock = std::max(max_clock, clock);
      ASSERT_EQ(q.size(), model.size()) << "seed " << seed << " op " << op;
      if (!model.empty()) {
        ASSERT_EQ(as_tuple(q.top()), *model.begin()) << "seed " << seed << " op " << op;
      }
    }
    const std::vector<Tuple> rest(model.begin(), model.end());
    EXPECT_EQ(drain(q), rest);
    EXPECT_GT(max_clock, 20);  // the clock did cross many distinct times
  }
}

// remove_if that empties the near future while far-future entries remain (in a tiered
// queue: the heap becomes empty, the buckets do not). top() must then be the earliest
// far-future entry.
TEST(EventQueue, RemoveIfOfTheWholeNearFutureKeepsTheFarFuture) {
  for (const std::int64_t far : {std::int64_t{200}, std::int64_t{1'000'000'000}}) {
    EventQueue q;
    std::set<Tuple> model;
    std::mt19937_64 rng(static_cast<std::uint64_t>(far));
    std::uint32_t seq = 0;
    for (int i = 0; i < 10'000; ++i) {
      const std::int64_t t = i % 2 == 0 ? static_cast<std::int64_t>(rng() % 100)
                                        : far + static_cast<std::int64_t>(rng() % 100'000);
      const QueueEntry e = entry(t, 0x80, seq, seq);
      ++seq;
      q.push(e);
      model.insert(as_tuple(e));
    }
    for (int i = 0; i < 10; ++i) {  // set up the tiers
      q.pop();
      model.erase(model.begin());
    }
    q.remove_if([far](const QueueEntry& e) { return time_of(e) < far; });
    std::erase_if(model, [far](const Tuple& t) { return std::get<0>(t) < far; });
    ASSERT_EQ(q.size(), model.size());
    ASSERT_FALSE(q.empty());
    EXPECT_EQ(as_tuple(q.top()), *model.begin());
    const std::vector<Tuple> rest(model.begin(), model.end());
    EXPECT_EQ(drain(q), rest);
  }
}

// A queue that sorts whole buckets at a time must get the exact order however an
// entry's position in its bucket relates to its key: here buckets hold hundreds to
// thousands of entries, pushed in random sequence order (not FIFO), with random levels,
// many equal times and times that differ by 1 ns, so that a partial sort on the high
// bits of the time (the counting sort) leaves every kind of inversion for the final pass.
TEST(EventQueue, DenseBucketsComeOutInExactOrder) {
  for (const std::uint64_t seed : {10ull, 11ull, 12ull}) {
    std::mt19937_64 rng(seed);
    EventQueue q;
    std::vector<Tuple> expected;
    constexpr std::uint32_t kN = 40'000;
    std::vector<std::uint32_t> seqs(kN);
    for (std::uint32_t i = 0; i < kN; ++i) seqs[i] = i;
    std::shuffle(seqs.begin(), seqs.end(), rng);
    for (std::uint32_t i = 0; i < kN; ++i) {
      const auto shape = rng() % 4;
      // Clustered times: few distinct values, adjacent nanoseconds, or a narrow window.
      const std::int64_t t = shape == 0   ? static_cast<std::int64_t>(rng() % 8) * 1'000
                             : shape == 1 ? 5'000 + static_cast<std::int64_t>(rng() % 64)
                             : shape == 2 ? static_cast<std::int64_t>(rng() % 1'000'000)
                                          : static_cast<std::int64_t>(rng() % 1'000'000'000);
      const QueueEntry e = entry(t, static_cast<std::uint8_t>(rng() % 4 * 0x40), seqs[i], i);
      q.push(e);
      expected.push_back(as_tuple(e));
    }
    std::sort(expected.begin(), expected.end());
    ASSERT_EQ(drain(q), expected) << "seed " << seed;
  }
}

// The hold model of the PHOLD benchmark: every pop pushes one entry at clock + lookahead
// + Exp(mean), so the pending set keeps its size and an exponential tail, and the buckets
// the clock reaches are much fuller than the average; with a few zero-delay pushes that
// land in the time the current run covers (the side heap). Checked against std::set.
TEST(EventQueue, HoldModelWithExponentialTailMatchesOrderedSet) {
  for (const std::size_t pending : {100u, 5'000u}) {
    std::mt19937_64 rng(pending);
    std::exponential_distribution<double> delay(1e-9);  // mean 1 s in ns
    EventQueue q;
    std::set<Tuple> model;
    std::uint32_t seq = 0;
    const auto push = [&](std::int64_t t) {
      const QueueEntry e = entry(t, 0x80, seq, seq & kMaxSlot);
      ++seq;
      q.push(e);
      model.insert(as_tuple(e));
    };
    for (std::size_t i = 0; i < pending; ++i) push(static_cast<std::int64_t>(delay(rng)));
    for (int op = 0; op < 200'000; ++op) {
      ASSERT_EQ(as_tuple(q.top()), *model.begin()) << "pending " << pending << " op " << op;
      const std::int64_t clock = std::get<0>(*model.begin());
      q.pop();
      model.erase(model.begin());
      if (op % 97 == 0) push(clock + static_cast<std::int64_t>(rng() % 1'000));
      push(clock + 100'000'000 + static_cast<std::int64_t>(delay(rng)));
      if (op % 101 == 0) {
        q.pop();
        model.erase(model.begin());
      }
    }
    const std::vector<Tuple> rest(model.begin(), model.end());
    EXPECT_EQ(drain(q), rest);
  }
}

// The start of most runs: a model schedules many events in random time order before the
// first pop. The very first entry alone shapes the first bucket, so most of the rest land
// before or after it; the queue must rebuild its tiers along the way and still give the
// exact order, also when pops and pushes then interleave.
TEST(EventQueue, FillInRandomOrderThenDrainMatchesSort) {
  for (const std::uint32_t n : {3'000u, 60'000u}) {
    std::mt19937_64 rng(n);
    std::exponential_distribution<double> delay(1e-9);
    EventQueue q;
    std::set<Tuple> model;
    for (std::uint32_t i = 0; i < n; ++i) {
      const QueueEntry e = entry(static_cast<std::int64_t>(delay(rng)), 0x80, i, i);
      q.push(e);
      model.insert(as_tuple(e));
    }
    ASSERT_EQ(q.size(), model.size());
    std::uint32_t seq = n;
    for (std::uint32_t i = 0; i < n; ++i) {
      ASSERT_EQ(as_tuple(q.top()), *model.begin()) << "n " << n << " pop " << i;
      const std::int64_t clock = std::get<0>(*model.begin());
      q.pop();
      model.erase(model.begin());
      if (i % 2 == 0) {
        const QueueEntry e =
            entry(clock + static_cast<std::int64_t>(delay(rng) / 64), 0x80, seq, seq & kMaxSlot);
        ++seq;
        q.push(e);
        model.insert(as_tuple(e));
      }
    }
    const std::vector<Tuple> rest(model.begin(), model.end());
    EXPECT_EQ(drain(q), rest);
  }
}

// One far-future entry (an end-of-run timer) beside a population whose times span a
// millisecond: buckets sized from the whole span alone would put everything in one
// bucket; and a thousand entries on one time with random priorities, pushed in random
// order (one crowded sub-bucket that must be sorted, not insertion-sorted). Checked
// against std::set after every operation.
// A queue beside std::set, fed the same entries with fresh sequences.
struct CheckedQueue {
  EventQueue q;
  std::set<Tuple> model;
  std::uint32_t seq = 0;
  void push(std::int64_t t, std::uint8_t level) {
    const QueueEntry e = entry(t, level, seq, seq & kMaxSlot);
    ++seq;
    q.push(e);
    model.insert(as_tuple(e));
  }
  // Pops both and returns the popped time, or -1 if the queue's front was not the set's.
  std::int64_t pop() {
    const bool same = as_tuple(q.top()) == *model.begin();
    const std::int64_t clock = std::get<0>(*model.begin());
    q.pop();
    model.erase(model.begin());
    return same ? clock : -1;
  }
  void expect_rest() {
    const std::vector<Tuple> rest(model.begin(), model.end());
    EXPECT_EQ(drain(q), rest);
  }
};

TEST(EventQueue, FarOutlierAndCrowdedPriorityTiesMatchOrderedSet) {
  std::mt19937_64 rng(21);
  CheckedQueue c;
  const auto push = [&](std::int64_t t, std::uint8_t level) { c.push(t, level); };
  push(std::int64_t{1} << 55, 0x80);
  for (int i = 0; i < 20'000; ++i) push(static_cast<std::int64_t>(rng() % 1'000'000), 0x80);
  for (int op = 0; op < 100'000; ++op) {
    const std::int64_t clock = c.pop();
    ASSERT_GE(clock, 0) << "op " << op;
    if (op % 25'000 == 0) {
      for (int k = 0; k < 1'000; ++k) {
        push(clock + 500'000, static_cast<std::uint8_t>(rng() % 256));
      }
    }
    push(clock + static_cast<std::int64_t>(rng() % 1'000'000), 0x80);
  }
  c.expect_rest();
}

// A thousand receivers' events within one packet: a large population spread over
// seconds, and bursts of pushes into the current bucket's own time (a few microseconds
// ahead of the clock, random priorities), with pops between. The side heap then outgrows
// its share while the run and it hold few of the entries, and is merged into the run
// (side_merges); the order must stay exact, checked against std::set after every
// operation.
TEST(EventQueue, BurstsIntoTheCurrentBucketAreMergedInExactOrder) {
  std::mt19937_64 rng(27);
  CheckedQueue c;
  const auto push = [&](std::int64_t t, std::uint8_t level) { c.push(t, level); };
  for (int i = 0; i < 4'000; ++i) push(static_cast<std::int64_t>(rng() % 4'000'000'000), 0x80);
  for (int op = 0; op < 60'000; ++op) {
    const std::int64_t clock = c.pop();
    ASSERT_GE(clock, 0) << "op " << op;
    if (op % 500 == 0) {
      for (int k = 0; k < 1'000; ++k)
        push(clock + static_cast<std::int64_t>(rng() % 5'000),
             static_cast<std::uint8_t>(rng() % 4));
    }
    push(clock + static_cast<std::int64_t>(rng() % 4'000'000'000), 0x80);
  }
  EXPECT_GT(c.q.side_merges(), 10u);
  c.expect_rest();
}

// The same with each burst at one instant or two (equal times, random priorities): the
// merge's counting sort then sees one crowded sub-bucket, or a span of one nanosecond.
TEST(EventQueue, BurstsAtOneInstantAreMergedInExactOrder) {
  std::mt19937_64 rng(28);
  CheckedQueue c;
  for (int i = 0; i < 4'000; ++i) c.push(static_cast<std::int64_t>(rng() % 4'000'000'000), 0x80);
  for (int op = 0; op < 30'000; ++op) {
    const std::int64_t clock = c.pop();
    ASSERT_GE(clock, 0) << "op " << op;
    if (op % 500 == 0) {
      const std::int64_t at = clock + static_cast<std::int64_t>(rng() % 3);
      for (int k = 0; k < 1'000; ++k)
        c.push(at + static_cast<std::int64_t>((op / 500) % 2 == 0 ? 0 : rng() % 2),
               static_cast<std::uint8_t>(rng() % 4));
    }
    c.push(clock + static_cast<std::int64_t>(rng() % 4'000'000'000), 0x80);
  }
  EXPECT_GT(c.q.side_merges(), 10u);
  c.expect_rest();
}

// Times at both ends of the range (0 and near 2^63) in one queue: the bucket width then
// spans most of the clock's range, and no shift or offset may overflow.
TEST(EventQueue, TimesAcrossTheWholeClockRange) {
  EventQueue q;
  std::vector<Tuple> expected;
  const std::int64_t far = std::numeric_limits<std::int64_t>::max();
  const std::int64_t times[] = {0, 1, far, far - 1, far / 2, 0, far, 12'345, far - 12'345};
  std::uint32_t i = 0;
  for (const std::int64_t t : times) {
    for (int k = 0; k < 20; ++k, ++i) {
      const QueueEntry e = entry(t, static_cast<std::uint8_t>(k % 3), 1'000 - i, i);
      q.push(e);
      expected.push_back(as_tuple(e));
    }
  }
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(drain(q), expected);
}

// renumber() (where the queue has it): sequences are reassigned 0..size-1 in the current
// order, so the order of the entries is unchanged and new pushes continue FIFO after it.
template <class Q>
void check_renumber_or_skip() {
  if constexpr (requires(Q q) { q.renumber(); }) {
    Q q;
    std::mt19937_64 rng(6);
    std::set<Tuple> model;
    const std::uint32_t seq = 1'000'000;  // far from 0, so renumbering visibly changes them
    for (std::uint32_t i = 0; i < 10'000; ++i) {
      const QueueEntry e = entry(static_cast<std::int64_t>(rng() % 5'000), 0x80, seq + i, i);
      q.push(e);
      model.insert(as_tuple(e));
    }
    for (int i = 0; i < 500; ++i) {  // pop some so the queue is mid-way
      q.pop();
      model.erase(model.begin());
    }
    const std::uint64_t next = q.renumber();
    EXPECT_EQ(next, model.size());
    // A push after renumbering, at a time shared with others, goes after them (FIFO).
    const std::int64_t shared_time = std::get<0>(*model.rbegin());
    q.push(entry(shared_time, 0x80, static_cast<std::uint32_t>(next), 20'000));
    std::vector<std::uint64_t> seqs;
    std::vector<std::uint32_t> slots;
    while (!q.empty()) {
      seqs.push_back(sequence_of(q.top()));
      slots.push_back(slot_of(q.top()));
      q.pop();
    }
    std::vector<std::uint32_t> expected_slots;
    for (const Tuple& t : model) expected_slots.push_back(std::get<3>(t));
    expected_slots.push_back(20'000);
    EXPECT_EQ(slots, expected_slots);
    for (std::size_t i = 0; i < seqs.size(); ++i) ASSERT_EQ(seqs[i], i);
  } else {
    GTEST_SKIP() << "this EventQueue has no renumber()";
  }
}

TEST(EventQueue, RenumberKeepsTheOrderAndRestartsSequencesAtZero) {
  check_renumber_or_skip<EventQueue>();
}

}  // namespace
}  // namespace gremlins::des::detail
