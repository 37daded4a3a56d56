#pragma once
// The clocks of one run and the "timing" fields of every experiment with a simulated
// clock: run_s (wall seconds), cpu_s (the run's CPU seconds: its own thread's and those of
// the worker threads it starts through des::parallel_for, so a run with worker threads is
// charged for all of them, and runs side by side in a sweep (`--jobs` > 1) are not charged
// for each other), real_time_factor (simulated seconds per wall second) and
// real_time_factor_cpu (per CPU second: what an unloaded core would give, useful on a
// shared machine).

#include "des/cpu_clock.hpp"
#include "sim/json.hpp"

namespace gremlins::sim {

struct Elapsed {
  double wall_s = 0;
  double cpu_s = 0;
};

// Measures from its construction, on the thread that constructs it (which must be the one
// that reads elapsed()): it is that thread's CPU account while it lives.
class RunTimer {
 public:
  RunTimer();
  RunTimer(const RunTimer&) = delete;
  RunTimer& operator=(const RunTimer&) = delete;
  Elapsed elapsed() const;

 private:
  des::CpuAccount account_;
  double wall0_;
  double cpu0_;
};

// Writes run_s, cpu_s, real_time_factor and real_time_factor_cpu into `timing`.
void report_clock(Json& timing, const Elapsed& e, double simulated_s);

}  // namespace gremlins::sim
