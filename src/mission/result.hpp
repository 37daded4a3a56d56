#pragma once
// The outcome of one mission (mission.hpp), as typed values; sim/experiments/mission_json.cpp
// writes it as the result document's metrics (docs/behavior.md, "Mission", lists them).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "behavior/alliance_params.hpp"
#include "mission/medium.hpp"

namespace gremlins::mission {

// One dock: from the first determine-relative-position activation after the previous
// dock to the coupling.
//   failed_class_activations  activations of the docking class that ended without this
//                             robot coupling (a set failed, lambda or psi ran out, the
//                             leader refused it): figure 7.9's unsuccessful attempts
//   redundant_activations     activations of the docking class while another robot was
//                             in it
//   takeovers                 robots that left the docking class by acquiescence to a
//                             peer's claim (psi): the task changed hands
struct DockRecord {
  double start_s = -1, end_s = -1;
  int failed_class_activations = 0, redundant_activations = 0, takeovers = 0;
  int follower = -1, leader = -1;
};

struct ClimbSummary {
  // ClimbResult::outcome, "time_limit", or "dead_robot" (a member of the chain is dead:
  // the chain does not climb, ClimbSummary::mechanism "dead-robot-in-chain").
  std::string outcome;
  std::string mechanism;  // ClimbResult::mechanism, "time-limit" or "dead-robot-in-chain"
  double time_s = 0;
  int stair_reached = 0;
  std::vector<int> robots;  // the chain that climbed (or would have), front to rear
  // The configured gait table was for another number of robots than the chain has (a
  // robot died, or the team size differs), so the generated travelling wave for the
  // chain's size ("wave-N") ran instead.
  bool gait_generated = false;
  std::string gait_name;  // the gait table that ran ("" if the chain did not climb)
};

// What a fault did (MissionResult::fault_events), one record per outcome:
//   died                a robot died of a kill fault (kill_robot, kill_role); dead from now on
//   brown-out           a robot died: its bus fell below the brown-out voltage
//   deaf / hearing      a robot's radio stopped / started hearing again (deaf_robot)
//   not_applied         a fault that found nobody (a role nobody holds, a robot already
//                       dead); `robot` is the one asked for, if any
//   new_docking_leader  the docking leader died and the robot coupled in front of it
//                       calls for partners from now on
//   rear_blocked        a dead robot stands where the next robot would couple: the chain
//                       cannot grow, the mission ends
enum class FaultEventKind {
  died,
  brown_out,
  deaf,
  hearing,
  not_applied,
  new_docking_leader,
  rear_blocked
};
const char* fault_event_name(FaultEventKind k);

struct FaultEvent {
  double time_s = 0;
  std::optional<int> robot;
  FaultEventKind event = FaultEventKind::died;
  std::string detail;
};

// Charge drawn by one robot in each phase [Ah]; climbing is the climb's own battery model.
struct PhaseCharge {
  double election = 0, placement = 0, docking = 0, climbing = 0;
};

// The ALLIANCE parameters the docking phase ran with (MissionConfig::frame_scaled_alliance
// may have rescaled them from the configured ones), measured when docking started.
struct AllianceAsRun {
  bool frame_scaled = false;
  double latency_s = 0;    // the request latency the rescaling used [s]
  double slow_factor = 1;  // the docking class's delta_slow divisor, phi and lambda factor
  double look_s = 0, accept_wait_s = 0;
  std::string acquiesce;
  // Per robot, then per set (index = set id - 1); robot r's tau_s in tau_s[r].
  std::vector<double> tau_s;
  std::vector<std::vector<behavior::SetParams>> sets;
  // Robots whose controller ran ALLIANCE's event-driven path to the end (the mission's
  // medium and sensing do not say when inputs change, so it runs every update: 0).
  int event_driven_robots = 0;
};

struct MissionResult {
  int robots = 0;
  std::string result;     // "done", "time_limit" or "failed: <why>"
  std::vector<int> dead;  // robots dead at the end, in the order they died
  std::optional<double> election_time_s;
  std::optional<int> mac_leader, mac_leader_final;
  std::uint64_t mac_handovers = 0;
  std::optional<double> placement_done_s, placement_error_m, placement_heading_error_rad;
  std::vector<DockRecord> docks;
  // Over the docking phase (DockRecord's counts, with those of the dock still open).
  int failed_class_activations = 0, redundant_activations = 0, takeovers = 0;
  int docks_with_takeover = 0;
  std::optional<double> chain_time_s, docking_time_s;
  // perform-dock's couplings: plates pushed together, and those that did not couple.
  std::uint64_t couplings_tried = 0, couplings_missed = 0, requests_unsent = 0;
  int max_in_docking_class = 0;
  double max_docking_overlap_s = 0;
  double docking_overlap_s = 0;                  // total time with two or more robots in the class
  std::optional<ClimbSummary> climb;             // none: the climb did not start
  std::optional<AllianceAsRun> alliance_as_run;  // none: docking did not start
  std::vector<PhaseCharge> charge_used_ah;
  std::vector<FaultEvent> fault_events;
  MediumStats medium;
  std::uint64_t kernel_events = 0;
  double simulated_s = 0;
  // How the run was computed, not what it gave (reported under timing, never in metrics):
  // the climb's kernel ran ahead on a second thread (MissionConfig::climb_thread).
  bool climb_ran_ahead = false;
};

}  // namespace gremlins::mission
