#include "des/handler.hpp"

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <type_traits>
#include <utility>

namespace gremlins::des {
namespace {

// Counts live instances: every constructor increments, every destructor decrements, so a
// double destruction drives the count below zero and a leak leaves it above zero.
struct InstanceCounter {
  explicit InstanceCounter(int* live) : live_(live) { ++*live_; }
  InstanceCounter(const InstanceCounter& o) : live_(o.live_) { ++*live_; }
  InstanceCounter(InstanceCounter&& o) noexcept : live_(o.live_) { ++*live_; }
  InstanceCounter& operator=(const InstanceCounter&) = delete;
  InstanceCounter& operator=(InstanceCounter&&) = delete;
  ~InstanceCounter() { --*live_; }
  int* live_;
};

int g_calls = 0;
void increment_global() {
  ++g_calls;
}

TEST(Handler, DefaultConstructedIsEmpty) {
  Handler h;
  EXPECT_FALSE(static_cast<bool>(h));
}

TEST(Handler, IsMoveOnlyAndNothrowMovable) {
  static_assert(!std::is_copy_constructible_v<Handler>);
  static_assert(!std::is_copy_assignable_v<Handler>);
  static_assert(std::is_nothrow_move_constructible_v<Handler>);
  static_assert(std::is_nothrow_move_assignable_v<Handler>);
  SUCCEED();
}

TEST(Handler, InvokesTheStoredCallableEachTimeItIsCalled) {
  int calls = 0;
  Handler h = [&calls] { ++calls; };
  ASSERT_TRUE(static_cast<bool>(h));
  h();
  EXPECT_EQ(calls, 1);
  h();
  EXPECT_EQ(calls, 2);
}

TEST(Handler, MutableCallableKeepsItsStateBetweenCalls) {
  int seen = -1;
  Handler h = [n = 0, &seen]() mutable { seen = ++n; };
  h();
  h();
  h();
  EXPECT_EQ(seen, 3);
}

TEST(Handler, AcceptsPlainFunctionPointers) {
  g_calls = 0;
  Handler h = &increment_global;
  h();
  EXPECT_EQ(g_calls, 1);
}

TEST(Handler, CopiesAnLvalueCallableAndLeavesTheOriginalUsable) {
  auto owner = std::make_shared<int>(7);
  int sum = 0;
  auto f = [owner, &sum] { sum += *owner; };
  Handler h = f;  // copy: f keeps its own capture
  EXPECT_EQ(owner.use_count(), 3);
  h();
  f();
  EXPECT_EQ(sum, 14);
}

TEST(Handler, MoveConstructionTransfersTheCallableAndEmptiesTheSource) {
  int calls = 0;
  Handler a = [&calls] { ++calls; };
  Handler b = std::move(a);
  EXPECT_FALSE(static_cast<bool>(a));  // NOLINT(bugprone-use-after-move): documented state
  ASSERT_TRUE(static_cast<bool>(b));
  b();
  EXPECT_EQ(calls, 1);
}

TEST(Handler, MoveAssignmentTransfersTheCallableAndEmptiesTheSource) {
  int first = 0;
  int second = 0;
  Handler a = [&first] { ++first; };
  Handler b = [&second] { ++second; };
  b = std::move(a);
  EXPECT_FALSE(static_cast<bool>(a));  // NOLINT(bugprone-use-after-move)
  ASSERT_TRUE(static_cast<bool>(b));
  b();
  EXPECT_EQ(first, 1);
  EXPECT_EQ(second, 0);
}

TEST(Handler, MoveAssignmentDestroysTheTargetsPreviousCaptures) {
  auto old_state = std::make_shared<int>(1);
  auto new_state = std::make_shared<int>(2);
  Handler target = [old_state] {};
  Handler source = [new_state] {};
  EXPECT_EQ(old_state.use_count(), 2);
  target = std::move(source);
  EXPECT_EQ(old_state.use_count(), 1);  // previous capture released
  EXPECT_EQ(new_state.use_count(), 2);  // moved, not copied
}

TEST(Handler, MoveAssignmentFromAnEmptyHandlerEmptiesTheTarget) {
  auto state = std::make_shared<int>(1);
  Handler target = [state] {};
  Handler empty;
  target = std::move(empty);
  EXPECT_FALSE(static_cast<bool>(target));
  EXPECT_EQ(state.use_count(), 1);
}

TEST(Handler, SelfMoveAssignmentKeepsTheCallable) {
  auto state = std::make_shared<int>(5);
  int seen = 0;
  Handler h = [state, &seen] { seen = *state; };
  Handler& alias = h;
  h = std::move(alias);
  ASSERT_TRUE(static_cast<bool>(h));
  EXPECT_EQ(state.use_count(), 2);
  h();
  EXPECT_EQ(seen, 5);
}

TEST(Handler, DestroysCapturedStateExactlyOnce) {
  int live = 0;
  {
    Handler h = [c = InstanceCounter(&live)] { (void)c; };
    EXPECT_EQ(live, 1);  // the temporary lambda's copy is gone, only the stored one lives
    h();
    EXPECT_EQ(live, 1);  // invoking does not destroy
  }
  EXPECT_EQ(live, 0);
}

TEST(Handler, DestroysCapturedStateExactlyOnceAcrossAChainOfMoves) {
  int live = 0;
  auto shared = std::make_shared<int>(0);
  {
    Handler a = [c = InstanceCounter(&live), shared] { ++*shared; };
    Handler b = std::move(a);
    Handler c;
    c = std::move(b);
    Handler d(std::move(c));
    EXPECT_EQ(live, 1);
    EXPECT_EQ(shared.use_count(), 2);
    d();
    EXPECT_EQ(*shared, 1);
  }
  EXPECT_EQ(live, 0);
  EXPECT_EQ(shared.use_count(), 1);
}

TEST(Handler, TriviallyDestructibleCapturesSurviveMoves) {
  int target = 0;
  struct Pod {
    int* p;
    int add;
  };
  Handler a = [pod = Pod{&target, 4}] { *pod.p += pod.add; };
  Handler b = std::move(a);
  b();
  b();
  EXPECT_EQ(target, 8);
}

TEST(Handler, AcceptsMoveOnlyCaptures) {
  int live = 0;
  int value = 0;
  {
    auto p = std::make_unique<InstanceCounter>(&live);
    auto v = std::make_unique<int>(42);
    Handler a = [p = std::move(p), v = std::move(v), &value] { value = *v; };
    EXPECT_EQ(live, 1);
    Handler b = std::move(a);
    b();
    EXPECT_EQ(value, 42);
    EXPECT_EQ(live, 1);
  }
  EXPECT_EQ(live, 0);  // the unique_ptr's pointee was deleted exactly once
}

TEST(Handler, StoresCapturesOfExactlyTheInlineCapacity) {
  std::array<unsigned char, kHandlerCapacity - sizeof(int*)> payload{};
  for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<unsigned char>(i);
  int sum = 0;
  int* out = &sum;
  auto f = [payload, out] {
    for (const unsigned char b : payload) *out += b;
  };
  static_assert(sizeof(f) == kHandlerCapacity);
  Handler a = f;
  Handler b = std::move(a);
  b();
  int expected = 0;
  for (const unsigned char b2 : payload) expected += b2;
  EXPECT_EQ(sum, expected);
}

}  // namespace
}  // namespace gremlins::des
