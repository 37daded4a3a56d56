#include "des/progress.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace gremlins::des {
namespace {

// Events every 0.3 s; one of them stops the kernel when `stop_at` is set.
std::vector<Time> run_steps(bool showing, Time stop_at, Time* now) {
  Simulator sim;
  std::vector<Time> seen;
  for (int i = 0; i < 40; ++i) {
    sim.schedule_at(Time::ms(300 * i), [&sim, &seen, stop_at] {
      seen.push_back(sim.now());
      if (sim.now() == stop_at) sim.stop();
    });
  }
  const Time end = Time::s(10);
  if (showing) {
    ProgressLine quiet("test", false);
    EXPECT_FALSE(quiet.active());
    run_until_showing(sim, end, quiet);
  } else {
    sim.run_until(end);
  }
  *now = sim.now();
  return seen;
}

TEST(RunUntilShowing, RunsTheSameEventsAsOneRunUntilAndHonoursStop) {
  Time a, b;
  EXPECT_EQ(run_steps(true, Time::max(), &a), run_steps(false, Time::max(), &b));
  EXPECT_EQ(a, Time::s(10));
  EXPECT_EQ(b, Time::s(10));
  const auto stopped = run_steps(true, Time::ms(2700), &a);
  EXPECT_EQ(stopped, run_steps(false, Time::ms(2700), &b));
  EXPECT_EQ(stopped.size(), 10u);
  EXPECT_EQ(a, Time::ms(2700));
}

}  // namespace
}  // namespace gremlins::des
