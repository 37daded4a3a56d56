#include "mission/climb/climb_validation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace gremlins::mission {

namespace {

// Walks every composition of n into the remaining cells, accumulating the probability of
// those at most as probable as the observed one (log space; relative tolerance 1e-9 so
// that outcomes tied with the observed one in exact arithmetic are counted).
void enumerate(std::size_t cell, std::int64_t left, double log_p, std::span<const double> lp,
               double log_obs, double& total) {
  if (cell + 1 == lp.size()) {
    double l = log_p - std::lgamma(static_cast<double>(left) + 1);
    if (left > 0) {
      if (!std::isfinite(lp[cell])) return;  // zero-probability cell: impossible
      l += static_cast<double>(left) * lp[cell];
    }
    if (l <= log_obs + 1e-9 * std::abs(log_obs)) total += std::exp(l);
    return;
  }
  for (std::int64_t x = 0; x <= left; ++x) {
    double l = log_p - std::lgamma(static_cast<double>(x) + 1);
    if (x > 0) {
      if (!std::isfinite(lp[cell])) break;
      l += static_cast<double>(x) * lp[cell];
    }
    enumerate(cell + 1, left - x, l, lp, log_obs, total);
  }
}

}  // namespace

double exact_multinomial_p(std::span<const std::int64_t> observed,
                           std::span<const double> probabilities) {
  if (observed.size() != probabilities.size() || observed.empty() || observed.size() > 4)
    throw std::invalid_argument("exact_multinomial_p: 1 to 4 cells, as many probabilities");
  const std::int64_t n = std::accumulate(observed.begin(), observed.end(), std::int64_t{0});
  if (n < 0 || n > 200) throw std::invalid_argument("exact_multinomial_p: 0 <= n <= 200");
  std::vector<double> lp;
  for (double p : probabilities) lp.push_back(p > 0 ? std::log(p) : -INFINITY);
  const double log_n = std::lgamma(static_cast<double>(n) + 1);
  double log_obs = log_n;
  for (std::size_t i = 0; i < observed.size(); ++i) {
    log_obs -= std::lgamma(static_cast<double>(observed[i]) + 1);
    if (observed[i] > 0) {
      if (!std::isfinite(lp[i])) return 0.0;  // observed what the model calls impossible
      log_obs += static_cast<double>(observed[i]) * lp[i];
    }
  }
  double total = 0;
  enumerate(0, n, log_n, lp, log_obs, total);
  return std::min(1.0, total);
}

double to_grid(double t, double step) {
  return std::round(t / step) * step;
}

double ks_statistic(std::vector<double> observed, std::span<const double> sorted_model) {
  if (observed.empty() || sorted_model.empty()) return 0;
  std::sort(observed.begin(), observed.end());
  const double n = static_cast<double>(observed.size());
  const double m = static_cast<double>(sorted_model.size());
  double d = 0;
  // Between two observed values F_obs is constant and F_model rises, so the supremum is
  // reached at an observed value x: just below it (F_obs = c0/n against F_model(x-)) or
  // at it (F_obs = c1/n against F_model(x)), ties in either sample included.
  for (std::size_t i = 0; i < observed.size();) {
    const double x = observed[i];
    std::size_t j = i;
    while (j < observed.size() && observed[j] == x) ++j;
    const auto below = std::lower_bound(sorted_model.begin(), sorted_model.end(), x);
    const auto upto = std::upper_bound(sorted_model.begin(), sorted_model.end(), x);
    const double f_below = static_cast<double>(below - sorted_model.begin()) / m;
    const double f_upto = static_cast<double>(upto - sorted_model.begin()) / m;
    d = std::max(d, std::abs(static_cast<double>(i) / n - f_below));
    d = std::max(d, std::abs(static_cast<double>(j) / n - f_upto));
    i = j;
  }
  return d;
}

double ks_bootstrap_p(std::span<const double> observed, std::span<const double> model, double step,
                      int draws, std::mt19937_64& rng) {
  if (observed.empty() || model.empty()) return 1.0;
  std::vector<double> m;
  for (double t : model) m.push_back(to_grid(t, step));
  std::sort(m.begin(), m.end());
  const std::vector<double> obs(observed.begin(), observed.end());
  const double d_obs = ks_statistic(obs, m);
  std::uniform_int_distribution<std::size_t> pick(0, m.size() - 1);
  std::vector<double> sample(obs.size());
  int at_least = 0;
  for (int r = 0; r < draws; ++r) {
    for (auto& x : sample) x = m[pick(rng)];
    if (ks_statistic(sample, m) >= d_obs - 1e-12) ++at_least;
  }
  return (1.0 + at_least) / (1.0 + draws);
}

std::vector<double> holm_adjust(std::span<const double> p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return p[a] < p[b]; });
  std::vector<double> out(m);
  double running = 0;
  for (std::size_t r = 0; r < m; ++r) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - r) * p[order[r]]));
    out[order[r]] = running;
  }
  return out;
}

}  // namespace gremlins::mission
