#include "robot/distribution.hpp"

#include <algorithm>
#include <cassert>

namespace gremlins::robot {

double Distribution::mean() const {
  if (kind == "uniform") return (a + b) / 2;
  return a;
}

double Distribution::sample(std::mt19937_64& rng) const {
  if (kind == "fixed") return a;
  if (kind == "uniform") return a + (b - a) * std::uniform_real_distribution<double>(0, 1)(rng);
  assert(kind == "normal");
  std::normal_distribution<double> n(a, b);
  for (int k = 0; k < 64; ++k) {
    const double x = n(rng);
    if (x >= lo && x <= hi) return x;
  }
  return std::clamp(a, lo, hi);
}

}  // namespace gremlins::robot
