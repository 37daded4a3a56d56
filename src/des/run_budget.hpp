#pragma once
// A bound on the work of one run: at most `max_events` events over every kernel that runs
// on this thread while the budget is installed, and (a safety net) at most `max_wall_s`
// seconds of wall-clock time.
//
// Use: the runner installs a budget around one run (RunBudget::Scope); every
// des::Simulator constructed on that thread while the scope lives draws on it. A kernel
// takes events from the budget in grants (acquire) and counts them down itself, so its
// dispatch loop pays one comparison of two of its own counters per event; it gives the
// unused part of a grant back (release) when the grant runs out and when it is destroyed.
//
// Determinism: the event that would exceed max_events is not run: the kernel throws
// BudgetExceeded (reason kEvents) before it pops it. The grants depend only on the order
// of the run's kernel operations, so the same run stops at the same event on every
// machine and with any thread count (a run is single-threaded). The stop is exact (after
// exactly max_events events in all) when the run's kernels run one after another; with
// several kernels alive and interleaved, grants of kGrantEvents may leave up to that many
// events per extra kernel unused, deterministically.
// The wall clock is read only when a grant is acquired, every kGrantEvents events at most;
// a run stopped by it (reason kWall) stops at an event that depends on the machine's
// speed: the one outcome of a run that may differ between machines.
// A kernel built outside any scope draws on an unlimited budget of its own.

#include <chrono>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace gremlins::des {

class BudgetExceeded : public std::runtime_error {
 public:
  enum class Reason { kEvents, kWall };
  BudgetExceeded(Reason reason, const std::string& what)
      : std::runtime_error(what), reason_(reason) {}
  Reason reason() const { return reason_; }

 private:
  Reason reason_;
};

class RunBudget {
 public:
  static constexpr std::uint64_t kUnlimited = std::numeric_limits<std::uint64_t>::max();
  // Largest grant when a limit is set (so the wall clock is read every this many events).
  static constexpr std::uint64_t kGrantEvents = 1u << 14;

  // max_events: kUnlimited for none; max_wall_s <= 0 for none.
  explicit RunBudget(std::uint64_t max_events = kUnlimited, double max_wall_s = 0);

  // A grant of n >= 1 events; throws BudgetExceeded if none is left or the wall-clock
  // limit has passed.
  std::uint64_t acquire();
  // Returns a grant of `granted` events of which `used` were run.
  void release(std::uint64_t granted, std::uint64_t used);

  // Events run and given back so far (grants still held by live kernels not included).
  std::uint64_t used() const { return used_; }
  std::uint64_t max_events() const { return max_events_; }
  // An event or a wall-clock limit is set (acquire() then tracks the grants).
  bool limited() const { return max_events_ != kUnlimited || max_wall_s_ > 0; }

  // The budget installed on this thread, or nullptr.
  static RunBudget* current();

  // Installs `budget` on this thread for the scope's lifetime (scopes nest).
  class Scope {
   public:
    explicit Scope(RunBudget& budget);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    RunBudget* previous_;
  };

 private:
  std::uint64_t max_events_;
  double max_wall_s_;
  std::chrono::steady_clock::time_point start_;
  std::uint64_t used_ = 0;
  std::uint64_t outstanding_ = 0;  // granted and not yet given back
};

}  // namespace gremlins::des
