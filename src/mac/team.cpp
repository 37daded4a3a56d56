#include "mac/team.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "phy/path_loss.hpp"
#include "phy/transceiver.hpp"

namespace gremlins::mac {

phy::PhyParams mac_phy_defaults() {
  phy::PhyParams p;
  p.framing.crc = true;
  p.framing.escaping = true;  // CRC bytes are arbitrary: unescaped, one equal to EOM or SOM
                              // would cut the packet (2.3% of packets)
  return p;
}

namespace {
phy::PhyParams team_phy(phy::PhyParams p, double snr_db, const std::string& layout) {
  if (layout == "equal_snr")
    p.radio.reference_loss_db = p.radio.tx_power_dbm - p.radio.noise_floor_dbm - snr_db;
  return p;
}
}  // namespace

Team::Team(const phy::PhyParams& phy, const MacParams& mp, int robots, double snr_db,
           const des::RandomStreams& streams, MacObserver* observer, const std::string& layout)
    : phy_(team_phy(phy, snr_db, layout)), channel_(sim_, phy_, streams) {
  diameter_m_ = layout == "equal_snr" ? 0.5 * phy_.radio.reference_distance_m
                                      : phy::distance_for_snr_db(phy_.radio, snr_db);
  const double r = robots > 1 ? diameter_m_ / 2 : 0.0;
  for (int i = 0; i < robots; ++i) {
    const double a = 2 * std::numbers::pi * i / std::max(robots, 1);
    auto& t = channel_.add_transceiver({r * std::cos(a), r * std::sin(a)});
    radios_.push_back(std::make_unique<PhyRadio>(channel_, t));
  }
  MacParams m = mp;
  m.fleet_size = static_cast<std::uint32_t>(robots);
  m.id_bytes = resolve_id_bytes(m.id_bytes, robots);
  params_ = m;
  if (!radios_.empty()) timing_ = SlotTiming::from(*radios_[0], m);
  for (int i = 0; i < robots; ++i) {
    macs_.push_back(std::make_unique<Mac>(
        sim_, *radios_[static_cast<std::size_t>(i)], static_cast<RobotId>(i), m, timing_,
        streams.stream("mac/robot/" + std::to_string(i)), observer));
  }
}

void Team::warm_start(int leader) {
  std::vector<RobotId> members;
  for (int i = 0; i < size(); ++i)
    if (i != leader) members.push_back(static_cast<RobotId>(i));
  const auto n = static_cast<std::uint32_t>(members.size());
  mac(leader).start_as_leader(members);
  for (std::uint32_t k = 0; k < n; ++k)
    mac(members[k]).start_as_follower(static_cast<RobotId>(leader), n, k + 1);
}

int Team::leader() const {
  for (int i = 0; i < size(); ++i)
    if (mac(i).role() == Role::leader) return i;
  return -1;
}

int Team::powered() const {
  int k = 0;
  for (int i = 0; i < size(); ++i) k += mac(i).role() != Role::off;
  return k;
}

bool Team::formed() const {
  int leader = -1;
  int alive = 0;
  for (int i = 0; i < size(); ++i) {
    const auto r = mac(i).role();
    if (r == Role::off) continue;
    ++alive;
    if (r == Role::leader) {
      if (leader >= 0) return false;
      leader = i;
    } else if (r != Role::follower) {
      return false;
    }
  }
  if (leader < 0) return false;
  for (int i = 0; i < size(); ++i)
    if (mac(i).role() == Role::follower && mac(i).leader() != leader) return false;
  return static_cast<int>(mac(leader).members().size()) == alive - 1;
}

des::Time Team::airtime_sent() const {
  des::Time t;
  for (const auto& r : radios_) t += r->airtime_sent();
  return t;
}

std::uint64_t TeamRecorder::join_collisions(des::Time window) const {
  auto t = join_times;
  std::sort(t.begin(), t.end());
  std::uint64_t n = 0;
  for (std::size_t i = 0; i < t.size();) {
    std::size_t j = i + 1;
    while (j < t.size() && t[j] - t[j - 1] < window) ++j;
    if (j - i >= 2) ++n;
    i = j;
  }
  return n;
}

TeamRecorder::Latest& TeamRecorder::latest(RobotId r) {
  if (r >= latest_.size()) latest_.resize(static_cast<std::size_t>(r) + 1);
  return latest_[r];
}

void TeamRecorder::became_leader(RobotId r, des::Time t) {
  ++leaders_elected;
  latest(r).leading = false;  // a new leadership: its first frame opens it
  for (auto* o : forward) o->became_leader(r, t);
}

void TeamRecorder::yielded(RobotId r, RobotId to, des::Time t) {
  ++yields;
  latest(r).leading = false;
  for (auto* o : forward) o->yielded(r, to, t);
}

void TeamRecorder::frame_started(RobotId l, des::Time t, std::size_t m) {
  Latest& last = latest(l);
  if (last.leading) {
    periods_.push_back({t - last.t, last.members});
    period_sum_ += t - last.t;
  }
  last = {true, t, m};
  frames.push_back({l, t, m});
  for (auto* o : forward) o->frame_started(l, t, m);
  if (on_frame) on_frame(frames.back());
}

void TeamRecorder::member_added(RobotId l, RobotId r, des::Time t) {
  additions.push_back({l, r, t});
  for (auto* o : forward) o->member_added(l, r, t);
}
void TeamRecorder::member_removed(RobotId l, RobotId r, des::Time t) {
  removals.push_back({l, r, t});
  for (auto* o : forward) o->member_removed(l, r, t);
}
void TeamRecorder::member_left(RobotId l, RobotId r, des::Time t) {
  for (auto* o : forward) o->member_left(l, r, t);
}
void TeamRecorder::join_sent(RobotId r, des::Time t) {
  join_times.push_back(t);
  for (auto* o : forward) o->join_sent(r, t);
}
void TeamRecorder::join_failed(RobotId r, des::Time t) {
  ++join_failures;
  for (auto* o : forward) o->join_failed(r, t);
}
void TeamRecorder::joined(RobotId r, RobotId l, des::Time t) {
  for (auto* o : forward) o->joined(r, l, t);
}
void TeamRecorder::leader_lost(RobotId r, des::Time t) {
  losses.push_back({r, 0, t});
  for (auto* o : forward) o->leader_lost(r, t);
}
void TeamRecorder::board_received(RobotId r, RobotId from, des::Time t) {
  ++boards;
  for (auto* o : forward) o->board_received(r, from, t);
}
void TeamRecorder::powered(RobotId r, bool on, des::Time t) {
  if (on) {
    if (r >= powered_on_.size()) powered_on_.resize(static_cast<std::size_t>(r) + 1);
    powered_on_[r] = t;
  }
  for (auto* o : forward) o->powered(r, on, t);
}
void TeamRecorder::stopped_leading(RobotId r, des::Time t) {
  latest(r).leading = false;
  for (auto* o : forward) o->stopped_leading(r, t);
}

std::vector<double> TeamRecorder::frame_periods_s(std::int64_t members) const {
  std::vector<double> out;
  for (const auto& p : periods_)
    if (members < 0 || p.members == static_cast<std::size_t>(members))
      out.push_back(p.length.to_seconds());
  return out;
}

std::vector<double> TeamRecorder::join_delays_s(RobotId leader,
                                                const std::vector<RobotId>& members) const {
  std::vector<std::optional<des::Time>> added(powered_on_.size());
  for (const auto& e : additions)
    if (e.a == leader && e.b < added.size()) added[e.b] = e.t;
  std::vector<double> out;
  for (const RobotId r : members)
    if (r < added.size() && added[r] && powered_on_[r] && *added[r] >= *powered_on_[r])
      out.push_back((*added[r] - *powered_on_[r]).to_seconds());
  return out;
}

std::optional<double> TeamRecorder::mean_frame_period_s() const {
  if (periods_.empty()) return std::nullopt;
  return period_sum_.to_seconds() / static_cast<double>(periods_.size());
}

}  // namespace gremlins::mac
