#pragma once
// The mission's team rules (experiment key "team_rules": true): the values a mission of N
// robots needs that a user should not have to work out by hand. The schema layer
// (sim/experiments/mission_params.cpp, apply_team_rules) fills them in from `robots`
// for every key the document does not set itself (a key the file or --set gives always
// wins; the result's config shows every value that ran).
//
// For N robots (the rule, then why):
//   duration_per_robot_s   150 + 3 N     docks come one after another and each takes
//                                        longer as the frame grows (about 75 s at 10
//                                        robots, 100-180 s at 30, about 350 s at 100),
//                                        then the climb (about 1400 s at 30)
//   initial_dod            0 for N > 5   packs start full (the default 0.6 is calibrated
//                                        for the 3-robot climb)
//   the pack (world.drive.battery and climb_params.body.battery): m of the default
//                          350 mAh packs in parallel, m = max(1, ceil(q / 0.377 Ah)),
//                          q = 4 x 0.12 A x N (150 + 3 N) s / 3600 s/h: four times what
//                          the electronics' 120 mA alone draw over the time limit (a robot
//                          that drives all the time, as in a crowd that keeps claiming the
//                          docking class, draws about as much again); Q x m,
//                          B / m, R / m (as climb-chain-100 scales the cells), so that
//                          energy does not end a run before its time limit
//   wait_lane_m            0.5 for N >= 10  waiting robots keep out of the lane where the
//                                        chain grows (an extension of 5.3.1; without it a
//                                        crowd blocks every route round the chain)
//   climb_params.gait      "wave-N" for N > 5  the generated travelling wave for the
//                                        chain (up to 5: the default table, as the
//                                        3-robot mission runs it)
//   climb_params.executor.max_time_s  100000 for N > 5  a long chain climbs for hours
//   world.prediction.horizon_s  0.5 for N >= 30  a shorter look-ahead: fewer
//                                        re-predictions in a crowd (speed only)
// Simplification: the rules are fitted to the default world, radio and cells; a user who
// changes those may need other values and sets them explicitly.

#include <cstdint>
#include <optional>
#include <string>

namespace gremlins::mission {

struct TeamSettings {
  double duration_per_robot_s = 0;
  std::optional<double> initial_dod;
  int pack_multiple = 1;  // default packs in parallel
  double capacity_ah = 0, exp_rate_per_ah = 0, resistance_ohm = 0;
  std::optional<double> wait_lane_m;
  std::optional<std::string> gait;
  std::optional<double> climb_max_time_s;
  std::optional<double> prediction_horizon_s;
};

TeamSettings team_settings(std::int64_t robots);

}  // namespace gremlins::mission
