// Mac: the joining and follower roles (both schedules).

#include "mac/mac.hpp"

#include <algorithm>
#include <random>

#include "mac/priorities.hpp"

namespace gremlins::mac {

// ---------------------------------------------------------------- joining

void Mac::arm_joiner_deadline() {
  sim_.cancel(deadline_);
  const des::Time d = std::max(des::Time::from_seconds(p_.listen_s),
                               p_.missed_syncs * t_.frame_longest(team_size_));
  deadline_ = sim_.schedule(d, priority::slot, [this] { start_listen(team_size_, {}); });
}

void Mac::join_failed() {
  awaiting_ = false;
  fails_ = std::min(fails_ + 1, 1 << 20);
  const bool beb = p_.join_scheme == JoinScheme::thesis || p_.schedule == Schedule::sync_assigned;
  if (beb) {
    const std::int64_t w = std::min<std::int64_t>(
        p_.join_backoff_max, std::int64_t{p_.join_backoff_initial} << std::min(fails_ - 1, 30));
    std::uniform_int_distribution<std::int64_t> u(0, std::max<std::int64_t>(w, 1) - 1);
    skip_ = static_cast<int>(u(rng_));
  }
  if (obs_) obs_->join_failed(id_, sim_.now());
}

void Mac::maybe_join(des::Time slot_start, const Message& query) {
  if (skip_ > 0) {
    --skip_;
    return;
  }
  if (query.permit < 255) {
    std::uniform_int_distribution<int> u(0, 254);
    if (u(rng_) >= query.permit) return;
  }
  // One slot drawn uniformly over this query's slots and those of the bursts after it
  // (each of join_slots_max slots, after its own query).
  const std::int64_t here = std::max<std::int64_t>(query.slots, 1);
  const std::int64_t kb = t_.join_slots_max;
  std::uniform_int_distribution<std::int64_t> pick(0, here + query.bursts * kb - 1);
  const std::int64_t s = pick(rng_);
  if (s < here) {
    slot_start += s * t_.join_reply;
  } else {
    const std::int64_t later = s - here;
    slot_start += here * t_.join_reply + (later / kb) * (t_.join_query + kb * t_.join_reply) +
                  t_.join_query + (later % kb) * t_.join_reply;
  }
  Message r;
  r.type = MsgType::join_reply;
  r.id = id_;
  send_at(slot_start, r);
  awaiting_ = true;
  ++stats_.joins_sent;
  if (obs_) obs_->join_sent(id_, slot_start);
}

void Mac::on_joining(const Message& m, des::Time at) {
  if (m.type == MsgType::sync || m.type == MsgType::join_query) team_size_ = m.count;
  arm_joiner_deadline();
  const des::Time rd = at + t_.response_delay();
  if (p_.schedule == Schedule::ar_tdma) {
    if (m.type == MsgType::sync) join_target_ = m.id;
    if (m.type == MsgType::poll && m.id == id_ && join_target_ != layout_.none()) {
      become_follower(join_target_);
      arm_leader_deadline(team_size_);
      in_frame_ = true;  // polled: inside the frame of the leader it joined
      polled_ = false;
      polls_after_own_ = -1;
      on_follower(m, at);
      return;
    }
    if (m.type == MsgType::join_query) {
      // * bursts: a later query of the join phase already answered (or declined) is not a
      // new chance, nor a failed join
      if (at < join_phase_end_) return;
      join_phase_end_ = rd + join_phase_left(m);
      if (awaiting_) join_failed();
      join_target_ = m.id;
      maybe_join(rd, m);
    }
    return;
  }
  if (m.type != MsgType::sync) return;
  if (m.accept_id == id_ && m.accept_slot >= 1 && m.accept_slot <= m.slots) {
    become_follower(m.id);
    on_follower(m, at);
    return;
  }
  if (awaiting_) join_failed();
  join_target_ = m.id;
  Message one;  // one join slot after the data slots
  one.type = MsgType::join_query;
  one.slots = 1;
  maybe_join(rd + static_cast<std::int64_t>(1 + m.slots) * t_.data, one);
}

// ---------------------------------------------------------------- follower

void Mac::on_follower(const Message& m, des::Time at) {
  const des::Time rd = at + t_.response_delay();
  const bool mine = m.id == leader_;
  if (p_.schedule == Schedule::sync_assigned) {
    if (m.type != MsgType::sync || !mine) return;
    team_size_ = m.count;
    arm_leader_deadline(m.slots);
    if (m.accept_id == id_ && m.accept_slot >= 1 && m.accept_slot <= m.slots) {
      my_slot_ = m.accept_slot;  // an accept overrides a removal in the same sync
    } else if (m.removed_id == id_) {
      my_slot_ = 0;
    }
    if (my_slot_ == 0 || my_slot_ > m.slots) {
      become_joiner();
      on_joining(m, at);
      return;
    }
    Message d;
    d.type = MsgType::data;
    d.id = id_;
    d.board = own_;
    send_at(rd + static_cast<std::int64_t>(my_slot_) * t_.data, d);
    return;
  }
  switch (m.type) {
    case MsgType::sync:
      if (!mine &&
          (m.count > team_size_ || (m.count == team_size_ && m.id > leader_) || successor(m.id))) {
        // * the smaller team yields (equal teams: the lower id): follow the other leader
        // (an adopted team is in its list; otherwise this robot is not polled there and
        // rejoins at its join query)
        // * a teammate that leads after this robot's own leader missed a sync succeeds it
        leader_ = m.id;
        if (obs_) obs_->joined(id_, leader_, sim_.now());
      } else if (!mine) {
        return;
      }
      team_size_ = m.count;
      arm_leader_deadline(m.count);
      last_sync_ = sim_.now();
      in_frame_ = true;
      polled_ = false;
      polls_after_own_ = -1;
      last_polls_.swap(heard_polls_);
      heard_polls_.clear();
      return;
    case MsgType::poll: {
      if (!in_frame_) return;  // not inside a frame of this robot's leader
      heard_polls_.push_back(m.id);
      if (m.id != id_) {
        if (polls_after_own_ >= 0) ++polls_after_own_;
        return;
      }
      polls_after_own_ = 0;
      polled_ = true;
      Message r;
      r.type = MsgType::poll_reply;
      r.id = id_;
      r.has_data = want_data();
      data_slot_ = r.has_data ? static_cast<std::int64_t>(m.count) : -1;
      send_at(rd, r);
      return;
    }
    case MsgType::join_query:
      if (!mine) return;
      team_size_ = m.count;
      // position in the poll list: the members less those polled after this robot (a
      // count that polls missed before this robot's own cannot spoil)
      if (polled_ && polls_after_own_ >= 0)
        poll_rank_ = std::max(0, static_cast<int>(m.count) - 1 - polls_after_own_);
      if (in_frame_ && !polled_) {
        become_joiner();
        on_joining(m, at);
        return;
      }
      if (leaving_) {
        std::uniform_int_distribution<std::uint32_t> pick(0,
                                                          std::max<std::uint32_t>(m.slots, 1) - 1);
        const des::Time slot = rd + static_cast<std::int64_t>(pick(rng_)) * t_.join_reply;
        Message l;
        l.type = MsgType::leave;
        l.id = id_;
        send_at(slot, l);
        timer_ = sim_.schedule_at(slot + t_.join_reply, priority::slot, [this] { power_off(); });
        in_frame_ = false;
        return;
      }
      if (polled_ && data_slot_ >= 0) {
        Message d;
        d.type = MsgType::data;
        d.id = id_;
        d.board = own_;
        send_at(rd + join_phase_left(m) + data_slot_ * t_.data, d);
      }
      in_frame_ = false;
      polled_ = false;
      return;
    default:
      return;
  }
}

}  // namespace gremlins::mac
