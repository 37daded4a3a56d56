#pragma once
// A progress line on stderr for a run that can take more than a few seconds: redrawn in
// place ("\r") at most every `interval_s` of wall-clock time, only when it was asked for
// (`gremlins run`, not a sweep, which shows its own) and stderr is a terminal; silent
// otherwise. It never touches results: the text goes to stderr, and a model asks for it
// at points it reaches whether or not the line is shown (run_until_showing runs the
// kernel in the same steps either way).

#include <cstddef>
#include <functional>
#include <string>

#include "des/simulator.hpp"

namespace gremlins::des {

class ProgressLine {
 public:
  static constexpr double kIntervalS = 0.5;  // wall seconds between redraws

  // `label` prefixes the line ("election: ...").
  ProgressLine(std::string label, bool wanted, double interval_s = kIntervalS);
  ~ProgressLine();  // ends the line (a newline) if anything was drawn
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool active() const { return active_; }
  // Redraws with text() if active and the interval has passed (thread-safe; text() is
  // called only then).
  void update(const std::function<std::string()>& text);
  // "K/N done" for a run of N independent pieces (trials).
  void count(std::size_t done, std::size_t total);

 private:
  std::string label_;
  bool active_;
  double interval_s_;
  double last_ = -1e300;
  bool drawn_ = false;
};

// The step (simulated) in which run_until_showing advances the kernel.
inline constexpr Time kProgressStep = Time::s(1);

// Runs `sim` until `end` in steps of kProgressStep (the same events in the same order as
// one run_until(end)), until a handler's stop() (the kernel then stays at the stopping
// event's time, as run_until leaves it) or done() is true after a step, redrawing
// "X s of Y s simulated".
void run_until_showing(Simulator& sim, Time end, ProgressLine& progress,
                       const std::function<bool()>& done = {});

}  // namespace gremlins::des
