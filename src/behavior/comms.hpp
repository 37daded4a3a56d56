#pragma once
// The behaviour layer's only view of the radio (DESIGN "mission stack"): post this
// robot's board, and ask which peers were last heard performing a task. Two media
// implement it: behavior::IdealMedium (fixed latency, independent loss, for tests and
// fast sweeps) and the AR-TDMA MAC over the bit-level PHY (mission/mac_comms.hpp).
//
// A task is what the boards' active sets are grouped by (task_table.hpp): a behaviour
// class is one task, a set outside any class is its own task. A medium keeps, per task,
// the peers whose latest received board shows a set of that task, so that a motivation
// update costs the number of claimants of its task, never a scan of all peers.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "behavior/board.hpp"
#include "des/time.hpp"

namespace gremlins::behavior {

using TaskId = std::uint8_t;

// One peer's claim on a task as this robot last heard it.
struct PeerClaim {
  RobotId peer = 0;
  SetId set = kIdle;           // the peer's active set (a set of the task)
  std::uint8_t completed = 0;  // its completed-set mask
  std::uint16_t instance = 0;
  des::Time received;     // receive time of the latest board showing this claim
  des::Time first_heard;  // receive time of the first board showing the peer in `set`
                          // (this activation of it): when the set was first heard
  // The peer's latest board heard still shows this task. false: `received` is the last
  // board about the task within the window, and the peer has since been heard in
  // another task (ClaimRule::window counts such a claim, latest_board does not).
  bool current = true;
  // Filled by the reader (Controller), not the medium: the receive time of the first
  // board from this peer about the task in the current task instance, as the reader's
  // reads saw it (PhiFrom::task).
  des::Time task_first_heard;
};

// An addressed request from one robot to another (thesis 5.3.1: "turn on your port
// quadrant", "partner found", "I will dock"). `what` and `arg` are the caller's codes;
// the medium only carries them.
struct Request {
  RobotId from = 0;
  RobotId to = 0;
  std::uint8_t what = 0;
  std::uint8_t arg = 0;
  des::Time received;  // when it reached `to`
};

// Told by a medium that notifies (Comms::notifies) when a board just posted, or a death,
// may change what claims() returns to this robot about `task` from `at` on.
class ClaimsListener {
 public:
  virtual ~ClaimsListener() = default;
  virtual void claims_may_change(TaskId task, des::Time at) = 0;
};

class Comms {
 public:
  virtual ~Comms() = default;
  // Posts this robot's board; the medium sends it at its next opportunity.
  virtual void post(const Board& b) = 0;
  // Appends to `out` the claims on `task` of every peer whose latest board received at
  // or before `now` that showed a set of `task` arrived after `since` (the caller passes
  // now - tau: older boards mean the peer is taken as gone), with current = false where
  // a later board of the peer showed another task. In ascending peer order.
  virtual void claims(TaskId task, des::Time now, des::Time since, std::vector<PeerClaim>& out) = 0;
  // For readers that skip reads that would change nothing (AllianceParams::reuse_claims):
  // drops the claims on `task` that claims(task, now, since, ...) would drop, then returns
  // a nonzero version of what is left, such that two calls with the same answer bracket no
  // change to those claims other than their receive times (no claim added, dropped, or
  // changed in peer, set, completed, instance, first_heard or current), and every one of
  // them is one claims() would return at `now`. 0: cannot tell (the default: read).
  virtual std::uint64_t claims_version(TaskId /*task*/, des::Time /*now*/, des::Time /*since*/) {
    return 0;
  }
  // The period at which this robot's board reaches its peers, s: rho for the ideal
  // medium, the measured frame period over the MAC (0 while unknown).
  virtual double broadcast_period_s() const = 0;

  // Sends an addressed request to `to` (the medium fills in `from`): the ideal medium
  // delivers it `latency_s` later unless lost, the MAC in this robot's next data slot.
  // Unacknowledged: a lost request is lost, the caller retries on its own timeout.
  // Returns false if the medium could not queue it (the MAC's queue is full, or the
  // layout carries no requests).
  virtual bool send_request(RobotId to, std::uint8_t what, std::uint8_t arg) = 0;
  // Requests accepted by send_request that have not yet gone on the air (over the MAC:
  // still queued for one of this robot's data slots). The ideal medium sends at once (its
  // fixed latency_s is the flight time), so it reports 0.
  virtual std::size_t requests_pending() const { return 0; }
  // Sets the function called for every request addressed to this robot, at its receive
  // time, on the kernel (replaces any earlier one).
  using RequestHandler = std::function<void(const Request&)>;
  virtual void on_request(RequestHandler h) = 0;

  // For event-driven readers (Controller, AllianceParams::event_driven). A medium that
  // notifies answers next_claims_change exactly and calls the listener on every post or
  // death that may change a reader's claims; one that does not (the default, and the
  // MAC) makes its readers update every period.
  virtual bool notifies() const { return false; }
  // The earliest instant after `now` at which claims(task, T, T - tau) may differ from
  // claims(task, now, now - tau) in a field the reader uses (peer, set, completed,
  // instance, first_heard, current), given every board posted so far; Time::max() if
  // none. May be earlier than the change (the reader then reads the same claims again).
  virtual des::Time next_claims_change(TaskId /*task*/, des::Time now, des::Time /*tau*/) {
    return now + des::Time::ns(1);
  }
  // The listener for this robot (nullptr: none). Only where notifies().
  virtual void listen(ClaimsListener* /*l*/) {}
};

}  // namespace gremlins::behavior
