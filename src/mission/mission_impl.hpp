#pragma once
// The mission's insides (mission.hpp is the interface): RobotIo, one robot as its
// controller sees it, and Mission, the run of figure 5.2's phases on one kernel. Only
// the mission's own .cpp files include this header; they share it this way:
//   mission.cpp        construction, power-up and election, the run, the result
//   robot_io.cpp       sensors and actuators over the world and the drive plant
//   world_driver.cpp   the world's predictions as kernel events, request delivery
//   scripts.cpp        scripted moves: placement, retreat, the lane exit
//   docking.cpp        the docking phase: ALLIANCE's start, the docking log, dock done
//   faults.cpp         kills and their successors, deafness, the brown-out monitor
//   climbing.cpp       the climb on the docked chain and the decoupling
// Ties: every mission event is scheduled at des's normal priority, so events at one
// instant run in the order they were scheduled; the order of schedule calls is part of
// the model.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "behavior/controller.hpp"
#include "behavior/mission_fsm.hpp"
#include "behavior/mission_set.hpp"
#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "mission/class_occupancy.hpp"
#include "mission/mission.hpp"
#include "mission/table.hpp"
#include "robot/drive_plant.hpp"
#include "world/world.hpp"

namespace gremlins::mission::detail {

class Mission;

// Charge drawn [Ah] from the start charge at the start of a phase, per robot.
enum class PhaseMark { placement, docking, climbing };

// One robot as the controller sees it: the mission's sensors and actuators over the world
// and the drive plant, and ALLIANCE's sensory feedback (applicable).
class RobotIo final : public behavior::MissionSensors,
                      public behavior::MissionActuators,
                      public behavior::Sensors {
 public:
  RobotIo(Mission& m, int id);
  std::uint8_t receivers() override;
  behavior::BumperState bumpers() override;
  std::optional<behavior::RelativePose> leader_estimate() override;
  behavior::RobotId docking_leader() const override;
  bool requests_sent() const override;
  double odometer_m() override;
  double wheel_track_m() const override;
  void drive(double distance_m) override;
  void turn(double angle_rad) override;
  void forward() override;
  void halt() override;
  void set_leds(std::uint8_t quadrants, bool fine) override;
  void request(behavior::RobotId to, behavior::MissionRequest what, int arg) override;
  void perform_dock(behavior::RobotId leader) override;
  bool applicable(behavior::TaskId task, behavior::SetId entry) const override;
  // A peer's current board in this instance of the docking task, heard within tau
  // (search_policy sequential).
  bool hears_peer_docking() const;

  behavior::MissionSet* active_set() const;
  void command(double dl, double dr, double distance_revs);
  void enter(behavior::MissionState s);
  int id() const { return id_; }
  // The charge drawn since power-up [Ah].
  double drawn_since_start_ah(double t) const { return plant->charge_drawn_ah(t) - q0_ah; }

  Mission& m_;
  int id_;
  std::unique_ptr<robot::DrivePlant> plant;
  std::unique_ptr<behavior::Controller> ctl;
  behavior::MissionMemory mem;
  std::vector<std::unique_ptr<behavior::MissionSet>> sets;  // index set - 1
  behavior::MissionFsm fsm;
  des::Engine est_rng;
  des::Engine ir_rng;     // the receiver modules' misses and false detections
  double ir_read_s = -1;  // time of the last latch read (-1: none yet)
  // alive: not dead; coupled: this robot docked to the chain as a follower.
  bool alive = true, coupled = false, scripted = false;
  std::function<void()> script_next;
  des::EventId motion_ev, world_ev, dock_ev;
  std::uint8_t last_ir = 0;
  behavior::BumperState last_bumpers{};
  double q0_ah = 0;
  std::array<double, 3> phase_q{};                  // drawn since start at each PhaseMark [Ah]
  double climb_q = 0;                               // the climb's own charge [Ah]
  mutable std::vector<behavior::PeerClaim> heard_;  // scratch of hears_peer_docking
};

class Mission final : public behavior::AllianceObserver {
 public:
  Mission(const MissionConfig& cfg, std::uint64_t seed, std::uint64_t run, MissionObserver* obs,
          const ProgressFn& progress);
  MissionResult run();

  // mission.cpp
  // False if a robot found no free spot (the mission then ends at once).
  bool make_robots();
  void make_controllers();
  void power_up();
  void on_frame(const mac::TeamRecorder::Frame& f, des::Time last_on);
  void mark_phase(PhaseMark k);
  void sample();
  MissionResult result() const;
  behavior::AllianceParams alliance_params(int r) const;
  // A request's latency at most, for scaling timeouts: the mean frame period over the
  // MAC (0.5 s before the first period), ideal.latency_s on the ideal medium.
  double request_latency_s() const;
  double t() const { return sim_.now().to_seconds(); }
  int living() const {
    int n = 0;
    for (const auto& r : robots_) n += r->alive;
    return n;
  }
  RobotIo& robot(int id) { return *robots_[static_cast<std::size_t>(id)]; }
  // Reports the pose of robot id to the observer.
  void pose_changed(int id);
  void battery_now(RobotIo& r);

  // world_driver.cpp: the one place where world predictions are made: every robot whose
  // prediction `id`'s change makes stale is re-predicted and its next world event
  // scheduled.
  void predict(int id);
  void world_event(int id, world::WorldEventKind k);
  void deliver(int from, int to, behavior::MissionRequest what, int arg);

  // scripts.cpp
  void start_placement();
  // A robot whose docking attempt failed backs off retreat_back_m, turns left and drives
  // retreat_side_m, off the leader's centre line, before it may search again.
  void retreat(int id);
  // A robot that has found the docking leader and waits outside the docking class, or has
  // just retreated from a failed attempt, keeps out of the lane (wait_lane_m,
  // wait_behind_m): a scripted move across it.
  void keep_clear(int id, bool retreated = false);
  // A scripted move of robot r: each of `moves` starts one drive or turn, the next runs
  // when it ends (motion done or contact); then the robot is released and `done` runs.
  void run_script(RobotIo& r, std::vector<std::function<void()>> moves,
                  std::function<void()> done = {});

  // docking.cpp
  void start_docking();
  void dock_done(int follower, int leader);
  // Every robot forgets the leader it found and sees a new instance of the docking task.
  void new_docking_instance();
  void activated(behavior::RobotId r, behavior::SetId s, des::Time t,
                 behavior::ActivationCause c) override;
  void deactivated(behavior::RobotId r, behavior::SetId s, des::Time t,
                   behavior::EndCause c) override;
  void motivation(behavior::RobotId r, behavior::SetId s, des::Time t, double m, double rate,
                  double theta, behavior::RateReason reason) override {
    if (obs_) obs_->motivation(r, s, t, m, rate, theta, reason);
  }
  void claim_heard(behavior::RobotId a, behavior::RobotId b, behavior::SetId s,
                   des::Time t) override {
    if (obs_) obs_->claim_heard(a, b, s, t);
  }

  // faults.cpp
  void schedule_faults();
  void apply_kill_fault();
  void monitor();
  // Robot id dies (cause: died or brown_out): it stops where it is, its radio falls
  // silent, and the plan goes on without it (faults.cpp says how).
  void kill(int id, FaultEventKind cause, const std::string& detail);
  void record(std::optional<int> robot, FaultEventKind event, std::string detail);
  // Every living robot is in the chain of the docking leader: the docking phase is over.
  bool chain_complete() const;
  // Ends the docking phase with the chain as it is (the climb follows).
  void chain_formed();
  // A dead robot not in the chain stands in the slot behind the docking leader where the
  // next robot would couple (its centre inside that footprint): returns it, or -1.
  int blocking_rear() const;

  // climbing.cpp
  void climb();
  // The climb's trial on its own kernel beside sim_, in their merged order (climbing.cpp).
  struct ClimbRun;
  class ClimbAhead;
  struct StopClimbAhead {  // deletes a ClimbAhead (complete in climbing.cpp only)
    void operator()(ClimbAhead* a) const;
  };
  // Whether the climb will run ahead on a second thread (threads, climb_thread, no observer,
  // no event or wall-clock budget); fixed for the run.
  bool climb_may_run_ahead() const;
  // Starts the climb's thread (climb_ahead_), which prepares the climb until it begins.
  void start_climb_thread();
  // The climb's parameters for a chain of `members` (its gait generated if the configured
  // table is for another size), without the start charges.
  ClimbParams climb_params_for(int members) const;
  // A new trial of c on `kernel` (a fresh one if null), started.
  void begin_climb(ClimbRun& c, std::unique_ptr<des::Simulator> kernel = nullptr);
  void run_climb_merged(ClimbRun& c);
  void run_climb_ahead(ClimbRun& c);
  void fail_climb(ClimbRun& c, int dead);
  int dead_member(const std::vector<int>& chain);
  // A chain member that died since the climb last looked (-1: none); scans the chain only
  // after a death (kill records each one in dead_), not at every event.
  int died_in_chain(ClimbRun& c);

  const MissionConfig& cfg_;
  int n_;
  des::RandomStreams streams_;
  behavior::TaskTable table_;
  Medium medium_;
  des::Simulator& sim_;
  world::World world_;
  MissionObserver* obs_;
  ProgressFn progress_;
  double side_ = 0;                  // the arena's side [m]
  double last_frame_s_ = 0;          // the latest frame period (TeamRecorder's definition) [s]
  behavior::MissionSetParams sets_;  // cfg_.sets, look_s scaled with the frame (look_frames)
  std::uint64_t trace_ticks_ = 0;    // kernel events of the observer's sampling (not counted)
  std::uint64_t climb_events_ = 0;   // events of the climb's own kernel (counted)
  unsigned threads_ = 1;             // threads the run may use (run_mission)
  bool climb_ahead_ran_ = false;     // the climb ran ahead on a second thread
  std::vector<std::unique_ptr<RobotIo>> robots_;
  std::vector<int> affected_;
  bool placement_started_ = false;

  behavior::MissionState phase_ = behavior::MissionState::power_up;
  int mac_leader_ = -1, docking_leader_ = -1;
  int mac_leader_now_ = -1;          // leader of the latest MAC frame
  std::uint64_t mac_handovers_ = 0;  // hand-overs started (mac_follows_docking_leader)
  std::optional<double> election_s_, placement_s_, chain_s_;
  // The placed docking leader's distance from its goal [m] and heading error [rad].
  std::optional<double> placement_error_m_, placement_heading_rad_;
  std::vector<DockRecord> docks_;
  DockRecord current_;
  ClassOccupancy occupancy_;  // of the docking class
  std::uint16_t instance_ = 0;
  std::string end_reason_ = "time_limit";
  std::vector<FaultEvent> events_;
  std::vector<int> dead_;  // in the order they died
  std::optional<ClimbSummary> climb_;
  std::optional<AllianceAsRun> alliance_as_run_;
  std::uint64_t couplings_tried_ = 0, couplings_missed_ = 0;
  std::uint64_t requests_unsent_ = 0;  // requests the medium could not queue
  std::vector<double> deaf_until_;
  // The climb's solver memory, carried from a trial to its replay (and prepared by the
  // climb's thread while the mission runs up to the climb).
  ClimbWorkspace climb_workspace_;
  // The climb's thread, where the climb runs ahead (last: it is stopped and joined first).
  std::unique_ptr<ClimbAhead, StopClimbAhead> climb_ahead_;
};

}  // namespace gremlins::mission::detail
