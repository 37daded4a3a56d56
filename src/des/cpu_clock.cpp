#include "des/cpu_clock.hpp"

#include <ctime>

namespace gremlins::des {

namespace {
thread_local CpuAccount* current_account = nullptr;
}  // namespace

CpuAccount::CpuAccount() : previous_(current_account) {
  current_account = this;
}

CpuAccount::~CpuAccount() {
  current_account = previous_;
  if (previous_) previous_->add(workers_s());
}

CpuAccount* CpuAccount::current() {
  return current_account;
}
void CpuAccount::adopt(CpuAccount* a) {
  current_account = a;
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace gremlins::des
