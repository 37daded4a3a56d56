#include "sim/sensitivity.hpp"

#include <cmath>

namespace gremlins::sim {

namespace {

Json number_or_null(double x) {
  return std::isfinite(x) ? Json(x) : Json();
}

}  // namespace

Json to_json(const SobolAnalysis& a, const std::vector<std::string>& keys) {
  Json out = Json::object();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    out[keys[i]] = {
        {"first", number_or_null(a.estimate.first[i])},
        {"total", number_or_null(a.estimate.total[i])},
        {"first_ci95", {number_or_null(a.first_ci95[i][0]), number_or_null(a.first_ci95[i][1])}},
        {"total_ci95", {number_or_null(a.total_ci95[i][0]), number_or_null(a.total_ci95[i][1])}}};
  }
  return out;
}

}  // namespace gremlins::sim
