#pragma once
// Runs fn(i) for every i in [0, n) on `threads` threads (the calling one included): each
// thread takes the next index until none is left. fn must write only to slot i of its
// output, so the result does not depend on the thread count or the order. The first
// exception thrown by any fn stops the other threads from taking new indices and is
// rethrown here after every thread has finished. Each worker thread adopts the calling
// thread's CPU account (des/cpu_clock.hpp) and adds its CPU time to it when it ends.

#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "des/cpu_clock.hpp"

namespace gremlins::des {

template <class Fn>
void parallel_for(std::size_t n, unsigned threads, Fn&& fn) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    try {
      for (std::size_t i; (i = next.fetch_add(1)) < n;) fn(i);
    } catch (...) {
      const std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
      next.store(n);
    }
  };
  CpuAccount* const account = CpuAccount::current();
  auto worker = [&work, account] {
    CpuAccount::adopt(account);
    work();
    if (account) account->add(thread_cpu_seconds());
  };
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k) pool.emplace_back(worker);
  work();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace gremlins::des
