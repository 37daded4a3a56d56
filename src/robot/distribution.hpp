#pragma once
// Named distributions for robot-to-robot variation (initial charge, motor constants).
// kind "fixed": always a; "uniform": U(a, b); "normal": N(mean a, sd b) truncated to
// [lo, hi] by rejection (at most 64 tries, then clamped).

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
  double sample(std::mt19937_64& rng) const;
};

}  // namespace gremlins::robot
