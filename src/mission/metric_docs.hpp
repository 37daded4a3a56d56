#pragma once
// The mission result's metrics as the result document spells them (sim's mission_json.cpp
// writes them from MissionResult), with what each counts: `gremlins describe mission`
// lists them, docs/behavior.md ("Mission") explains them.

#include <utility>

namespace gremlins::mission {

inline constexpr std::pair<const char*, const char*> kMissionMetricDocs[] = {
    {"robots", "team size"},
    {"result", "\"done\", \"time_limit\" or \"failed: <why>\""},
    {"election_time_s", "when the MAC team formed"},
    {"mac_leader, mac_leader_final", "the first MAC leader, and the leader of the last frame"},
    {"mac_handovers", "hand-overs of the MAC role (mac_follows_docking_leader)"},
    {"placement_done_s, placement_error_m, placement_heading_error_rad",
     "the docking leader's placement at the stairs: when, and how far off"},
    {"docks",
     "one row per dock {start_s, duration_s, failed_class_activations, "
     "redundant_activations, takeovers, follower, leader}; a dock starts at the first "
     "activation of the docking class after the previous dock"},
    {"failed_class_activations",
     "activations of the docking class that ended without the robot coupling (a set failed, "
     "lambda or psi ran out, the leader refused it): figure 7.9's unsuccessful attempts"},
    {"redundant_activations", "activations of the docking class while another robot was in it"},
    {"takeovers",
     "robots that left the docking class by acquiescence to a peer's claim (psi): "
     "the task changed hands"},
    {"docks_with_takeover", "docks during which at least one takeover happened"},
    {"couplings_tried", "perform-dock's couplings: the plates pushed together"},
    {"couplings_missed", "couplings tried whose plates did not couple (the taper test failed)"},
    {"chain_formed", "1 if every living robot is in the chain, else 0"},
    {"chain_time_s", "mission time at which the chain formed (null if it did not)"},
    {"docking_time_s", "from the first dock's start to the full chain"},
    {"max_in_docking_class", "the most robots in the docking class at once"},
    {"docking_overlap_s", "total time with two or more robots in the docking class"},
    {"max_docking_overlap_s", "the longest such stretch"},
    {"per_dock",
     "{docks, failed_class_activations, redundant_activations, takeovers, "
     "docking_overlap_s, charge_ah}: the docking phase's totals divided by the docks "
     "made (null without a dock); charge_ah sums every robot's docking-phase charge"},
    {"alliance_as_run", "the ALLIANCE values docking ran with (after frame_scaled_alliance)"},
    {"charge_used_ah",
     "per robot, the charge of each phase {election, placement, docking, "
     "climbing}"},
    {"climb",
     "{outcome, mechanism, time_s, stair_reached, robots, gait (\"configured\", or "
     "\"generated\": the configured table was for another chain size, so the travelling "
     "wave for the chain's size ran), gait_used (the table's name, e.g. \"wave-10\")}"},
    {"fault_events", "what each fault did [{time_s, robot, event, detail}]"},
    {"dead_robots", "robots dead at the end, in the order they died"},
    {"requests_unsent", "requests the medium could not queue"},
    {"medium, frames, boards_received, frame_period_s",
     "the medium's metrics (mac: frames "
     "started, boards heard, mean frame period)"},
    {"kernel_events, simulated_s", "events the kernel ran, and the mission time at the end"},
};

}  // namespace gremlins::mission
