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

Json to_json(const analysis::MorrisAnalysis& a, const std::vector<std::string>& keys) {
  const auto ci = [](const std::array<double, 2>& c) {
    return Json{number_or_null(c[0]), number_or_null(c[1])};
  };
  Json out = Json::object();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    out[keys[i]] = {{"mu", number_or_null(a.estimate.mu[i])},
                    {"mu_star", number_or_null(a.estimate.mu_star[i])},
                    {"sigma", number_or_null(a.estimate.sigma[i])},
                    {"mu_ci95", ci(a.mu_ci95[i])},
                    {"mu_star_ci95", ci(a.mu_star_ci95[i])},
                    {"sigma_ci95", ci(a.sigma_ci95[i])}};
  }
  return out;
}

Json to_json(const analysis::ReplicationNoise& n) {
  return {{"within_variance", number_or_null(n.within_variance)},
          {"total_variance", number_or_null(n.total_variance)},
          {"share", number_or_null(n.share)},
          {"share_of_means", number_or_null(n.share_of_means)}};
}

}  // namespace gremlins::sim
