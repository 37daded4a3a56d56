#pragma once
// A robot's behavior::Comms over its MAC (medium "mac"): its board goes out through
// mac::Mac::post (sent in its data slot once per frame); received boards are indexed by
// task as they arrive (the MAC's receive hook), so claims() answers from the latest
// board of each peer about the task (marked not current once the peer's boards show
// another task, and dropped tau after it arrived); addressed requests ride in the data slots
// (mac.request_fields). The board carries one inhibition bit per class; Medium refuses a
// table with more classes than that (kMaxBoardClasses).

#include <algorithm>
#include <cstdint>
#include <vector>

#include "behavior/comms.hpp"
#include "behavior/task_table.hpp"
#include "mac/mac.hpp"
#include "mac/team.hpp"

namespace gremlins::mission {

// A robot's Comms over its MAC: boards go out through SignBoardView::post; received
// boards are indexed by task as they arrive (SignBoardView's receive hook).
class MacComms final : public behavior::Comms {
 public:
  MacComms(mac::Mac& view, const behavior::TaskTable& table, const mac::TeamRecorder& rec)
      : view_(view), table_(table), rec_(rec), by_task_(table.task_count() + 1u) {
    view_.set_receive_hook(
        [this](mac::RobotId from, const mac::BoardCopy& c) { receive(from, c); });
    view_.set_request_hook([this](mac::RobotId from, const mac::MacRequest& q, des::Time at) {
      if (!handler_) return;
      behavior::Request r;
      r.from = from;
      r.to = q.to;
      r.what = q.what;
      r.arg = q.arg;
      r.received = at;
      handler_(r);
    });
  }
  void post(const behavior::Board& b) override {
    mac::SignBoard s;
    s.active_set = b.active_set;
    const behavior::TaskId t = table_.task_of(b.active_set);
    const int cls = t ? table_.class_of_task(t) : -1;
    s.inhibited_classes = cls >= 0 && cls < 8 ? static_cast<std::uint8_t>(1u << cls) : 0;
    s.impatience = b.impatience;
    s.acquiescence = b.acquiescence;
    s.completed = b.completed;
    s.instance = b.instance;
    view_.post(s);
  }
  void claims(behavior::TaskId task, des::Time now, des::Time since,
              std::vector<behavior::PeerClaim>& out) override {
    TaskClaims& tc = by_task_[task];
    auto& list = tc.list;
    // The bounds spare the scans that would change nothing: no claim has expired while
    // the oldest is younger than `since`, and all are copied while the newest is at most
    // `now` (same claims, same order as the scans give).
    expire(tc, since);
    if (tc.newest <= now) {
      out.insert(out.end(), list.begin(), list.end());
      return;
    }
    for (const auto& c : list)
      if (c.received <= now) out.push_back(c);
  }
  // Bumped by every change to a task's claims but a receive time (a board arrives once a
  // frame from every peer, and mostly repeats the last).
  std::uint64_t claims_version(behavior::TaskId task, des::Time now, des::Time since) override {
    TaskClaims& tc = by_task_[task];
    expire(tc, since);
    return tc.newest <= now ? tc.version : 0;
  }
  // The MAC's frame period (mac::TeamRecorder::mean_frame_period_s, the mean over
  // consecutive frames of one leadership so far), 0 before the first period.
  double broadcast_period_s() const override { return rec_.mean_frame_period_s().value_or(0); }
  // Requests ride in the data slots (mac.request_fields, at least 1 where requests are
  // used): their latency is the frame's.
  bool send_request(behavior::RobotId to, std::uint8_t what, std::uint8_t arg) override {
    mac::MacRequest q;
    q.to = to;
    q.what = what;
    q.arg = arg;
    return view_.request(q);
  }
  void on_request(RequestHandler h) override { handler_ = std::move(h); }
  std::size_t requests_pending() const override { return view_.requests_pending(); }

 private:
  struct TaskClaims;
  static void expire(TaskClaims& tc, des::Time since) {
    if (tc.oldest > since) return;
    const std::size_t before = tc.list.size();
    std::erase_if(tc.list, [since](const behavior::PeerClaim& c) { return c.received <= since; });
    if (tc.list.size() != before) ++tc.version;
    tc.oldest = des::Time::max();
    for (const auto& c : tc.list) tc.oldest = std::min(tc.oldest, c.received);
  }

  void receive(mac::RobotId from, const mac::BoardCopy& copy) {
    const auto& b = copy.board;
    const behavior::TaskId t =
        b.active_set <= table_.set_count() ? table_.task_of(b.active_set) : behavior::TaskId{0};
    // The peer's claims on other tasks stay until tau after their last board (the
    // window reading) but are no longer current.
    for (std::size_t k = 1; k < by_task_.size(); ++k) {
      if (k == t) continue;
      auto& other = by_task_[k].list;
      auto o = std::lower_bound(
          other.begin(), other.end(), from,
          [](const behavior::PeerClaim& c, mac::RobotId id) { return c.peer < id; });
      if (o != other.end() && o->peer == from && o->current) {
        o->current = false;
        ++by_task_[k].version;
      }
    }
    if (t == 0) return;
    TaskClaims& tc = by_task_[t];
    tc.oldest = std::min(tc.oldest, copy.received);
    tc.newest = std::max(tc.newest, copy.received);
    auto& list = tc.list;
    auto it =
        std::lower_bound(list.begin(), list.end(), from,
                         [](const behavior::PeerClaim& c, mac::RobotId id) { return c.peer < id; });
    if (it == list.end() || it->peer != from) {
      behavior::PeerClaim c;
      c.peer = from;
      it = list.insert(it, c);
      it->set = behavior::kIdle;
      ++tc.version;
    }
    if (!it->current || it->set != b.active_set || it->instance != b.instance) {
      it->first_heard = copy.received;
      ++tc.version;
    } else if (it->completed != b.completed) {
      ++tc.version;
    }
    it->current = true;
    it->set = b.active_set;
    it->instance = b.instance;
    it->completed = b.completed;
    it->received = copy.received;
  }

  mac::Mac& view_;
  RequestHandler handler_;
  const behavior::TaskTable& table_;
  const mac::TeamRecorder& rec_;
  // The claims about one task, by peer, with bounds on their receive times: `oldest` at
  // most the earliest, `newest` at least the latest; `version` (claims_version) bumped by
  // every change but a receive time.
  struct TaskClaims {
    std::vector<behavior::PeerClaim> list;
    des::Time oldest = des::Time::max();
    des::Time newest = des::Time::zero();
    std::uint64_t version = 1;
  };
  std::vector<TaskClaims> by_task_;
};

}  // namespace gremlins::mission
