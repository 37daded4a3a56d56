// Mac: the slots of an ar_tdma leader's frame: polls, join slots, data slots.

#include "mac/mac.hpp"

#include <algorithm>
#include <cmath>

#include "mac/priorities.hpp"

namespace gremlins::mac {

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

}  // namespace gremlins::mac
