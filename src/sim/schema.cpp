#include "sim/schema.hpp"

#include <algorithm>
#include <cstdio>

namespace gremlins::sim {

std::string format_number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

Bounds time_bounds(Bounds b) {
  if (b.lo == 0 && b.lo_open) b = {kTimeResolutionS, b.hi, false, b.hi_open};
  if (b.lo < -kMaxTimeS) b = {-kMaxTimeS, b.hi, false, b.hi_open};
  if (b.hi > kMaxTimeS) b = {b.lo, kMaxTimeS, b.lo_open, false};
  return b;
}

std::vector<ParamInfo> own_keys_first(std::vector<ParamInfo> params) {
  std::vector<std::string> groups;  // in order of first appearance
  for (const auto& p : params)
    if (!p.group.empty() && std::find(groups.begin(), groups.end(), p.group) == groups.end())
      groups.push_back(p.group);
  const auto rank = [&groups](const ParamInfo& p) {
    if (p.group.empty()) return std::size_t{0};
    return static_cast<std::size_t>(std::find(groups.begin(), groups.end(), p.group) -
                                    groups.begin()) +
           1;
  };
  std::stable_sort(params.begin(), params.end(),
                   [&rank](const ParamInfo& a, const ParamInfo& b) { return rank(a) < rank(b); });
  return params;
}

std::string Bounds::describe() const {
  const bool has_lo = std::isfinite(lo) && lo > -9.0e15;
  const bool has_hi = std::isfinite(hi) && hi < 9.0e15;
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " +
           format_number(hi) + (hi_open ? ")" : "]");
  }
  if (has_lo) return (lo_open ? "> " : ">= ") + format_number(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + format_number(hi);
  return "";
}

}  // namespace gremlins::sim
