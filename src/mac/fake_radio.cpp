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
  medium_.log_.push_back({index_, start, end, {payload.begin(), payload.end()}, false});
  const std::size_t k = medium_.log_.size() - 1;
  FakeMedium* m = &medium_;
  sim.schedule_at(start, phy::priority::carrier_start, [m, k] { m->start(k); });
  sim.schedule_at(end, phy::priority::delivery, [m, k] { m->finish(k); });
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
  }
  active_.push_back(k);
}

void FakeMedium::finish(std::size_t k) {
  active_.erase(std::remove(active_.begin(), active_.end(), k), active_.end());
  const Transmission tx = log_[k];
  FakeRadio& from = *radios_[static_cast<std::size_t>(tx.from)];
  if (from.powered_ && from.sent_) from.sent_();
  if (tx.collided || !from.powered_) return;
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
    r->rx_(RadioPacket{tx.payload, tx.end, false});
  }
}

}  // namespace gremlins::mac
