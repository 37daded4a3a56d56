// Mac: listening, claiming the leader role, and the transitions between roles.

#include "mac/mac.hpp"

#include <algorithm>
#include <random>

#include "mac/priorities.hpp"

namespace gremlins::mac {

void Mac::start_listen(std::size_t members_known, des::Time extra, int rank, std::size_t ranked) {
  cancel_all();
  if (obs_ && role_ == Role::leader) obs_->stopped_leading(id_, sim_.now());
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
  if (obs_ && role_ == Role::leader) obs_->stopped_leading(id_, sim_.now());
  poll_rank_ = -1;
  role_ = Role::joining;
  leader_ = layout_.none();
  awaiting_ = false;
  fails_ = 0;
  skip_ = 0;
  in_frame_ = false;
  join_target_ = layout_.none();
  join_phase_end_ = des::Time::zero();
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

}  // namespace gremlins::mac
