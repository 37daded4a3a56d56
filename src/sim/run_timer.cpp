#include "sim/run_timer.hpp"

#include <chrono>
#include <ctime>

namespace gremlins::sim {

namespace {
double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

RunTimer::RunTimer() : wall0_(wall_seconds()), cpu0_(des::thread_cpu_seconds()) {}

Elapsed RunTimer::elapsed() const {
  return {wall_seconds() - wall0_, des::thread_cpu_seconds() - cpu0_ + account_.workers_s()};
}

void report_clock(Json& timing, const Elapsed& e, double simulated_s) {
  timing["run_s"] = e.wall_s;
  timing["cpu_s"] = e.cpu_s;
  timing["real_time_factor"] = e.wall_s > 0 ? simulated_s / e.wall_s : 0.0;
  timing["real_time_factor_cpu"] = e.cpu_s > 0 ? simulated_s / e.cpu_s : 0.0;
}

}  // namespace gremlins::sim
