#include "behavior/alliance_team.hpp"

namespace gremlins::behavior {

AllianceParams alliance_params_for(const AllianceConfig& c, std::size_t robot, std::size_t sets) {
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
  for (const auto& [peer, rate] : c.delta_slow_by_peer)
    p.delta_slow_by_peer.push_back({static_cast<RobotId>(peer), kIdle, rate});
  p.class_weights = {c.class_weights.size() == 1
                         ? std::vector<double>(kMaxClassSets, c.class_weights[0])
                         : c.class_weights};
  p.tau_s = c.tau_s;
  p.rho_s = c.rho_s;
  p.update_period_s = c.update_period_s;
  p.acquiesce = c.acquiesce == "any_claim"     ? AcquiesceRule::any_claim
                : c.acquiesce == "lambda_only" ? AcquiesceRule::lambda_only
                                               : AcquiesceRule::later_claims;
  p.post_levels = c.post_levels;
  return p;
}

}  // namespace gremlins::behavior
