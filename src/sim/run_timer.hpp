#pragma once
// The clocks of one run and the "timing" fields of every experiment with a simulated
// clock: run_s (wall seconds), cpu_s (the process's CPU seconds, every thread included, so a
// run that uses worker threads is charged for all of them), real_time_factor (simulated
// seconds per wall second) and real_time_factor_cpu (per CPU second: what an unloaded core
// would give, useful on a shared machine). Inside a sweep that runs several experiments
// at once (`--jobs` > 1) the process's CPU time includes the runs alongside; give cpu_s
// weight only with one job.

#include "sim/json.hpp"

namespace gremlins::sim {

struct Elapsed {
  double wall_s = 0;
  double cpu_s = 0;
};

// CPU time of the whole process (every thread, user and system), in seconds.
double process_cpu_seconds();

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
