#include "mac/mac.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "mac/priorities.hpp"

namespace gremlins::mac {

const char* role_name(Role r) {
  switch (r) {
    case Role::off:
      return "off";
    case Role::listening:
      return "listening";
    case Role::joining:
      return "joining";
    case Role::follower:
      return "follower";
    case Role::leader:
      return "leader";
  }
  return "?";
}

Mac::Mac(des::Simulator& sim, Radio& radio, RobotId id, const MacParams& p, const SlotTiming& t,
         des::Engine rng, MacObserver* observer)
    : sim_(sim),
      radio_(radio),
      id_(id),
      p_(p),
      t_(t),
      layout_(layout_of(p)),
      rng_(std::move(rng)),
      obs_(observer) {
  assert(id <= layout_.max_id());
  leader_ = expecting_ = join_heard_ = join_target_ = layout_.none();
  pending_.accept_id = pending_.removed_id = layout_.none();
  radio_.on_receive([this](const RadioPacket& pk) { receive(pk); });
}

std::vector<RobotId> Mac::members() const {
  std::vector<RobotId> out;
  for (const auto& m : members_)
    if (m.id != layout_.none()) out.push_back(m.id);
  return out;
}

// ---------------------------------------------------------------- sign-boards

void Mac::post(const SignBoard& b) {
  if (!(b == own_)) dirty_ = true;
  own_ = b;
}

std::optional<BoardCopy> Mac::latest(RobotId peer) const {
  if (peer >= have_.size() || !have_[peer]) return std::nullopt;
  return copies_[peer];
}

std::vector<RobotId> Mac::peers() const {
  std::vector<RobotId> out;
  for (std::size_t i = 0; i < have_.size(); ++i)
    if (have_[i]) out.push_back(static_cast<RobotId>(i));
  return out;
}

void Mac::store_board(const Message& m, des::Time at) {
  if (m.id == id_ || m.id >= fleet()) return;
  if (m.id >= have_.size()) {  // bounded by the fleet, never by the wire alone
    have_.resize(m.id + 1u, false);
    copies_.resize(m.id + 1u);
  }
  auto& c = copies_[m.id];
  c.board = m.board;
  c.received = at;
  ++c.updates;
  have_[m.id] = true;
  if (obs_) obs_->board_received(id_, m.id, at);
  if (hook_) hook_(m.id, c);
}

bool Mac::request(const MacRequest& r) {
  if (layout_.requests <= 0 ||
      requests_.size() >= static_cast<std::size_t>(std::max(p_.request_queue, 0))) {
    ++stats_.requests_dropped;
    return false;
  }
  requests_.push_back(r);
  return true;
}

bool Mac::want_data() {
  const bool w = dirty_ || !requests_.empty() || frames_since_sent_ + 1 >= p_.board_refresh_frames;
  if (!w) ++frames_since_sent_;
  return w;
}

// ---------------------------------------------------------------- plumbing

void Mac::send(const Message& m) {
  if (role_ == Role::off) return;
  if (m.type == MsgType::data) {
    dirty_ = false;
    frames_since_sent_ = 0;
    ++stats_.boards_sent;
    if (!requests_.empty()) {
      // Requests are taken from the queue only when they go on the air, so a slot lost to
      // a cancelled frame keeps them for the next one.
      Message d = m;
      d.request_count = 0;
      while (!requests_.empty() &&
             d.request_count < std::min(layout_.requests, kMaxRequestFields)) {
        d.requests[static_cast<std::size_t>(d.request_count++)] = requests_.front();
        requests_.pop_front();
        ++stats_.requests_sent;
      }
      encode(d, layout_, buf_);
      radio_.send(buf_);
      return;
    }
  }
  encode(m, layout_, buf_);
  radio_.send(buf_);
}

void Mac::send_at(des::Time t, const Message& m) {
  sim_.cancel(tx_event_);
  pending_ = m;
  tx_event_ = sim_.schedule_at(t, priority::slot, [this] { send(pending_); });
}

void Mac::cancel_all() {
  sim_.cancel(timer_);
  sim_.cancel(deadline_);
  sim_.cancel(tx_event_);
}

void Mac::power_on() {
  if (role_ != Role::off) return;
  radio_.power_on();
  start_listen(0, radio_.turn_on());
}

void Mac::start_as_leader(const std::vector<RobotId>& members) {
  if (role_ != Role::off) return;
  radio_.power_on();
  role_ = Role::leader;
  leader_ = id_;
  handing_over_ = stepping_down_ = false;
  members_.clear();
  for (const auto r : members) members_.push_back({r});
  timer_ = sim_.schedule(radio_.turn_on(), priority::slot, [this] { start_frame(); });
}

void Mac::start_as_follower(RobotId leader, std::uint32_t team_size, std::uint32_t slot) {
  if (role_ != Role::off) return;
  radio_.power_on();
  role_ = Role::follower;
  leader_ = leader;
  team_size_ = team_size;
  my_slot_ = slot;
  last_sync_ = sim_.now();
  deadline_ = sim_.schedule(radio_.turn_on() + p_.missed_syncs * t_.frame_longest(team_size),
                            priority::slot, [this] { leader_lost(); });
}

void Mac::power_off() {
  cancel_all();
  role_ = Role::off;
  leader_ = layout_.none();
  members_.clear();
  leaving_ = false;
  handing_over_ = stepping_down_ = false;
  requests_.clear();
  radio_.power_off();
}

void Mac::leave() {
  if (role_ == Role::follower && p_.schedule == Schedule::ar_tdma) {
    leaving_ = true;  // sent at the next join query of the leader
    return;
  }
  power_off();
}

bool Mac::hand_over(RobotId to) {
  if (role_ != Role::leader || p_.schedule != Schedule::ar_tdma || to == id_) return false;
  if (std::none_of(members_.begin(), members_.end(), [&](const Member& x) { return x.id == to; }))
    return false;
  handover_to_ = to;
  handing_over_ = true;
  return true;
}

std::uint32_t Mac::fleet() const {
  const std::uint32_t all = static_cast<std::uint32_t>(layout_.max_id()) + 1;
  return p_.fleet_size > 0 ? std::min(p_.fleet_size, all) : all;
}

bool Mac::in_fleet(const Message& m) const {
  const std::uint32_t n = fleet();
  if (m.id >= n) return false;
  switch (m.type) {
    case MsgType::sync:
      if (m.count >= n) return false;
      if (layout_.assignments) {
        if (m.accept_id != layout_.none() && m.accept_id >= n) return false;
        if (m.removed_id != layout_.none() && m.removed_id >= n) return false;
        if (m.slots >= n || m.accept_slot > m.slots) return false;
      }
      return true;
    case MsgType::poll:  // data slot index: at most one per robot
    case MsgType::join_query:
      return m.count <= n;
    default:
      return true;
  }
}

void Mac::receive(const RadioPacket& pk) {
  if (role_ == Role::off) return;
  ++stats_.packets_received;
  if (p_.ignore_phantoms && !pk.carrier) {
    // Receiver noise read as a packet: no robot sent it, so it is neither a message nor
    // a sign of colliding claimants.
    ++stats_.phantoms_ignored;
    return;
  }
  if (pk.corrupt) {
    ++stats_.packets_rejected;
    rejected(pk.arrival);
    return;
  }
  const auto m = decode(pk.data, layout_);
  if (!m || !in_fleet(*m)) {
    ++stats_.packets_rejected;
    rejected(pk.arrival);
    return;
  }
  dispatch(*m, pk.arrival);
}

void Mac::rejected(des::Time at) {
  if (role_ == Role::listening && rank_ < 0) {
    // A packet nobody could use: simultaneous claimants collide. Listen again, with a
    // wider claim window.
    defer_ = std::min(defer_ + 1, 30);
    arm_claim(des::Time::zero());
  } else if (role_ == Role::leader && join_open_ && p_.schedule == Schedule::ar_tdma) {
    const auto j = join_slot_of(at);
    if (j >= 0) join_slot_collided_[static_cast<std::size_t>(j)] = true;
  }
}

std::int64_t Mac::join_slot_of(des::Time at) const {
  if (at < join_window_) return -1;
  const std::int64_t j = (at - join_window_) / t_.join_reply;
  return j < static_cast<std::int64_t>(join_slot_heard_.size()) ? j : -1;
}

void Mac::dispatch(const Message& m, des::Time at) {
  if (m.type == MsgType::data) {
    store_board(m, at);
    if (role_ != Role::off && m.id != id_ && m.id < fleet()) {
      for (int k = 0; k < m.request_count; ++k) {
        const MacRequest& q = m.requests[static_cast<std::size_t>(k)];
        if (q.to != id_) continue;
        ++stats_.requests_received;
        if (request_hook_) request_hook_(m.id, q, at);
      }
    }
  }
  if (m.type == MsgType::leave && role_ != Role::leader) return;
  switch (role_) {
    case Role::off:
      return;
    case Role::listening:
      become_joiner();
      on_joining(m, at);
      return;
    case Role::joining:
      on_joining(m, at);
      return;
    case Role::follower:
      on_follower(m, at);
      return;
    case Role::leader:
      on_leader(m, at);
      return;
  }
}

// ---------------------------------------------------------------- election

void Mac::start_listen(std::size_t members_known, des::Time extra, int rank, std::size_t ranked) {
  cancel_all();
  role_ = Role::listening;
  leader_ = layout_.none();
  rank_ = rank;
  ranked_ = ranked;
  listen_known_ = std::min<std::size_t>(members_known, fleet());
  arm_claim(extra);
}

void Mac::arm_claim(des::Time extra) {
  sim_.cancel(timer_);
  des::Time wait = extra + des::Time::from_seconds(p_.listen_s);
  if (rank_ >= 0) {
    wait += static_cast<std::int64_t>(rank_) * t_.sync;
  } else {
    const std::int64_t k0 = std::max<std::int64_t>(
        p_.claim_slots_min, static_cast<std::int64_t>(p_.claim_slots_per_member) *
                                static_cast<std::int64_t>(listen_known_));
    const std::int64_t cap = std::max<std::int64_t>(k0, p_.claim_slots_max);
    const std::int64_t k = std::min(cap, k0 << std::min(relinquished_ + defer_, 20));
    std::uniform_int_distribution<std::int64_t> u(0, std::max<std::int64_t>(k, 1) - 1);
    wait += (static_cast<std::int64_t>(ranked_) + u(rng_)) * t_.sync;
  }
  timer_ = sim_.schedule(wait, priority::slot, [this] { claim(); });
}

void Mac::claim() {
  if (p_.claim_carrier_sense && radio_.carrier_sensed()) {
    if (rank_ >= 0) {
      timer_ = sim_.schedule(t_.sync, priority::slot, [this] { claim(); });
    } else {
      defer_ = std::min(defer_ + 1, 30);
      arm_claim(des::Time::zero());
    }
    return;
  }
  become_leader();
}

void Mac::become_leader() {
  cancel_all();
  const bool adopt = p_.adopt_team && p_.schedule == Schedule::ar_tdma;
  std::vector<RobotId> team =
      adopt ? (last_polls_.empty() ? heard_polls_ : last_polls_) : std::vector<RobotId>{};
  role_ = Role::leader;
  leader_ = id_;
  members_.clear();
  accept_q_.clear();
  removed_q_.clear();
  for (const auto r : team) {
    if (r == id_) continue;
    bool dup = false;
    for (const auto& x : members_) dup = dup || x.id == r;
    if (!dup) members_.push_back({r});
  }
  last_polls_.clear();
  heard_polls_.clear();
  defer_ = 0;
  rank_ = -1;
  join_k_ = 1;
  join_permit_ = 255;
  backlog_ = 0;
  jitter_frames_ = p_.new_leader_jitter_frames + 1;
  if (obs_) obs_->became_leader(id_, sim_.now());
  start_frame();
}

void Mac::become_joiner() {
  cancel_all();
  poll_rank_ = -1;
  role_ = Role::joining;
  leader_ = layout_.none();
  awaiting_ = false;
  fails_ = 0;
  skip_ = 0;
  in_frame_ = false;
  join_target_ = layout_.none();
  arm_joiner_deadline();
}

void Mac::become_follower(RobotId leader) {
  sim_.cancel(deadline_);
  last_sync_ = sim_.now();
  relinquished_ = 0;
  role_ = Role::follower;
  leader_ = leader;
  awaiting_ = false;
  fails_ = 0;
  defer_ = 0;
  rank_ = -1;
  if (obs_) obs_->joined(id_, leader, sim_.now());
}

void Mac::leader_lost() {
  if (obs_) obs_->leader_lost(id_, sim_.now());
  if (!heard_polls_.empty() && last_polls_.empty()) last_polls_ = heard_polls_;
  // Claim in the order of the leader's poll list, at this robot's position in it.
  const int rank = p_.schedule == Schedule::ar_tdma ? poll_rank_ : -1;
  start_listen(team_size_, des::Time::zero(), rank, team_size_);
}

bool Mac::successor(RobotId claimant) const {
  if (p_.schedule != Schedule::ar_tdma) return false;
  // Its own leader's sync is overdue: a whole longest frame (and the guard) has passed
  // since the last one.
  if (sim_.now() - last_sync_ <= t_.frame_longest(team_size_) + t_.guard) return false;
  const auto in = [claimant](const std::vector<RobotId>& v) {
    return std::find(v.begin(), v.end(), claimant) != v.end();
  };
  return in(last_polls_) || in(heard_polls_);
}

void Mac::arm_leader_deadline(std::uint32_t team_size) {
  sim_.cancel(deadline_);
  const des::Time d = p_.missed_syncs * t_.frame_longest(team_size) + t_.guard;
  deadline_ = sim_.schedule(d, priority::slot, [this] { leader_lost(); });
}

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

void Mac::maybe_join(des::Time slot_start, std::uint32_t slots, std::uint8_t permit) {
  if (skip_ > 0) {
    --skip_;
    return;
  }
  if (permit < 255) {
    std::uniform_int_distribution<int> u(0, 254);
    if (u(rng_) >= permit) return;
  }
  std::uniform_int_distribution<std::uint32_t> pick(0, std::max<std::uint32_t>(slots, 1) - 1);
  Message r;
  r.type = MsgType::join_reply;
  r.id = id_;
  slot_start += static_cast<std::int64_t>(pick(rng_)) * t_.join_reply;
  send_at(slot_start, r);
  awaiting_ = true;
  ++stats_.joins_sent;
  if (obs_) obs_->join_sent(id_, slot_start);
}

// ---------------------------------------------------------------- joining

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
      if (awaiting_) join_failed();
      join_target_ = m.id;
      maybe_join(rd, m.slots, m.permit);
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
  maybe_join(rd + static_cast<std::int64_t>(1 + m.slots) * t_.data, 1, 255);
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
        send_at(rd +
                    static_cast<std::int64_t>(std::max<std::uint32_t>(m.slots, 1)) * t_.join_reply +
                    data_slot_ * t_.data,
                d);
      }
      in_frame_ = false;
      polled_ = false;
      return;
    default:
      return;
  }
}

// ---------------------------------------------------------------- leader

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

void Mac::poll_next() {
  if (poll_i_ < members_.size()) {
    expecting_ = members_[poll_i_].id;
    got_reply_ = false;
    Message p;
    p.type = MsgType::poll;
    p.id = expecting_;
    p.count = grants_;
    send(p);
    timer_ = sim_.schedule(t_.poll + t_.reply, priority::slot, [this] { poll_done(); });
    return;
  }
  Message q;
  q.type = MsgType::join_query;
  q.id = id_;
  q.count = static_cast<std::uint32_t>(members_.size());
  q.slots = join_k_;
  q.permit = join_permit_;
  send(q);
  join_open_ = true;
  join_window_ = sim_.now() + t_.join_query;
  join_slot_heard_.assign(join_k_, layout_.none());
  join_slot_collided_.assign(join_k_, false);
  timer_ = sim_.schedule(t_.join_query + static_cast<std::int64_t>(join_k_) * t_.join_reply,
                         priority::slot, [this] { join_done(); });
}

void Mac::poll_done() {
  expecting_ = layout_.none();
  auto& mb = members_[poll_i_];
  if (!got_reply_) ++grants_;  // reserve: the target may have answered "has data"
  if (got_reply_) {
    mb.misses = 0;
    if (reply_has_data_) ++grants_;
    ++poll_i_;
  } else if (++mb.misses >= p_.missed_polls) {
    const RobotId gone = mb.id;
    members_.erase(members_.begin() + static_cast<std::ptrdiff_t>(poll_i_));
    if (obs_) obs_->member_removed(id_, gone, sim_.now());
  } else {
    ++poll_i_;
  }
  poll_next();
}

void Mac::join_done() {
  join_open_ = false;
  int successes = 0, collisions = 0;
  for (std::size_t j = 0; j < join_slot_heard_.size(); ++j) {
    const RobotId r = join_slot_heard_[j];
    if (r == layout_.none() || r == id_) {
      collisions += join_slot_collided_[j] ? 1 : 0;
      continue;
    }
    ++successes;
    auto it =
        std::find_if(members_.begin(), members_.end(), [&](const Member& x) { return x.id == r; });
    if (it == members_.end()) {
      members_.push_back({r});
      if (obs_) obs_->member_added(id_, r, sim_.now());
    } else {
      it->misses = 0;
    }
  }
  update_join_slots(successes, collisions);
  if (leader_data_) {
    Message d;
    d.type = MsgType::data;
    d.id = id_;
    d.board = own_;
    send(d);
  }
  timer_ = sim_.schedule(static_cast<std::int64_t>(grants_) * t_.data, priority::slot,
                         [this] { end_frame(); });
}

void Mac::update_join_slots(int successes, int collisions) {
  if (p_.join_scheme != JoinScheme::adaptive) return;
  const double q = join_permit_ / 255.0;
  const double contenders = successes + 2.39 * collisions;  // Schoute's estimator
  backlog_ = std::max(0.0, contenders / q - successes);
  const auto kmax = static_cast<double>(t_.join_slots_max);
  join_k_ = static_cast<std::uint32_t>(std::clamp(std::ceil(backlog_), 1.0, kmax));
  const double permit = backlog_ <= join_k_ ? 255.0 : std::floor(255.0 * join_k_ / backlog_);
  join_permit_ = static_cast<std::uint8_t>(std::clamp(permit, 1.0, 255.0));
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

void Mac::sa_data_done() {
  for (auto& x : members_) {
    if (x.id == layout_.none() || !x.announced) continue;
    if (x.heard) {
      x.misses = 0;
    } else if (++x.misses >= p_.missed_polls) {
      const RobotId gone = x.id;
      x = Member{layout_.none()};
      removed_q_.push_back(gone);
      if (obs_) obs_->member_removed(id_, gone, sim_.now());
    }
  }
  join_open_ = true;
  join_heard_ = layout_.none();
  timer_ = sim_.schedule(t_.join_reply, priority::slot, [this] { sa_join_done(); });
}

void Mac::sa_join_done() {
  join_open_ = false;
  const RobotId j = join_heard_;
  if (j != layout_.none() && j != id_) {
    std::size_t slot = members_.size();
    bool existing = false;
    for (std::size_t i = 0; i < members_.size(); ++i) {
      if (members_[i].id == j) {
        slot = i;
        existing = true;
        break;
      }
    }
    if (!existing) {
      for (std::size_t i = 0; i < members_.size(); ++i) {
        if (members_[i].id == layout_.none()) {
          slot = i;
          break;
        }
      }
      if (slot == members_.size()) members_.push_back({j});
      members_[slot] = Member{j, 0, false, false};
      if (obs_) obs_->member_added(id_, j, sim_.now());
    }
    members_[slot].misses = 0;
    bool queued = false;
    for (const auto& a : accept_q_) queued = queued || a.first == j;
    if (!queued) accept_q_.emplace_back(j, static_cast<std::uint32_t>(slot + 1));
  }
  end_frame();
}

}  // namespace gremlins::mac
