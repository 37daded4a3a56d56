#include "mac/mac.hpp"

#include <algorithm>
#include <cassert>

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
      layout_(t.layout),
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
  if (obs_) obs_->powered(id_, true, sim_.now());
  start_listen(0, radio_.turn_on());
}

void Mac::start_as_leader(const std::vector<RobotId>& members) {
  if (role_ != Role::off) return;
  radio_.power_on();
  if (obs_) obs_->powered(id_, true, sim_.now());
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
  if (obs_) obs_->powered(id_, true, sim_.now());
  role_ = Role::follower;
  leader_ = leader;
  team_size_ = team_size;
  my_slot_ = slot;
  last_sync_ = sim_.now();
  deadline_ = sim_.schedule(radio_.turn_on() + p_.missed_syncs * t_.frame_longest(team_size),
                            priority::slot, [this] { leader_lost(); });
}

void Mac::power_off() {
  if (obs_ && role_ == Role::leader) obs_->stopped_leading(id_, sim_.now());
  if (obs_ && role_ != Role::off) obs_->powered(id_, false, sim_.now());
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
  for (const auto& w : join_windows_) {
    if (at < w.start) continue;
    const std::int64_t j = (at - w.start) / t_.join_reply;
    if (j < w.slots) return w.offset + j;
  }
  return -1;
}

des::Time Mac::join_phase_left(const Message& q) const {
  return static_cast<std::int64_t>(q.slots) * t_.join_reply +
         static_cast<std::int64_t>(q.bursts) * (t_.join_query + t_.join_slots_max * t_.join_reply);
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

}  // namespace gremlins::mac
