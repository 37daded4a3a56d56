// Mac: the slots of a sync_assigned leader's frame: data slots, join slot.

#include "mac/mac.hpp"

#include "mac/priorities.hpp"

namespace gremlins::mac {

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
