#include "sim/run_timer.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <ctime>
#include <thread>
#include <vector>

#include "des/parallel_for.hpp"

namespace gremlins::sim {
namespace {

double own_thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Spins until this thread has used `seconds` of CPU, however loaded the machine is.
void burn_cpu(double seconds) {
  const double t0 = own_thread_cpu_s();
  volatile double x = 0;
  while (own_thread_cpu_s() - t0 < seconds) x = x + 1.0;
}

TEST(RunTimer, CpuTimeCountsTheRunsWorkersAndNotTheRunsBesideIt) {
  // Another run in the same process (a sweep's second job), busy the whole time.
  std::atomic<bool> stop{false};
  std::thread beside([&] {
    volatile double x = 0;
    while (!stop.load()) x = x + 1.0;
  });
  Elapsed e;
  {
    const RunTimer timer;
    // Two shares of 0.05 s: one on this thread, one on a worker parallel_for starts.
    des::parallel_for(2, 2, [](std::size_t) { burn_cpu(0.05); });
    e = timer.elapsed();
  }
  stop = true;
  beside.join();
  EXPECT_GE(e.cpu_s, 0.1);
  // The process's clock would also count the thread beside it, busy for at least the
  // 0.05 s of wall time the shares took.
  EXPECT_LT(e.cpu_s, 0.13);
  EXPECT_GT(e.wall_s, 0.0);
}

TEST(RunTimer, NestedTimersPassTheirWorkersOutward) {
  const RunTimer outer;
  {
    const RunTimer inner;
    des::parallel_for(2, 2, [](std::size_t) { burn_cpu(0.02); });
    EXPECT_GE(inner.elapsed().cpu_s, 0.04);
  }
  EXPECT_GE(outer.elapsed().cpu_s, 0.04);
}

TEST(RunTimer, ReportClockWritesTheTimingFields) {
  Json timing = Json::object();
  report_clock(timing, Elapsed{2.0, 4.0}, 100.0);
  EXPECT_DOUBLE_EQ(timing["run_s"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(timing["cpu_s"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(timing["real_time_factor"].get<double>(), 50.0);
  EXPECT_DOUBLE_EQ(timing["real_time_factor_cpu"].get<double>(), 25.0);
}

}  // namespace
}  // namespace gremlins::sim
