#pragma once
// The parameters of one Gremlin mission (mission.hpp) and of its faults, as the model
// reads them; the experiment-file schema that fills them, with every default's reason,
// is sim/experiments/mission_params.cpp (`gremlins describe mission`).

#include <algorithm>
#include <cstdint>
#include <vector>

#include "behavior/alliance_team.hpp"
#include "behavior/mission_set_params.hpp"
#include "mission/climb/climb_trial.hpp"
#include "mission/medium.hpp"
#include "mission/world_config.hpp"

namespace gremlins::mission {

// The find-leader set a robot uses (thesis 5.3.1 gives both; 7.2's robots 2 and 3 chose
// differently).
enum class SearchMode { methodical, wander };

// Whether robots search while a peer docks:
//   concurrent  every robot that has not found the leader searches (5.3.1 step 4: "all of
//               the remaining robots ... select either" search);
//   sequential  a robot's search is inhibited (not applicable, so an active search ends)
//               while it hears a peer in the docking class within tau (7.2: Robot 2
//               "began inhibiting the activation of docking-related behavior sets in
//               Robot 3"; 5.4.1: the idle robot searches only after the other's dock).
//               Heard, not known: a search may run for up to a frame (the board's
//               latency) after a peer entered the class.
enum class SearchPolicy { concurrent, sequential };

// Which robot a role fault kills at kill_at_s:
//   docking_leader  the robot at the rear of the chain that the next robot docks with
//                   (before placement: none yet, the fault is not applied);
//   mac_leader      the leader of the latest MAC frame (the medium mac), robot 0 on the
//                   ideal medium (it plays the MAC leader's part there);
//   docking         the robot in the docking class; with several, the highest id.
enum class KillRole { none, docking_leader, mac_leader, docking };

// Faults as options (all off by default). Times are mission times [s].
struct MissionFaults {
  // Robot `kill_robot` dies at kill_at_s (-1: nobody). kill_role picks the robot by role
  // at that time instead (KillRole).
  std::int64_t kill_robot = -1;
  KillRole kill_role = KillRole::none;
  double kill_at_s = 0;
  // Robot `deaf_robot`'s radio hears nothing (and its requests are lost) from deaf_from_s
  // for deaf_for_s.
  std::int64_t deaf_robot = -1;
  double deaf_from_s = 0;
  double deaf_for_s = 0;
  // Robot `brownout_robot` starts with this depth of discharge instead of initial_dod
  // (its pack reaches the brown-out voltage while it drives).
  std::int64_t brownout_robot = -1;
  double brownout_dod = 0.995;
  // Robot `misaligned_robot`'s approach ends this far off the centre line [m] (its leader
  // estimate is offset), and its plate is bent: until misaligned_until_s every coupling it
  // tries fails the taper test, however its approach ended.
  std::int64_t misaligned_robot = -1;
  double misalignment_m = 0.05;
  double misaligned_until_s = 1e9;  // the plate is straightened then
};

struct MissionConfig : MediumConfig {
  MissionConfig() { medium = MediumKind::mac; }
  std::int64_t robots = 3;
  double power_interval_s = 2;
  double duration_s = 1800;
  // The mission lasts at most max(duration_s, duration_per_robot_s x robots).
  double duration_per_robot_s = 0;
  double limit_s() const {
    return std::max(duration_s, duration_per_robot_s * static_cast<double>(robots));
  }
  // One mode for every robot, or one per robot.
  std::vector<SearchMode> search = {SearchMode::methodical};
  SearchMode search_of(std::int64_t robot) const {
    return search.size() == 1 ? search[0] : search[static_cast<std::size_t>(robot)];
  }
  SearchPolicy search_policy = SearchPolicy::concurrent;
  double initial_dod = 0.6;
  double drive_duty = 0.6;
  double turn_duty = 0.4;
  double estimate_position_sd_m = 0.012;
  double estimate_heading_sd_rad = 0.02;
  double dock_duration_s = 8;
  double dock_current_a = 0.25;
  double riser_gap_m = 0.10;
  double decouple_s = 6;
  double start_spread_s = 10;
  // The MAC leader role follows the docking leader: after every dock the MAC leader
  // hands the frames to the new docking leader (mac::Mac::hand_over, built from the
  // ranked re-election). Default false: the thesis hints at it (5.3.1) but describes no
  // hand-over, and 7.2 keeps the first robot powered as MAC leader until it dies.
  bool mac_follows_docking_leader = false;
  double retreat_back_m = 0.35;
  double retreat_side_m = 0.30;
  // A robot that found the docking leader and waits (outside the docking class) keeps out
  // of the lane where the chain grows and the next robot navigates: if its leader
  // estimate puts it within wait_lane_m of the leader's centre line, anywhere ahead of a
  // point wait_behind_m behind the approach point (sets.standoff_m), it turns across the
  // line and drives out of the lane (assumption, an extension of 5.3.1: the thesis's
  // robots wait where they saw the leader, which at 30 robots and more blocks every
  // route round the chain; 0 disables).
  double wait_lane_m = 0;
  double wait_behind_m = 0.5;
  // determine-relative-position waits at least look_frames request latencies (one MAC
  // frame each) per quadrant request, measured when docking starts.
  // Default 0 (off): the look already starts when the request is on the air
  // (MissionSensors::requests_sent), so neither the queue nor the frame shortens it.
  double look_frames = 0;
  // ALLIANCE's tau and psi are at least tau_frames and psi_frames frame periods (psi at
  // most lambda), measured when docking starts: a peer's claim is heard once per frame.
  double tau_frames = 2;
  double psi_frames = 2;
  // The docking class's delta_slow is divided, and its phi and lambda multiplied, by
  // max(1, frame period / reference_frame_s).
  double reference_frame_s = 1;
  // The rescaling of the three lines above (tau_frames, psi_frames, reference_frame_s)
  // as one switch: false runs the alliance group's values as given. Either way the
  // result's alliance_as_run reports what ran.
  bool frame_scaled_alliance = true;
  bool climb = true;
  // The climb's kernel runs ahead on a second thread while this one runs the rest of the
  // mission, where the run may use two threads (identical results: climbing.cpp); false:
  // one thread, the two kernels in their merged order.
  bool climb_thread = true;
  // The document's team rules were applied (mission/team_rules.hpp): read only by
  // the schema layer, kept so the resolved config says so.
  bool team_rules = false;
  double trace_pose_rate_hz = 2;  // with an observer: pose and battery samples per second
  WorldConfig world;
  behavior::MissionSetParams sets;
  behavior::AllianceConfig alliance;
  ClimbParams climb_params;
  MissionFaults faults;
  // docking-trials only.
  std::int64_t trials = 200;
  std::int64_t threads = 0;
};

}  // namespace gremlins::mission
