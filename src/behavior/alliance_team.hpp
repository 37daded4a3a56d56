#pragma once
// The ALLIANCE parameters of a whole team: a value per (robot, set) for each per-set
// parameter, the team-wide ones, and alliance_params_for, which gives one robot its
// AllianceParams for a task table. Plain C++ (the experiment-file group "alliance" that
// fills it, its defaults, reasons and cross-field checks are in
// sim/experiments/alliance_params.hpp).
//
// A per-set value is a number (every robot, every set), a list (one per set, every
// robot) or a list of lists (one row per robot, one value per set).

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "behavior/alliance_params.hpp"

namespace gremlins::behavior {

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

// The parameters of robot `robot` for a table of `sets` sets (class weights apply to the
// table's first class).
AllianceParams alliance_params_for(const AllianceConfig& c, std::size_t robot, std::size_t sets);

}  // namespace gremlins::behavior
