#include "mac/fake_radio.hpp"

#include <algorithm>

#include "phy/priorities.hpp"

namespace gremlins::mac {

void FakeRadio::power_on() {
  if (powered_) return;
  powered_ = true;
  ready_at_ = medium_.sim().now() + medium_.timing().turn_on;
}

void FakeRadio::power_off() {
  powered_ = false;
}

des::Time FakeRadio::airtime(std::size_t n) const {
  const auto& t = medium_.timing();
  return t.bit_time * (10 * (t.overhead_bytes + static_cast<std::int64_t>(n)));
}
des::Time FakeRadio::turnaround() const {
  return medium_.timing().turnaround;
}
des::Time FakeRadio::turn_on() const {
  return medium_.timing().turn_on;
}

void FakeRadio::send(std::span<const std::uint8_t> payload) {
  if (!powered_) return;
  auto& sim = medium_.sim();
  const des::Time ta = turnaround();
  const des::Time start = std::max(sim.now(), busy_until_ - ta) + ta;
  const des::Time end = start + airtime(payload.size());
  busy_until_ = end + ta;
  medium_.log_.push_back({index_, start, end, {payload.begin(), payload.end()}, false, {}});
  const std::size_t k = medium_.log_.size() - 1;
  FakeMedium* m = &medium_;
  sim.schedule_at(start, phy::priority::carrier_start, [m, k] { m->start(k); });
  sim.schedule_at(end, phy::priority::delivery, [m, k] { m->finish(k); });
}

bool FakeRadio::carrier_sensed() const {
  return medium_.carrier_for(index_);
}

bool FakeMedium::carrier_for(int index) const {
  for (const auto a : active_)
    if (log_[a].from != index) return true;
  return false;
}

FakeRadio& FakeMedium::add() {
  radios_.push_back(std::make_unique<FakeRadio>(*this, static_cast<int>(radios_.size())));
  return *radios_.back();
}

void FakeMedium::start(std::size_t k) {
  if (!radios_[static_cast<std::size_t>(log_[k].from)]->powered_) {
    log_[k].collided = true;  // never keyed: treated as lost everywhere
    return;
  }
  for (const auto a : active_) {
    log_[a].collided = true;
    log_[k].collided = true;
    log_[a].overlaps.push_back(k);
    log_[k].overlaps.push_back(a);
  }
  active_.push_back(k);
}

bool FakeMedium::superposed(std::size_t k, std::vector<std::uint8_t>& out) const {
  if (!t_.superpose) return false;
  const Transmission& x = log_[k];
  const des::Time window = t_.bit_time / 2;
  out = x.payload;
  for (const auto o : x.overlaps) {
    const Transmission& y = log_[o];
    const des::Time d = y.start > x.start ? y.start - x.start : x.start - y.start;
    if (d > window || y.payload.size() != x.payload.size()) return false;
    // a group member that overlapped anything outside the group spoils it
    for (const auto oo : y.overlaps)
      if (oo != k && std::find(x.overlaps.begin(), x.overlaps.end(), oo) == x.overlaps.end())
        return false;
    // deliver once: at the member ending last (ties: the highest index)
    if (y.end > x.end || (y.end == x.end && o > k)) return false;
    if (!radios_[static_cast<std::size_t>(y.from)]->powered_) return false;
    for (std::size_t i = 0; i < out.size(); ++i) out[i] |= y.payload[i];
  }
  return true;
}

void FakeMedium::finish(std::size_t k) {
  active_.erase(std::remove(active_.begin(), active_.end(), k), active_.end());
  Transmission tx = log_[k];
  FakeRadio& from = *radios_[static_cast<std::size_t>(tx.from)];
  if (from.powered_ && from.sent_) from.sent_();
  if (!from.powered_) return;
  bool corrupt = false;
  if (tx.collided) {
    std::vector<std::uint8_t> merged;
    if (!superposed(k, merged)) return;
    for (const auto o : tx.overlaps) corrupt = corrupt || (t_.crc && log_[o].payload != tx.payload);
    tx.payload = std::move(merged);
    // every sender of the group is deaf to it (each was transmitting)
    for (const auto o : tx.overlaps) tx.start = std::min(tx.start, log_[o].start);
  }
  for (auto& r : radios_) {
    if (r->index_ == tx.from || !r->powered_ || r->ready_at_ > tx.start || !r->rx_) continue;
    // A radio whose own transmission (or its turnaround) overlaps this carrier is deaf.
    bool deaf = false;
    for (auto j = log_.size(); j-- > 0;) {
      const auto& o = log_[j];
      if (o.from != r->index_) continue;
      if (o.end + t_.turnaround > tx.start && o.start - t_.turnaround < tx.end) deaf = true;
      if (o.end + des::Time::s(10) < tx.start) break;
    }
    if (deaf) continue;
    if (drop_ && drop_(tx, r->index_)) continue;
    r->rx_(RadioPacket{tx.payload, tx.end, corrupt});
  }
}

}  // namespace gremlins::mac
