#pragma once
// One Gremlin mission (thesis chapters 5-7) on one des::Simulator: robots powered up
// power_interval_s apart elect a MAC leader over the medium (AR-TDMA over the bit-level
// PHY by default), the first robot powered (the MAC leader, and the first docking
// leader) is driven in front of the stairs by a script (placement; the thesis used
// remote control), the others find it and dock one after another under ALLIANCE (the
// eight behaviour sets of src/behavior), the chain climbs (ClimbTrial on the same
// kernel, starting from the charge left after docking) and decouples at the top.
//
// Names (docs/behavior.md, "Mission"): the MAC leader runs the frames; it is the first
// robot powered and is replaced only if it dies (the MAC's own election). The docking
// leader is the robot at the rear of the chain that the next robot docks with; it moves
// back with every dock. The MAC role does not follow the docking leader (the thesis
// describes no hand-over).
//
// The world is world::World (closed-form motion, contacts, optics geometry, the docking
// predicate), the per-robot energy robot::DrivePlant; the radio uses no positions: every
// link is one equal-SNR cell at snr_db (the 5' x 5' arena is within a few metres), so a
// link's quality does not change as robots move.
//
// Random streams: "mission/placement", "mission/robot/<i>/drive" (slip),
// "mission/robot/<i>/estimate", "alliance/update-phase", the medium's and, for the climb,
// "climb/..." (ClimbTrial with prefix "climb/").

#include <algorithm>
#include <cstdint>
#include <string>

#include "behavior/mission_set_params.hpp"
#include "sim/experiments/alliance_params.hpp"
#include "sim/experiments/alliance_world.hpp"
#include "sim/experiments/climb_types.hpp"
#include "sim/experiments/world_params.hpp"
#include "sim/schema.hpp"

namespace gremlins::sim {

class TraceWriter;

// Faults as options (all off by default). Times are mission times [s].
struct MissionFaults {
  // Robot `kill_robot` dies at kill_at_s (-1: nobody). kill_role picks the robot by role
  // at that time instead: "docking_leader", "mac_leader" or "docking" (the robot in the
  // docking class, if any).
  std::int64_t kill_robot = -1;
  std::string kill_role = "none";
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
  // tries fails the taper test, however its approach ended (before, an approach that the
  // fine LED happened to bring back onto the line coupled).
  std::int64_t misaligned_robot = -1;
  double misalignment_m = 0.05;
  double misaligned_until_s = 1e9;  // the plate is straightened then
};

struct MissionConfig : AllianceMedium {
  MissionConfig() { medium = "mac"; }
  std::int64_t robots = 3;
  double power_interval_s = 2;
  double duration_s = 1800;
  // The mission lasts at most max(duration_s, duration_per_robot_s x robots).
  double duration_per_robot_s = 0;
  double limit_s() const {
    return std::max(duration_s, duration_per_robot_s * static_cast<double>(robots));
  }
  std::string search = "methodical";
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
  // frame each) per quadrant request, measured when docking starts (see mission_params.cpp).
  // Default 0 (off): the look already starts when the request is on the air
  // (MissionSensors::requests_sent), so neither the queue nor the frame shortens it.
  double look_frames = 0;
  // ALLIANCE's tau and psi are at least tau_frames and psi_frames frame periods (psi at
  // most lambda), measured when docking starts: a peer's claim is heard once per frame.
  double tau_frames = 2;
  double psi_frames = 2;
  // The docking class's delta_slow is divided, and its phi and lambda multiplied, by
  // max(1, frame period / reference_frame_s) (see mission_params.cpp).
  double reference_frame_s = 1;
  bool climb = true;
  double trace_pose_rate_hz = 2;  // --trace only: pose and battery samples per second
  WorldConfig world;
  behavior::MissionSetParams sets;
  AllianceConfig alliance;
  ClimbParams climb_params;
  MissionFaults faults;
  // docking-trials only.
  std::int64_t trials = 200;
  std::int64_t threads = 0;
};

// The schema (keys, defaults, reasons) of a mission experiment; docking_trials adds
// `trials` and `threads` and drops the climb's keys.
Schema<MissionConfig> mission_schema(bool docking_trials);
void check_mission(const MissionConfig& c, const ConfigSource& src);

// Runs one mission; the climb only if cfg.climb. Returns the metrics and fills `timing`
// (if not null). With `progress`, a line on stderr every 2 s of wall time while docking,
// only when stderr is a terminal.
Json run_mission(const MissionConfig& cfg, std::uint64_t seed, std::uint64_t run,
                 TraceWriter* trace, Json* timing, bool progress = false);

}  // namespace gremlins::sim
