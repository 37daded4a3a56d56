#include "sim/design.hpp"

#include <algorithm>
#include <cmath>

namespace gremlins::sim {

Json RangeAxis::scalar(double u) const {
  if (!choices.empty()) {
    const auto n = choices.size();
    const auto i = std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)));
    return choices[i];
  }
  double x = log ? lo * std::pow(hi / lo, u) : lo + u * (hi - lo);
  if (integer) {
    x = std::clamp(std::round(x), std::ceil(lo), std::floor(hi));
    return Json(static_cast<std::int64_t>(x));
  }
  return Json(std::clamp(x, lo, hi));
}

Json PerSetTarget::apply(const Json& v) const {
  if (per_set == 0) return v;
  if (sets.empty() || !base.is_array() || base.size() != per_set)
    return Json(std::vector<Json>(per_set, v));
  Json out = base;
  for (const auto k : sets) out[k - 1] = v;
  return out;
}

Json RangeAxis::value(double u) const {
  return apply(scalar(u));
}

Json RangeAxis::to_json() const {
  if (!choices.empty()) return Json(choices);
  Json j{{"lo", lo}, {"hi", hi}, {"log", log}};
  if (!sets.empty()) j["sets"] = sets;
  return j;
}

}  // namespace gremlins::sim
