#include "robot/distribution.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace gremlins::robot {

double Distribution::mean() const {
  if (kind == "uniform") return (a + b) / 2;
  return a;
}

std::string Distribution::validate() const {
  if (kind == "fixed") return std::isfinite(a) ? "" : "a finite value";
  if (kind == "uniform") {
    if (!std::isfinite(a) || !std::isfinite(b)) return "finite lo and hi";
    return b < a ? "hi >= lo" : "";
  }
  if (kind == "normal") {
    if (!std::isfinite(a) || !std::isfinite(b)) return "a finite mean and sd";
    if (b < 0) return "sd >= 0";
    if (std::isnan(lo) || std::isnan(hi) || hi < lo) return "hi >= lo";
    return "";
  }
  return "kind fixed, uniform or normal";
}

double Distribution::support_lo() const {
  if (kind == "fixed") return a;
  if (kind == "uniform") return a;
  return lo;
}

double Distribution::support_hi() const {
  if (kind == "fixed") return a;
  if (kind == "uniform") return b;
  return hi;
}

double Distribution::sample(std::mt19937_64& rng) const {
  if (kind == "fixed") return a;
  if (kind == "uniform") return a + (b - a) * std::uniform_real_distribution<double>(0, 1)(rng);
  assert(kind == "normal" && validate().empty());
  std::normal_distribution<double> n(a, b);
  for (int k = 0; k < 64; ++k) {
    const double x = n(rng);
    if (x >= lo && x <= hi) return x;
  }
  return std::clamp(a, lo, hi);
}

}  // namespace gremlins::robot
