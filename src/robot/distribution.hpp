#pragma once
// Named distributions for robot-to-robot variation (initial charge, motor constants).
// kind "fixed": always a; "uniform": U(a, b); "normal": N(mean a, sd b) truncated to
// [lo, hi] by rejection (at most 64 tries, then clamped). Precondition of sample():
// validate() is empty (configurations are checked when resolved).

#include <limits>
#include <random>
#include <string>

namespace gremlins::robot {

struct Distribution {
  std::string kind = "fixed";
  double a = 0;
  double b = 0;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();

  static Distribution fixed(double v) { return {"fixed", v, 0}; }
  static Distribution uniform(double lo, double hi) { return {"uniform", lo, hi}; }
  static Distribution normal(double mean, double sd, double lo, double hi) {
    return {"normal", mean, sd, lo, hi};
  }
  double mean() const;
  // Empty if the distribution is well-formed, else what is wrong: an unknown kind, a
  // non-finite parameter, hi < lo (uniform: b < a), a negative sd.
  std::string validate() const;
  // The smallest and largest value sample() can return.
  double support_lo() const;
  double support_hi() const;
  double sample(std::mt19937_64& rng) const;
};

}  // namespace gremlins::robot
