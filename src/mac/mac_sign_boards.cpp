// Mac: the sign-board store (section 5.4.1) and the queue of addressed requests.

#include "mac/mac.hpp"

#include <algorithm>

namespace gremlins::mac {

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

}  // namespace gremlins::mac
