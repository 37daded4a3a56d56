#include "robot/ir_latch.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace gremlins::robot {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

IrLatch::IrLatch(IrNoiseParams p, des::Engine rng, double t0)
    : p_(p), rng_(std::move(rng)), now_(t0) {
  pending_.fill(kInf);
  for (int r = 0; r < kReceivers; ++r) false_[r] = sample_false(t0);
}

double IrLatch::sample_detection(double t) {
  // Intervals until the first detection: 1 + Geometric(1 - miss) failures.
  double k = 1;
  if (p_.miss_probability >= 1) return kInf;
  if (p_.miss_probability > 0) {
    std::uniform_real_distribution<double> u(0, 1);
    const double x = 1 - u(rng_);  // (0, 1]
    k += std::floor(std::log(x) / std::log(p_.miss_probability));
  }
  return t + k * p_.detection_interval_s;
}

double IrLatch::sample_false(double t) {
  if (p_.false_rate_per_s <= 0) return kInf;
  std::exponential_distribution<double> e(p_.false_rate_per_s);
  return t + e(rng_);
}

void IrLatch::advance_to(double t) {
  for (int r = 0; r < kReceivers; ++r) {
    const std::uint8_t bit = static_cast<std::uint8_t>(1u << r);
    if (pending_[r] <= t) {
      bits_ |= bit;
      pending_[r] = kInf;
    }
    while (false_[r] <= t) {
      bits_ |= bit;
      false_[r] = sample_false(false_[r]);
    }
  }
  now_ = std::max(now_, t);
}

void IrLatch::set_visible(double t, int r, bool visible) {
  advance_to(t);
  if (visible == visible_[r]) return;
  visible_[r] = visible;
  const bool set = bits_ & (1u << r);
  pending_[r] = visible && !set ? sample_detection(t) : kInf;
}

std::uint8_t IrLatch::query(double t) {
  advance_to(t);
  return bits_;
}

void IrLatch::reset(double t) {
  advance_to(t);
  bits_ = 0;
  for (int r = 0; r < kReceivers; ++r) pending_[r] = visible_[r] ? sample_detection(t) : kInf;
}

double IrLatch::next_set_time() const {
  double t = kInf;
  for (int r = 0; r < kReceivers; ++r) {
    if (bits_ & (1u << r)) continue;
    t = std::min({t, pending_[r], false_[r]});
  }
  return t;
}

}  // namespace gremlins::robot
