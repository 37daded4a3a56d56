#include "des/run_budget.hpp"

#include <algorithm>
#include <cstdio>

namespace gremlins::des {

namespace {
thread_local RunBudget* installed = nullptr;
}

RunBudget::RunBudget(std::uint64_t max_events, double max_wall_s)
    : max_events_(max_events), max_wall_s_(max_wall_s), start_(std::chrono::steady_clock::now()) {}

std::uint64_t RunBudget::acquire() {
  if (max_events_ == kUnlimited && !(max_wall_s_ > 0)) return kUnlimited;  // nothing to track
  const std::uint64_t left = max_events_ - std::min(max_events_, used_ + outstanding_);
  if (left == 0) {
    throw BudgetExceeded(BudgetExceeded::Reason::kEvents,
                         "stopped by max_events after " + std::to_string(used_) + " events");
  }
  if (max_wall_s_ > 0) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (elapsed > max_wall_s_) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "stopped by max_wall_s (%g s) after %llu events", max_wall_s_,
                    static_cast<unsigned long long>(used_));
      throw BudgetExceeded(BudgetExceeded::Reason::kWall, buf);
    }
  }
  const std::uint64_t n = std::min(left, kGrantEvents);
  outstanding_ += n;
  return n;
}

void RunBudget::release(std::uint64_t granted, std::uint64_t used) {
  if (granted != kUnlimited) outstanding_ -= granted;
  used_ += used;
}

RunBudget* RunBudget::current() {
  return installed;
}

RunBudget::Scope::Scope(RunBudget& budget) : previous_(installed) {
  installed = &budget;
}

RunBudget::Scope::~Scope() {
  installed = previous_;
}

}  // namespace gremlins::des
