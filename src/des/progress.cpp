#include "des/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <mutex>

namespace gremlins::des {

namespace {
double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
std::mutex& draw_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

ProgressLine::ProgressLine(std::string label, bool wanted, double interval_s)
    : label_(std::move(label)),
      active_(wanted && ::isatty(STDERR_FILENO) == 1),
      interval_s_(interval_s),
      last_(wall_s()) {}

ProgressLine::~ProgressLine() {
  if (drawn_) std::fputs("\n", stderr);
}

void ProgressLine::update(const std::function<std::string()>& text) {
  if (!active_) return;
  const std::lock_guard lock(draw_mutex());
  const double now = wall_s();
  if (now - last_ < interval_s_) return;
  last_ = now;
  drawn_ = true;
  std::fprintf(stderr, "\r%s: %s\033[K", label_.c_str(), text().c_str());
  std::fflush(stderr);
}

void ProgressLine::count(std::size_t done, std::size_t total) {
  update([&] {
    std::string s = std::to_string(done);
    s += "/";
    s += std::to_string(total);
    return s;
  });
}

void run_until_showing(Simulator& sim, Time end, ProgressLine& progress,
                       const std::function<bool()>& done) {
  while (sim.now() < end) {
    sim.run_until(std::min(end, sim.now() + kProgressStep));
    if (sim.stopped() || (done && done())) return;
    progress.update([&] {
      std::string s = std::to_string(static_cast<long long>(sim.now().to_seconds()));
      s += " s of ";
      s += std::to_string(static_cast<long long>(end.to_seconds()));
      s += " s simulated";
      return s;
    });
  }
}

}  // namespace gremlins::des
