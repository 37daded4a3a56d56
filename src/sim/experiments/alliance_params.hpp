#pragma once
// The experiment-file group "alliance": the parameters of behavior::AllianceParams for a
// whole team, with the defaults the ALLIANCE experiments share and the reason for each.
//
// A per-set value is a number (every robot, every set), a list (one per set, every
// robot) or a list of lists (one row per robot, one value per set). Defaults:
//   theta            128     board levels are 8-bit with the threshold at 128 (fig. 5.16)
//   delta_fast_per_s 12.8    10 s from 0 to theta when nobody performs the task
//   delta_slow_per_s 6.4     20 s of patience with a peer in the first set of a class
//   phi_s            60      longer than any one stage of the default takeover scenario
//   psi_s            10      a performer defends its set for 10 s against an impatient peer
//   lambda_s         60      and gives it up after 60 s in it regardless
//   tau_s            5       five missed broadcasts (rho = 1 s) mean a peer is gone
//   rho_s            1       thesis 7.2: the boards went out about once per second
//   update_period_s  0.1     ten motivation updates per broadcast period
//   class_weights    0.1     k_n of every set: each completed set adds 10 % patience (the
//                            thesis uses 1 for docking, 5.3.2; with 1 the later stages
//                            get 2x..5x the patience of the first, which cannot give the
//                            20 s tail after a 90 s progression of figure 7.8)
// Cross-field rules checked at resolve time (check_alliance): rates, thresholds and times
// > 0, psi <= lambda, update_period <= tau, list lengths matching the sets / robots.

#include <map>
#include <string>
#include <vector>

#include "behavior/alliance_team.hpp"
#include "sim/schema.hpp"

namespace gremlins::sim {

using behavior::alliance_params_for;
using behavior::AllianceConfig;
using behavior::PerSetValue;

// The schema with the defaults above; `derived` lists per-set keys whose default is
// "derived by the experiment" (emitted as null) instead of the value above.
Schema<AllianceConfig> alliance_schema(const std::vector<std::string>& derived = {});

// Checks the cross-field rules for `robots` robots and `sets` sets (per-set keys that
// were left to be derived are skipped); fails through src with the key path under
// `base` (e.g. "alliance").
void check_alliance(const AllianceConfig& c, std::size_t robots, std::size_t sets,
                    const ConfigSource& src, const std::string& base);

}  // namespace gremlins::sim
