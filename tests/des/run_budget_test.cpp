#include "des/run_budget.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "des/simulator.hpp"

namespace gremlins::des {
namespace {

// A chain of events, one per microsecond, each counting itself.
void chain(Simulator& sim, int& count) {
  sim.schedule(Time::us(1), [&sim, &count] {
    ++count;
    chain(sim, count);
  });
}

TEST(RunBudget, StopsBeforeTheEventPastTheBudgetAndLeavesItPending) {
  RunBudget budget(1000);
  const RunBudget::Scope scope(budget);
  Simulator sim;
  int count = 0;
  chain(sim, count);
  try {
    sim.run();
    FAIL() << "no BudgetExceeded";
  } catch (const BudgetExceeded& e) {
    EXPECT_EQ(e.reason(), BudgetExceeded::Reason::kEvents);
    EXPECT_STREQ(e.what(), "stopped by max_events after 1000 events");
  }
  EXPECT_EQ(count, 1000);
  EXPECT_EQ(sim.stats().executed, 1000u);
  EXPECT_EQ(sim.pending(), 1u);
  EXPECT_EQ(sim.now(), Time::us(1000));
  EXPECT_EQ(budget.used(), 1000u);
}

TEST(RunBudget, IsSharedByEveryKernelOfTheRunAndIgnoresTombstones) {
  RunBudget budget(10);
  const RunBudget::Scope scope(budget);
  {
    Simulator a;
    for (int i = 0; i < 6; ++i) a.schedule(Time::ns(i + 1), [] {});
    const EventId cancelled = a.schedule(Time::ns(3), [] {});
    EXPECT_TRUE(a.cancel(cancelled));
    a.run();  // 6 live events, the tombstone is free
  }           // the kernel gives back the unused part of its grant
  EXPECT_EQ(budget.used(), 6u);
  Simulator b;
  for (int i = 0; i < 6; ++i) b.schedule(Time::ns(i + 1), [] {});
  EXPECT_THROW(b.run(), BudgetExceeded);
  EXPECT_EQ(b.stats().executed, 4u);
}

TEST(RunBudget, AnUnlimitedBudgetServesManyKernels) {
  RunBudget budget;
  const RunBudget::Scope scope(budget);
  for (int k = 0; k < 3; ++k) {
    Simulator sim;
    for (int i = 0; i < 5; ++i) sim.schedule(Time::ns(i + 1), [] {});
    sim.run();
    EXPECT_EQ(sim.stats().executed, 5u);
  }
  EXPECT_EQ(budget.used(), 15u);
}

TEST(RunBudget, AKernelBuiltOutsideAScopeIsUnlimited) {
  Simulator sim;
  RunBudget budget(5);
  const RunBudget::Scope scope(budget);
  for (int i = 0; i < 50; ++i) sim.schedule(Time::ns(i + 1), [] {});
  sim.run();
  EXPECT_EQ(sim.stats().executed, 50u);
  EXPECT_EQ(budget.used(), 0u);
}

TEST(RunBudget, ScopesNestAndRestore) {
  RunBudget outer(100), inner(10);
  EXPECT_EQ(RunBudget::current(), nullptr);
  {
    const RunBudget::Scope a(outer);
    {
      const RunBudget::Scope b(inner);
      EXPECT_EQ(RunBudget::current(), &inner);
    }
    EXPECT_EQ(RunBudget::current(), &outer);
  }
  EXPECT_EQ(RunBudget::current(), nullptr);
}

TEST(RunBudget, WallClockSafetyNetStopsALongRun) {
  RunBudget budget(RunBudget::kUnlimited, 1e-6);
  const RunBudget::Scope scope(budget);
  Simulator sim;
  int count = 0;
  chain(sim, count);
  try {
    sim.run();
    FAIL() << "no BudgetExceeded";
  } catch (const BudgetExceeded& e) {
    EXPECT_EQ(e.reason(), BudgetExceeded::Reason::kWall);
  }
  // The clock is read once per chunk of events, so a stop falls on a chunk boundary.
  EXPECT_EQ(static_cast<std::uint64_t>(count) % RunBudget::kGrantEvents, 0u);
}

}  // namespace
}  // namespace gremlins::des
