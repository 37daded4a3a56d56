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
#include "des/random_streams.hpp"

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
  AcquiesceRule acquiesce = AcquiesceRule::later_claims;
  bool post_levels = true;
  bool event_driven = true;  // AllianceParams::event_driven
  bool reuse_claims = true;  // AllianceParams::reuse_claims
  // The preset the four readings, acquiesce and class_weights were taken from where the
  // file did not set them: "refined" (the defaults above) or "thesis" (3.2.2 / 5.3.2 as
  // printed: Readings::thesis(), acquiesce any_claim, class weights 1).
  std::string variant = "refined";
  PhiFrom phi_from = Readings::refined().phi_from;
  ResetRule reset = Readings::refined().reset;
  ProgressDivisor progress_divisor = Readings::refined().divisor;
  ClaimRule claims = Readings::refined().claims;
  // Per-robot motivational rates (thesis 7.2: "Robot 2 was programmed with the fastest
  // motivational rate"): robot r's delta_fast and delta_slow (every set, and
  // delta_slow_by_peer) are multiplied by rate_factor(rate_spread, u_r) with u_r ~ U(0, 1)
  // from the random stream "alliance/rate-spread/<r>". 0: every robot at the configured
  // rates.
  double rate_spread = 0;
};

// (1 + spread)^(2u - 1): log-uniform between 1 / (1 + spread) and 1 + spread, median 1.
double rate_factor(double spread, double u);

// Robot `robot`'s factor for c.rate_spread, drawn from its own stream of `streams`
// (1 without streams or with rate_spread 0).
double rate_factor_of(const AllianceConfig& c, std::size_t robot,
                      const des::RandomStreams* streams);

// The parameters of robot `robot` for a table of `sets` sets (class weights apply to the
// table's first class); rate_spread needs the run's streams (without them it is ignored).
AllianceParams alliance_params_for(const AllianceConfig& c, std::size_t robot, std::size_t sets,
                                   const des::RandomStreams* streams = nullptr);

}  // namespace gremlins::behavior
