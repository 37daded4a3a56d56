#include "sim/run_timer.hpp"

#include <gtest/gtest.h>

#include <ctime>
#include <thread>
#include <vector>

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

TEST(RunTimer, CpuTimeCountsEveryThreadOfTheProcess) {
  const RunTimer timer;
  std::vector<std::thread> workers;
  for (int i = 0; i < 2; ++i) workers.emplace_back([] { burn_cpu(0.05); });
  for (auto& w : workers) w.join();
  const Elapsed e = timer.elapsed();
  // The calling thread only waited: a per-thread clock would report about 0 here.
  EXPECT_GE(e.cpu_s, 0.1);
  EXPECT_GT(e.wall_s, 0.0);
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
