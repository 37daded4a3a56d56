#include "behavior/alliance_team.hpp"

#include <cmath>
#include <string>

namespace gremlins::behavior {

double rate_factor(double spread, double u) {
  return std::pow(1.0 + spread, 2.0 * u - 1.0);
}

double rate_factor_of(const AllianceConfig& c, std::size_t robot,
                      const des::RandomStreams* streams) {
  if (!streams || !(c.rate_spread > 0)) return 1.0;
  std::string name = "alliance/rate-spread/";
  name += std::to_string(robot);
  des::Engine e = streams->stream(name);
  const double u = static_cast<double>(e() >> 11) * 0x1.0p-53;
  return rate_factor(c.rate_spread, u);
}

AllianceParams alliance_params_for(const AllianceConfig& c, std::size_t robot, std::size_t sets,
                                   const des::RandomStreams* streams) {
  AllianceParams p;
  p.sets.resize(sets);
  for (std::size_t j = 0; j < sets; ++j) {
    auto& s = p.sets[j];
    if (!c.theta.is_default()) s.theta = c.theta.at(robot, j);
    if (!c.delta_fast.is_default()) s.delta_fast = c.delta_fast.at(robot, j);
    if (!c.delta_slow.is_default()) s.delta_slow = c.delta_slow.at(robot, j);
    if (!c.phi_s.is_default()) s.phi_s = c.phi_s.at(robot, j);
    if (!c.psi_s.is_default()) s.psi_s = c.psi_s.at(robot, j);
    if (!c.lambda_s.is_default()) s.lambda_s = c.lambda_s.at(robot, j);
  }
  const double f = rate_factor_of(c, robot, streams);
  if (f != 1.0) {
    for (auto& s : p.sets) {
      s.delta_fast *= f;
      s.delta_slow *= f;
    }
  }
  for (const auto& [peer, rate] : c.delta_slow_by_peer)
    p.delta_slow_by_peer.push_back({static_cast<RobotId>(peer), kIdle, rate * f});
  p.class_weights = {c.class_weights.size() == 1
                         ? std::vector<double>(kMaxClassSets, c.class_weights[0])
                         : c.class_weights};
  p.tau_s = c.tau_s;
  p.rho_s = c.rho_s;
  p.update_period_s = c.update_period_s;
  p.acquiesce = c.acquiesce;
  p.post_levels = c.post_levels;
  p.event_driven = c.event_driven;
  p.reuse_claims = c.reuse_claims;
  p.readings = {c.phi_from, c.reset, c.progress_divisor, c.claims};
  return p;
}

}  // namespace gremlins::behavior
