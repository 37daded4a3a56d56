#pragma once
// An ideal broadcast medium for the behaviour layer: every robot broadcasts its latest
// board every rho_i seconds (from a phase it is given), each broadcast reaches every
// other robot `latency_s` later unless lost, independently per (broadcast, receiver)
// with probability `loss`. For unit tests and fast sweeps; the AR-TDMA MAC over the
// bit-level PHY is the realistic medium (mission/mac_comms.hpp).
//
// Delivery is lazy: nothing is scheduled per broadcast. A reader asking at time t sees,
// for each peer, the latest broadcast n with s_n + latency <= t that it did not lose,
// where s_n = on + phase + n rho is the peer's n-th broadcast instant, and the board the
// peer had posted at s_n (its board history). Loss is a hash of (seed key, sender,
// receiver, n), so the outcome does not depend on who asks when, and the medium costs
// nothing per broadcast: an update costs the claimants of its task only. A dead robot
// broadcasts nothing from its death on.
//
// Addressed requests (Comms::send_request) are delivered latency_s after they are sent,
// one kernel event each, unless lost (the same loss probability, drawn from a hash of
// (seed key, sender, receiver, request number) that cannot coincide with a broadcast's);
// a request to or from a dead robot is dropped.
//
// Event-driven readers (Comms::notifies, true when latency_s > 0): next_claims_change
// follows one peer's future broadcasts as its history stands (arrivals, the tau window,
// losses, death, retention) until its claim as the reader hears it changes; with loss 0
// a peer whose last board is out stays unchanged for good, with loss it scans at most
// kScanBroadcasts broadcasts and then answers that instant (the reader looks again).
// A post that changes the fields the model reads, and a death, call every other robot's
// listener with the arrival of the poster's next broadcast, for its old and new task.
// Latency 0 would let a post and a read at one instant depend on their order: such a
// medium does not notify.
//
// Simplification: the posted levels (telemetry) are not kept in the history; a reader
// sees a peer's current levels with any board of its current activation.

#include <cstdint>
#include <vector>

#include "behavior/comms.hpp"
#include "behavior/task_table.hpp"
#include "des/simulator.hpp"

namespace gremlins::behavior {

struct IdealMediumParams {
  double latency_s = 0.01;  // from broadcast to reception
  double loss = 0.0;        // probability that one receiver misses one broadcast
};

class IdealMedium {
 public:
  // `retention_s`: a peer that left a task is forgotten by the task's index this long
  // after its last board showing the task was heard; use at least the largest tau.
  IdealMedium(des::Simulator& sim, const TaskTable& table, IdealMediumParams p,
              std::uint64_t loss_key, double retention_s);
  IdealMedium(const IdealMedium&) = delete;
  IdealMedium& operator=(const IdealMedium&) = delete;

  // Adds robot `id` (ids must be added in ascending order, from 0): broadcasts from
  // now + phase on, every rho_s. The returned endpoint lives as long as the medium.
  Comms& attach(RobotId id, double rho_s, des::Time phase);
  // Robot `id` dies now: no broadcast from now on.
  void kill(RobotId id);
  std::size_t robots() const { return robots_.size(); }
  // Board changes recorded so far (all robots).
  std::uint64_t posts() const { return posts_; }
  // Addressed requests sent and delivered so far (all robots).
  std::uint64_t requests_sent() const { return requests_sent_; }
  std::uint64_t requests_delivered() const { return requests_delivered_; }

 private:
  struct Entry {
    des::Time at;
    Board board;
  };
  struct Robot;
  class Endpoint final : public Comms {
   public:
    Endpoint(IdealMedium& m, RobotId id) : m_(m), id_(id) {}
    void post(const Board& b) override { m_.post(id_, b); }
    void claims(TaskId task, des::Time now, des::Time since, std::vector<PeerClaim>& out) override {
      m_.claims(id_, task, now, since, out);
    }
    double broadcast_period_s() const override;
    bool send_request(RobotId to, std::uint8_t what, std::uint8_t arg) override {
      return m_.send_request(id_, to, what, arg);
    }
    void on_request(RequestHandler h) override { handler_ = std::move(h); }
    const RequestHandler& handler() const { return handler_; }
    bool notifies() const override { return m_.latency_ > des::Time::zero(); }
    des::Time next_claims_change(TaskId task, des::Time now, des::Time tau) override {
      return m_.next_claims_change(id_, task, now, tau);
    }
    void listen(ClaimsListener* l) override { listener_ = l; }
    ClaimsListener* listener() const { return listener_; }
    RobotId id() const { return id_; }

   private:
    IdealMedium& m_;
    RobotId id_;
    RequestHandler handler_;
    ClaimsListener* listener_ = nullptr;
  };
  struct Robot {
    Robot(IdealMedium& m, RobotId id) : endpoint(m, id) {}
    Endpoint endpoint;
    des::Time first, rho;  // first broadcast instant and period
    des::Time dead = des::Time::max();
    std::vector<Entry> history;
    std::vector<bool> listed;  // per task: in claimers_[task]
    // What broadcast n carried does not depend on the reader: the entry in force at s_n
    // and the first broadcast of that activation, cached for the last n asked about.
    std::int64_t view_n = -1;
    std::size_t view_history = 0;
    std::ptrdiff_t view_entry = -1;
    std::int64_t view_n0 = 0;
  };

  void post(RobotId id, const Board& b);
  bool send_request(RobotId from, RobotId to, std::uint8_t what, std::uint8_t arg);
  void claims(RobotId reader, TaskId task, des::Time now, des::Time since,
              std::vector<PeerClaim>& out);
  bool lost(RobotId sender, RobotId receiver, std::int64_t n) const;
  // Peer k's claim on `task` as `reader` hears it at `now` (boards after `since`).
  bool claim_of(RobotId k, RobotId reader, TaskId task, des::Time now, des::Time since,
                PeerClaim& c);
  des::Time next_claims_change(RobotId reader, TaskId task, des::Time now, des::Time tau);
  des::Time next_peer_change(RobotId k, RobotId reader, TaskId task, des::Time now, des::Time tau);
  // Tells every robot but `id` that its claims on `task` may change from `at` on.
  void notify(RobotId id, TaskId task, des::Time at);
  // Arrival of robot r's first broadcast at or after now.
  des::Time next_arrival(const Robot& r) const;
  static constexpr int kScanBroadcasts = 64;
  // Index of the history entry in force at time s (the last with at <= s), or -1.
  static std::ptrdiff_t entry_at(const Robot& r, des::Time s);
  // Sets r.view_* for broadcast n.
  static void view(Robot& r, std::int64_t n);

  des::Simulator& sim_;
  const TaskTable& table_;
  IdealMediumParams p_;
  des::Time latency_, retention_;
  std::uint64_t key_;
  std::uint64_t loss_threshold_;  // lost if hash < threshold
  std::vector<std::unique_ptr<Robot>> robots_;
  std::vector<std::vector<RobotId>> claimers_;  // per task, ascending
  std::uint64_t posts_ = 0;
  std::uint64_t requests_sent_ = 0, requests_delivered_ = 0;
};

}  // namespace gremlins::behavior
