#pragma once
// One robot's ALLIANCE motivational behaviours (thesis 3.2.2) with behaviour classes
// (5.3.2) and the ordering mechanism (5.3.3), driven by the kernel.
//
// Every update_period (from a random phase given to start()) the controller:
// - if a set a is active: checks acquiescence (lambda; psi against the claims on a's task
//   heard within tau, see AcquiesceRule) and sensory feedback (the task no longer
//   applicable ends a); every other motivation stays 0 (activity suppression);
// - if idle: for every task T with entry set e, if e is not applicable m_e = 0; else it
//   reads the claims on T heard within tau (same task instance only; under
//   ClaimRule::latest_board only those the peer's latest board still shows), applies
//   impatience_reset (m_e = 0 the first time a peer is heard in a set of T, once per
//   (peer, set, instance), or under ResetRule::once_per_peer once per (peer, instance))
//   or adds impatience * dt, and then activates the set whose m
//   reached theta (highest m / theta; ties to the lower set id). One set at a time.
// Between updates, the active set's action (BehaviorSet) reports completion or failure:
// completing set n of a class marks it in the completed mask and raises m of set n+1 to
// theta, which activates it at once (same instant, no update needed); completing the last
// set, failing, or giving up leaves the class and clears the mask. Boards are posted on
// every change of the fields the model reads, and with levels at every update if
// post_levels is on.
// Ties between robots: each robot's update is its own kernel event; robots whose updates
// fall on the same instant run in the order their start() was called (kernel FIFO), and
// a claim becomes visible to others only through the medium (its latency, at least one
// broadcast), so the random phases decide who crosses first.

#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "behavior/alliance_params.hpp"
#include "behavior/comms.hpp"
#include "behavior/motivation.hpp"
#include "behavior/observer.hpp"
#include "behavior/sensors.hpp"
#include "behavior/task_table.hpp"
#include "des/simulator.hpp"

namespace gremlins::behavior {

class Controller {
 public:
  // `table`, `comms`, `sensors` and `observer` must outlive the controller.
  Controller(des::Simulator& sim, RobotId id, const TaskTable& table, AllianceParams params,
             Comms& comms, Sensors& sensors, AllianceObserver* observer = nullptr);
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  // The action run while `s` is active (none: the set only changes the board).
  void set_action(SetId s, BehaviorSet* action);
  // First update at now + phase (0 <= phase < update_period), then every update_period.
  void start(des::Time phase);
  // The robot stops (dies): its active set ends (EndCause::stopped), no more updates or
  // posts.
  void stop();
  // Scenario set-up: activates `s` now, as if its motivation had just reached theta.
  void activate_now(SetId s);
  // From the active set's action: it finished (complete) or gave up by its own sensing
  // (fail). Ignored unless `s` is the active set.
  void complete(SetId s);
  void fail(SetId s);
  // A new occurrence of `task` (the mission: a new docking leader). Peers are counted
  // for impatience_reset once per (peer, set, instance) or (peer, instance); claims of other
  // instances are not this task. Ends the active set if it belongs to the task's old instance.
  void set_instance(TaskId task, std::uint16_t instance);

  RobotId id() const { return id_; }
  bool running() const { return running_; }
  SetId active() const { return active_; }
  double motivation(SetId s) const { return m_[s]; }
  std::uint8_t completed() const { return completed_; }
  const Board& board() const { return board_; }
  const AllianceParams& params() const { return p_; }
  const TaskTable& table() const { return table_; }
  // Time the active set was activated.
  des::Time activated_at() const { return activated_at_; }

 private:
  void update();
  void update_idle(des::Time now);
  void update_active(des::Time now);
  void read_claims(TaskId t, des::Time now);
  // What impatience_reset counts once: (peer, set, instance) or (peer, instance).
  std::uint64_t reset_key(const PeerClaim& c) const;
  void activate(SetId s, ActivationCause cause);
  void end_active(EndCause cause);
  void note(SetId s, double rate, RateReason reason, bool always = false);
  void post();

  des::Simulator& sim_;
  RobotId id_;
  const TaskTable& table_;
  AllianceParams p_;
  Comms& comms_;
  Sensors& sensors_;
  AllianceObserver* obs_;
  std::vector<BehaviorSet*> actions_;  // index = set id

  struct Traced {
    double rate = -1;
    RateReason reason = RateReason::fast;
    bool valid = false;
  };
  std::vector<double> m_;       // index = set id
  std::vector<Traced> traced_;  // index = set id
  struct TaskState {
    std::uint16_t instance = 0;
    std::unordered_set<std::uint64_t> heard;  // reset_key()s already counted
    // Per peer: its first board about the task in this instance (PhiFrom::task).
    std::unordered_map<RobotId, des::Time> first_heard;
  };
  std::vector<TaskState> tasks_;  // index = task id
  std::vector<PeerClaim> claims_;
  std::vector<SetId> candidates_;

  des::Time period_, tau_;
  double dt_s_;
  des::EventId timer_;
  bool running_ = false;
  SetId active_ = kIdle;
  des::Time activated_at_, task_entered_;
  std::uint8_t completed_ = 0;
  Board board_;
};

}  // namespace gremlins::behavior
