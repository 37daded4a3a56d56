// Mac: the leader role, what both schedules share: the receive handler and the start
// and end of a frame (mac_ar_tdma.cpp and mac_sync_assigned.cpp run the slots between).

#include "mac/mac.hpp"

#include <algorithm>
#include <random>

#include "mac/priorities.hpp"

namespace gremlins::mac {

void Mac::on_leader(const Message& m, des::Time at) {
  if ((m.type == MsgType::sync || m.type == MsgType::join_query) && m.id != id_) {
    // * the smaller team yields; between equal teams, the lower id
    const std::size_t mine = members_.size();
    if (m.count > mine || (m.count == mine && id_ < m.id)) {
      if (obs_) obs_->yielded(id_, m.id, sim_.now());
      become_joiner();
      on_joining(m, at);
    }
    return;
  }
  if (m.type == MsgType::poll_reply && m.id == expecting_) {
    got_reply_ = true;
    reply_has_data_ = m.has_data;
  } else if (m.type == MsgType::join_reply && join_open_ &&
             p_.schedule == Schedule::sync_assigned) {
    if (join_heard_ == layout_.none()) join_heard_ = m.id;
  } else if (m.type == MsgType::join_reply && join_open_) {
    const auto j = join_slot_of(at);
    if (j < 0) return;
    auto& h = join_slot_heard_[static_cast<std::size_t>(j)];
    if (h == layout_.none()) {
      h = m.id;
    } else if (h != m.id) {
      join_slot_collided_[static_cast<std::size_t>(j)] = true;
    }
  } else if (m.type == MsgType::leave && p_.schedule == Schedule::ar_tdma) {
    const auto it = std::find_if(members_.begin(), members_.end(),
                                 [&](const Member& x) { return x.id == m.id; });
    if (it == members_.end() || !join_open_) return;  // leave requests come in join slots
    members_.erase(it);
    if (obs_) obs_->member_left(id_, m.id, sim_.now());
  } else if (m.type == MsgType::data && p_.schedule == Schedule::sync_assigned) {
    for (auto& x : members_)
      if (x.id == m.id) x.heard = true;
  }
}

void Mac::start_frame() {
  frame_start_ = sim_.now();
  ++seq_;
  ++stats_.frames;
  Message s;
  s.type = MsgType::sync;
  s.id = id_;
  s.seq = seq_;
  s.accept_id = s.removed_id = layout_.none();
  if (p_.schedule == Schedule::sync_assigned) {
    while (!members_.empty() && members_.back().id == layout_.none()) members_.pop_back();
    s.slots = static_cast<std::uint32_t>(members_.size());
    s.count = static_cast<std::uint32_t>(members().size());
    while (!accept_q_.empty() &&
           (accept_q_.front().second > members_.size() ||
            members_[accept_q_.front().second - 1].id != accept_q_.front().first))
      accept_q_.pop_front();  // stale: removed since it was accepted
    if (!accept_q_.empty()) {
      s.accept_id = accept_q_.front().first;
      s.accept_slot = accept_q_.front().second;
      accept_q_.pop_front();
      for (auto& x : members_)
        if (x.id == s.accept_id) x.announced = true;
    }
    while (!removed_q_.empty() &&
           std::any_of(members_.begin(), members_.end(),
                       [&](const Member& x) { return x.id == removed_q_.front(); }))
      removed_q_.pop_front();  // re-accepted since its removal
    if (!removed_q_.empty()) {
      s.removed_id = removed_q_.front();
      removed_q_.pop_front();
    }
    for (auto& x : members_) x.heard = false;
    if (obs_) obs_->frame_started(id_, frame_start_, s.count);
    send(s);
    timer_ = sim_.schedule(t_.sync, priority::slot, [this] {
      Message d;
      d.type = MsgType::data;
      d.id = id_;
      d.board = own_;
      send(d);
      timer_ = sim_.schedule(static_cast<std::int64_t>(1 + members_.size()) * t_.data,
                             priority::slot, [this] { sa_data_done(); });
    });
    return;
  }
  if (handing_over_) {
    // The successor is polled first, so it ranks first in every follower's poll list.
    const auto it = std::find_if(members_.begin(), members_.end(),
                                 [&](const Member& x) { return x.id == handover_to_; });
    if (it != members_.end()) {
      std::rotate(members_.begin(), it, it + 1);
      stepping_down_ = true;
    }
    handing_over_ = false;
  }
  s.count = static_cast<std::uint32_t>(members_.size());
  if (obs_) obs_->frame_started(id_, frame_start_, members_.size());
  send(s);
  poll_i_ = 0;
  leader_data_ = want_data();
  grants_ = leader_data_ ? 1 : 0;
  timer_ = sim_.schedule(t_.sync, priority::slot, [this] { poll_next(); });
}

void Mac::end_frame() {
  if (stepping_down_) {
    // Hand-over: stop leading. The claim waits behind the followers' sync deadline and
    // every ranked claim, so the successor (rank 0) claims first and this robot joins.
    stepping_down_ = false;
    const auto team = static_cast<std::uint32_t>(members_.size());
    const des::Time behind = p_.missed_syncs * t_.frame_longest(team) + t_.guard;
    start_listen(team, behind, -1, team + 1);
    return;
  }
  des::Time next = std::max(sim_.now(), frame_start_ + t_.min_frame_period);
  if (jitter_frames_ > 0) --jitter_frames_;
  lone_frames_ = members().empty() ? lone_frames_ + 1 : 0;
  if (members().empty() && p_.lone_relinquish_frames > 0 &&
      lone_frames_ >= p_.lone_relinquish_frames) {
    ++relinquished_;  // nobody joined: maybe many lone leaders jam each other
    lone_frames_ = 0;
    start_listen(0, des::Time::zero());
    return;
  }
  if (!members().empty()) relinquished_ = 0;
  if (members().empty() || jitter_frames_ > 0) {
    std::uniform_int_distribution<std::int64_t> u(0, std::max(p_.lone_jitter_slots, 1) - 1);
    next += u(rng_) * t_.sync;
  }
  timer_ = sim_.schedule_at(next, priority::slot, [this] { start_frame(); });
}

}  // namespace gremlins::mac
