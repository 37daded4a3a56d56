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
// broadcast), so the random phases decide who crosses first. Updates run at the kernel's
// priority::last: after every other event of their instant (a world change, a stage's
// completion, a request at that instant is seen by the update at that instant).
//
// Event-driven updates (AllianceParams::event_driven, controller_events.cpp). Between two
// inputs an update either changes nothing the model reads, or adds rate * dt to m. Such
// updates are not run: the controller runs only the updates at which an input may have
// changed (a board becoming visible or going out of tau, found from the medium's
// next_claims_change and its listener calls; phi running out; lambda and psi; sensory
// feedback, from inputs_changed(); an activation, completion, failure, instance change)
// or at which a motivation reaches theta (found by stepping the same additions ahead,
// from a point a safe margin before the closed-form estimate). Within such an update only
// the tasks whose inputs may have changed are read; the others are caught up by
// repeating the skipped `m += rate * dt` additions, in order, when next needed. The
// updates run at the same instants and priority as the reference ones, so traces,
// results and event order at an instant are the same as with event_driven false. Posted
// levels are computed when a board is posted or read (board()), not at every update.
// Used only where the Comms and the Sensors notify (else every update runs) and only for
// a robot whose update instants no other robot shares (two robots updating at one
// instant run in their start() order, which only the per-update path keeps: a robot
// started on the update instants of a running robot makes both per-update from then on;
// started later than that robot's first update, the order at their shared instants is
// that of the per-update path only if no other event is scheduled for them in between).

#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "behavior/alliance_params.hpp"
#include "behavior/comms.hpp"
#include "behavior/key_set.hpp"
#include "behavior/motivation.hpp"
#include "behavior/observer.hpp"
#include "behavior/sensors.hpp"
#include "behavior/task_table.hpp"
#include "des/simulator.hpp"

namespace gremlins::behavior {

class Controller final : private ClaimsListener {
 public:
  // `table`, `comms`, `sensors` and `observer` must outlive the controller.
  Controller(des::Simulator& sim, RobotId id, const TaskTable& table, AllianceParams params,
             Comms& comms, Sensors& sensors, AllianceObserver* observer = nullptr);
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;
  ~Controller() override;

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
  // What the Sensors answer may have changed now (Sensors::notifies): an event-driven
  // controller reads them again at its next update. No effect on the per-update path.
  void inputs_changed();

  // Whether updates are event-driven now (see above).
  bool event_driven() const { return lazy_; }
  RobotId id() const { return id_; }
  bool running() const { return running_; }
  SetId active() const { return active_; }
  // m_s after the updates at or before now().
  double motivation(SetId s) const;
  std::uint8_t completed() const { return completed_; }
  // The board as last posted, with the levels of the last post (per-update path: the
  // last update or state change at or before now()).
  Board board() const;
  const AllianceParams& params() const { return p_; }
  const TaskTable& table() const { return table_; }
  // Time the active set was activated.
  des::Time activated_at() const { return activated_at_; }

 private:
  void update();
  void update_idle(des::Time now);
  // One task's share of an idle update; true if its entry reached theta.
  bool step_task(TaskId t, des::Time now);
  void update_active(des::Time now);
  void read_claims(TaskId t, des::Time now);
  // What impatience_reset counts once: (peer, set, instance) or (peer, instance).
  std::uint64_t reset_key(const PeerClaim& c) const;
  void activate(SetId s, ActivationCause cause);
  void end_active(EndCause cause);
  void note(SetId s, double rate, RateReason reason, bool always = false);
  void post();

  // Event-driven path (controller_events.cpp).
  static constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();
  void tick();
  void wake();
  void plan_task(TaskId t, std::int64_t k);
  void plan_active(std::int64_t k);
  void catch_up(TaskId t, std::int64_t k);
  void touch();
  void schedule_wake(std::int64_t k);
  void claims_may_change(TaskId task, des::Time at) override;
  // Grid index arithmetic: update k runs at origin_ + k * period_.
  des::Time at_index(std::int64_t k) const;
  std::int64_t index_at_or_after(des::Time t) const;
  std::int64_t first_unrun() const;
  void enter_registry();
  void leave_registry();
  void to_per_update();
  void freeze();
  std::int64_t last_at_or_before_now() const;
  double m_after(SetId s, std::int64_t k) const;
  Board board_after(std::int64_t k) const;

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
    PeerKeySet heard;  // reset_key()s already counted, by peer
    // Per peer: its first board about the task in this instance (PhiFrom::task).
    std::unordered_map<RobotId, des::Time> first_heard;
  };
  std::vector<TaskState> tasks_;  // index = task id
  std::vector<PeerClaim> claims_;
  std::vector<SetId> candidates_;
  // The active set's last claims reading (AllianceParams::reuse_claims): the task, the
  // medium's claims_version after it and the acquiescence regime it ran in, kept only if
  // it gave no; version 0 = none (every change of set or instance forgets it).
  struct LastRead {
    TaskId task = 0;
    std::uint64_t version = 0;
    AcquiesceRegime regime = AcquiesceRegime::quiet;
  };
  LastRead last_read_;

  des::Time period_, tau_;
  double dt_s_;
  des::EventId timer_;
  bool running_ = false;
  SetId active_ = kIdle;
  des::Time activated_at_, task_entered_;
  std::uint8_t completed_ = 0;
  Board board_;
  des::Time posted_at_;

  bool lazy_ = false;
  bool registered_ = false;
  des::Time origin_;
  std::int64_t done_ = -1;        // last update index run (earlier skipped ones count as run)
  std::int64_t wake_k_ = kNever;  // index of the pending update event
  struct Lazy {
    std::int64_t sync = -1;     // m of the entry is its value after update `sync`
    std::int64_t due = kNever;  // first update at which the task must be read
    bool adds = false;          // updates after `sync` add rate * dt
    bool applicable = true;     // as last read
    bool reset = false;         // the last read reset m (the next notes the rate again)
    double rate = 0;
  };
  std::vector<Lazy> lazy_tasks_;  // index = task id
  std::int64_t active_due_ = kNever;
};

// The reference update's addition, shared by both paths so that they round alike.
inline double add_step(double m, double rate, double dt) {
  return m + rate * dt;
}

}  // namespace gremlins::behavior
