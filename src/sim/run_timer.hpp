#pragma once
// The clocks of one run and the "timing" fields of every experiment with a simulated
// clock: run_s (wall seconds), cpu_s (this thread's CPU seconds), real_time_factor
// (simulated seconds per wall second) and real_time_factor_cpu (per CPU second: what an
// unloaded core would give, useful on a shared machine).

#include "sim/json.hpp"

namespace gremlins::sim {

struct Elapsed {
  double wall_s = 0;
  double cpu_s = 0;
};

// CPU time of the calling thread, in seconds.
double thread_cpu_seconds();

class RunTimer {
 public:
  RunTimer();
  Elapsed elapsed() const;

 private:
  double wall0_;
  double cpu0_;
};

// Writes run_s, cpu_s, real_time_factor and real_time_factor_cpu into `timing`.
void report_clock(Json& timing, const Elapsed& e, double simulated_s);

}  // namespace gremlins::sim
