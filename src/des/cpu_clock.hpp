#pragma once
// CPU time by thread, and the account of the worker threads a computation starts: a run's
// CPU time is its own thread's plus that of every worker started on its behalf
// (des::parallel_for adds each worker's total when the worker ends), so runs side by side
// in one process (a sweep's --jobs) are not charged for each other's CPU.
//
// Accounts nest: the calling thread's current account is the innermost one alive; when it
// ends, what its workers used is passed on to the account it replaced. A thread started
// some other way (not by parallel_for) is charged to no account.

#include <atomic>

namespace gremlins::des {

// CPU seconds the calling thread has used since it started (CLOCK_THREAD_CPUTIME_ID).
double thread_cpu_seconds();

class CpuAccount {
 public:
  CpuAccount();
  ~CpuAccount();
  CpuAccount(const CpuAccount&) = delete;
  CpuAccount& operator=(const CpuAccount&) = delete;

  // CPU seconds of the workers that have ended so far.
  double workers_s() const { return workers_.load(std::memory_order_relaxed); }
  void add(double seconds) { workers_.fetch_add(seconds, std::memory_order_relaxed); }

  // The calling thread's current account (nullptr: none); a worker thread adopts the
  // account of the thread that started it. (The thread-local pointer lives in
  // cpu_clock.cpp, reached only through these.)
  static CpuAccount* current();
  static void adopt(CpuAccount* a);

 private:
  std::atomic<double> workers_{0};
  CpuAccount* previous_;
};

}  // namespace gremlins::des
