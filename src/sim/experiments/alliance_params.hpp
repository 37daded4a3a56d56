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

#include "behavior/alliance_params.hpp"
#include "sim/schema.hpp"

namespace gremlins::sim {

// A value per (robot, set): rows.size() == 1 applies to every robot, a row of one value
// to every set.
struct PerSetValue {
  std::vector<std::vector<double>> rows;
  double at(std::size_t robot, std::size_t set) const {
    const auto& r = rows.size() == 1 ? rows[0] : rows[robot];
    return r.size() == 1 ? r[0] : r[set];
  }
  bool is_default() const { return rows.empty(); }
  static PerSetValue scalar(double v) { return {{{v}}}; }
};

struct AllianceConfig {
  PerSetValue theta = PerSetValue::scalar(128);
  PerSetValue delta_fast = PerSetValue::scalar(12.8);
  PerSetValue delta_slow = PerSetValue::scalar(6.4);
  PerSetValue phi_s = PerSetValue::scalar(60);
  PerSetValue psi_s = PerSetValue::scalar(10);
  PerSetValue lambda_s = PerSetValue::scalar(60);
  std::vector<double> class_weights = {0.1};  // one value, or one per set of the class
  std::map<int, double> delta_slow_by_peer;   // peer id -> rate for every set
  double tau_s = 5;
  double rho_s = 1;
  double update_period_s = 0.1;
  std::string acquiesce = "later_claims";
  bool post_levels = true;
};

// The schema with the defaults above; `derived` lists per-set keys whose default is
// "derived by the experiment" (emitted as null) instead of the value above.
Schema<AllianceConfig> alliance_schema(const std::vector<std::string>& derived = {});

// Checks the cross-field rules for `robots` robots and `sets` sets (per-set keys that
// were left to be derived are skipped); fails through src with the key path under
// `base` (e.g. "alliance").
void check_alliance(const AllianceConfig& c, std::size_t robots, std::size_t sets,
                    const ConfigSource& src, const std::string& base);

// The parameters of robot `robot` for a table of `sets` sets (class weights apply to the
// table's first class).
behavior::AllianceParams alliance_params_for(const AllianceConfig& c, std::size_t robot,
                                             std::size_t sets);

}  // namespace gremlins::sim
