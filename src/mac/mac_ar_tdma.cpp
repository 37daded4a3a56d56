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
  join_open_ = true;
  join_slot_heard_.assign(join_k_, layout_.none());
  join_slot_collided_.assign(join_k_, false);
  join_windows_.clear();
  open_join_burst(t_.join_bursts_for(join_k_) - 1);
}

void Mac::open_join_burst(std::int64_t left) {
  // The first burst has what the full bursts after it leave of the frame's join_k_ slots.
  const std::int64_t offset =
      join_windows_.empty() ? 0 : join_windows_.back().offset + join_windows_.back().slots;
  const std::int64_t k = static_cast<std::int64_t>(join_k_) - offset - left * t_.join_slots_max;
  Message q;
  q.type = MsgType::join_query;
  q.id = id_;
  q.count = static_cast<std::uint32_t>(members_.size());
  q.slots = static_cast<std::uint32_t>(k);
  q.permit = join_permit_;
  q.bursts = static_cast<std::uint8_t>(left);
  send(q);
  join_windows_.push_back({sim_.now() + t_.join_query, offset, k});
  timer_ = sim_.schedule(t_.join_query + k * t_.join_reply, priority::slot, [this, left] {
    if (left > 0) {
      open_join_burst(left - 1);
    } else {
      join_done();
    }
  });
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
  if (p_.join_scheme == JoinScheme::thesis) return;
  const double q = join_permit_ / 255.0;
  const double contenders = successes + 2.39 * collisions;  // Schoute's estimator
  backlog_ = std::max(0.0, contenders / q - successes);
  const auto members = static_cast<std::int64_t>(members_.size());
  const auto kmax = static_cast<double>(t_.join_slots_cap(members));
  double want = backlog_;  // adaptive: one contender per slot
  if (p_.join_scheme == JoinScheme::bursts && backlog_ > 0) {
    // bursts: most joins per second of frame (params.hpp), K = b/2 + sqrt(b^2/4 + b F / L)
    const double f = t_.frame_full(members).to_seconds();
    const double l = t_.join_reply.to_seconds() +
                     t_.join_query.to_seconds() / static_cast<double>(t_.join_slots_max);
    want = backlog_ / 2 + std::sqrt(backlog_ * backlog_ / 4 + backlog_ * f / l);
  }
  join_k_ = static_cast<std::uint32_t>(std::clamp(std::ceil(want), 1.0, kmax));
  const double permit = backlog_ <= join_k_ ? 255.0 : std::floor(255.0 * join_k_ / backlog_);
  join_permit_ = static_cast<std::uint8_t>(std::clamp(permit, 1.0, 255.0));
}

}  // namespace gremlins::mac
