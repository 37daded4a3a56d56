#include "mac/team_series.hpp"

#include <algorithm>
#include <string>

#include "mac/team.hpp"

namespace gremlins::mac {

std::vector<std::size_t> thin_indices(std::size_t n, const std::vector<bool>& pinned,
                                      std::size_t max_points) {
  std::vector<std::size_t> keep;
  if (n <= max_points) {
    for (std::size_t i = 0; i < n; ++i) keep.push_back(i);
    return keep;
  }
  const auto pin = [&](std::size_t i) {
    return i == 0 || i + 1 == n || (i < pinned.size() && pinned[i]);
  };
  std::vector<std::size_t> rest;
  std::size_t pins = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (pin(i)) {
      ++pins;
    } else {
      rest.push_back(i);
    }
  }
  const std::size_t k = max_points > pins ? max_points - pins : 0;
  std::vector<bool> chosen(n, false);
  for (std::size_t i = 0; i < n; ++i) chosen[i] = pin(i);
  // k of the rest, evenly by rank: the one at the middle of each of k equal rank ranges.
  for (std::size_t j = 0; j < k; ++j) chosen[rest[(2 * j + 1) * rest.size() / (2 * k)]] = true;
  for (std::size_t i = 0; i < n; ++i)
    if (chosen[i]) keep.push_back(i);
  return keep;
}

void Series::step(des::Time at, std::optional<double> value, bool pin) {
  if (!t.empty() && t.back() == at) {
    // Same instant: the later value replaces the earlier, and a point that then repeats
    // its predecessor goes.
    v.back() = value;
    pinned.back() = pinned.back() || pin;
    if (v.size() >= 2 && v[v.size() - 2] == value) {
      t.pop_back();
      v.pop_back();
      pinned.pop_back();
    }
    return;
  }
  if (!v.empty() && v.back() == value) return;
  t.push_back(at);
  v.push_back(value);
  pinned.push_back(pin);
}

void Series::sample(des::Time at, double value) {
  t.push_back(at);
  v.push_back(value);
  pinned.push_back(false);
}

Series Series::thinned(std::size_t max_points) const {
  Series out{name, unit, integral, {}, {}, {}};
  for (const auto i : thin_indices(t.size(), pinned, max_points)) {
    out.t.push_back(t[i]);
    out.v.push_back(v[i]);
    out.pinned.push_back(pinned[i]);
  }
  return out;
}

namespace {
Series step_series(const std::string& name, const std::string& unit,
                   std::optional<double> initial) {
  Series s{name, unit, true, {}, {}, {}};
  s.step(des::Time::zero(), initial);
  return s;
}
}  // namespace

TeamSeries::TeamSeries(const TeamRecorder& rec, std::size_t max_points)
    : rec_(rec),
      max_points_(max_points),
      s_members_(step_series("members", "robots", 0.0)),
      s_joined_(step_series("joined", "robots", 0.0)),
      s_leader_(step_series("leader", "id", std::nullopt)),
      s_leaders_(step_series("leaders", "robots", 0.0)),
      s_elected_(step_series("leaders_elected", "count", 0.0)),
      s_removals_(step_series("removals", "count", 0.0)),
      s_period_{"frame_period_s", "s", false, {}, {}, {}} {}

void TeamSeries::lead(RobotId r, des::Time t) {
  if (leaders_.insert(r).second) {
    members_[r] = 0;
    update(t);
  }
}

void TeamSeries::count(RobotId l, std::int64_t m, des::Time t) {
  if (!leaders_.count(l)) return;  // a frame or reply of a robot no longer leading
  members_[l] = std::max<std::int64_t>(m, 0);
  if (m > 0 && !by_leader_.count(l)) {
    std::string name = "members_leader_";
    name += std::to_string(l);
    by_leader_.emplace(l, step_series(name, "robots", 0.0));
  }
  if (auto it = by_leader_.find(l); it != by_leader_.end())
    it->second.step(t, static_cast<double>(members_[l]));
  update(t);
}

void TeamSeries::update(des::Time t) {
  std::int64_t joined = 0;
  for (const auto& [l, m] : members_) joined += m;
  const bool any = !leaders_.empty();
  const RobotId first = any ? *leaders_.begin() : 0;
  const auto lowest = any ? std::optional<double>(first) : std::nullopt;
  if (s_leader_.v.back() != lowest) s_leader_.step(t, lowest, true);
  s_members_.step(t, any ? static_cast<double>(members_.at(first)) : 0.0);
  s_joined_.step(t, static_cast<double>(joined));
  s_leaders_.step(t, static_cast<double>(leaders_.size()));
}

void TeamSeries::became_leader(RobotId r, des::Time t) {
  ++elected_;
  s_elected_.step(t, static_cast<double>(elected_));
  lead(r, t);
}

void TeamSeries::stopped_leading(RobotId r, des::Time t) {
  if (leaders_.erase(r) == 0) return;
  members_.erase(r);
  if (auto it = by_leader_.find(r); it != by_leader_.end()) it->second.step(t, 0.0);
  update(t);
}

void TeamSeries::frame_started(RobotId l, des::Time t, std::size_t m) {
  lead(l, t);  // a warm-started leader's first frame begins its leadership
  count(l, static_cast<std::int64_t>(m), t);
  if (rec_.frame_period_count() > periods_seen_) {
    periods_seen_ = rec_.frame_period_count();
    s_period_.sample(t, *rec_.latest_frame_period_s());
  }
}

void TeamSeries::member_added(RobotId l, RobotId, des::Time t) {
  if (leaders_.count(l)) count(l, members_[l] + 1, t);
}

void TeamSeries::member_removed(RobotId l, RobotId, des::Time t) {
  ++removed_;
  s_removals_.step(t, static_cast<double>(removed_));
  if (leaders_.count(l)) count(l, members_[l] - 1, t);
}

void TeamSeries::member_left(RobotId l, RobotId, des::Time t) {
  if (leaders_.count(l)) count(l, members_[l] - 1, t);
}

std::vector<Series> TeamSeries::finish(des::Time end) const {
  std::vector<Series> out;
  const auto close = [&](Series s) {
    if (!s.t.empty() && s.t.back() < end) {
      s.t.push_back(end);
      s.v.push_back(s.v.back());
      s.pinned.push_back(false);
    }
    out.push_back(s.thinned(max_points_));
  };
  close(s_members_);
  close(s_joined_);
  close(s_leader_);
  close(s_leaders_);
  close(s_elected_);
  close(s_removals_);
  if (by_leader_.size() >= 2)
    for (const auto& [l, s] : by_leader_) close(s);
  out.push_back(s_period_.thinned(max_points_));
  return out;
}

}  // namespace gremlins::mac
