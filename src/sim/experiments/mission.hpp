#pragma once
// Kind "mission" (experiments/mission.json, the default of `gremlins run`): one Gremlin
// mission (the model: mission/mission.hpp; its schema and metrics:
// sim/experiments/mission_run.hpp). Metrics: result ("done", "failed: ...",
// "time_limit"), election_time_s, mac_leader, placement_done_s, docks [{start_s,
// duration_s, failed_attempts, takeovers, follower, leader}] (a dock starts at the first
// activation of the docking class after the previous dock; a failed attempt is an
// activation of the class that ends without a dock: acquiescence, a set that gave up, or
// a takeover), chain_time_s (null if the chain never formed), docking_time_s (first dock
// start to full chain), climb {outcome, mechanism, time_s, stair_reached, robots},
// charge_used_ah per robot per phase {election, placement, docking, climbing},
// max_in_docking_class and max_docking_overlap_s (robots in the class at once, and the
// longest such overlap), requests_unsent (requests the medium could not queue),
// fault_events [{time_s, robot, event, detail}] (docs/behavior.md, "Faults"), dead_robots,
// the medium's metrics; timing.real_time_factor.
//
// Kind "docking-trials" (experiments/docking-trials.json): `trials` missions without the
// climb, threaded (trial t draws from its own streams and lands in slot t, so results do
// not depend on the thread count). Metrics: docking_time_by_failures, one row per number
// of failed attempts in a run {failed_attempts, mean, sd, ci95, p50, p95, n} of the run's
// docking time (first dock start to full chain; runs whose chain never formed are counted
// in chains_not_formed), takeovers_per_dock, share_of_docks_with_takeover, the fitted
// slope of docking time per failed attempt (least squares over runs).

#include <memory>

#include "sim/experiment.hpp"

namespace gremlins::sim {

std::unique_ptr<ExperimentKind> make_mission_experiment();
std::unique_ptr<ExperimentKind> make_docking_trials_experiment();

}  // namespace gremlins::sim
