#include "mac/phy_radio.hpp"

#include <cmath>

#include "phy/framing.hpp"
#include "phy/priorities.hpp"

namespace gremlins::mac {

PhyRadio::PhyRadio(phy::Channel& ch, phy::Transceiver& t)
    : t_(t),
      sim_(ch.sim()),
      f_(ch.params().framing),
      bit_ps_(ch.bit_ps()),
      params_(ch.params()),
      ta_(des::Time::from_seconds(ch.params().radio.turnaround_s)),
      turn_on_(des::Time::from_seconds(ch.params().radio.rx_turn_on_s)),
      sender_byte_(static_cast<std::uint8_t>(0x80 | (t.id() & 0x7F))) {
  t_.on_sent([this] { packet_left(); });
}

void PhyRadio::packet_left() {
  if (sent_cb_) sent_cb_();
  if (!off_pending_) return;
  // Transceiver::transmission_done is still on the stack: switch off after it returns.
  sim_.schedule(des::Time::zero(), phy::priority::delivery, [this] {
    if (off_pending_ && t_.state() != phy::RadioState::tx) {
      off_pending_ = false;
      t_.power_off();
    }
  });
}

void PhyRadio::power_on() {
  off_pending_ = false;
  t_.power_on();
}

void PhyRadio::power_off() {
  if (t_.state() == phy::RadioState::tx) {
    off_pending_ = true;
    return;
  }
  t_.power_off();
}

void PhyRadio::send(std::span<const std::uint8_t> payload) {
  if (off_pending_ || t_.state() == phy::RadioState::off) return;
  ++sent_;
  sent_air_ += airtime(payload.size());
  t_.send_wire(phy::encode_packet(f_, sender_byte_, payload));
}

void PhyRadio::on_receive(std::function<void(const RadioPacket&)> f) {
  t_.on_receive([this, f = std::move(f)](const phy::ReceivedPacket& p) {
    // The packet began about one airtime of its length before it ended.
    const des::Time span = airtime(p.data.size());
    const des::Time from = p.arrival > span ? p.arrival - span : des::Time{};
    f(RadioPacket{p.data, p.arrival, p.corrupt, t_.carrier_since(from)});
  });
}

des::Time PhyRadio::airtime(std::size_t n) const {
  if (n >= airtime_cache_.size()) airtime_cache_.resize(n + 1, des::Time::ns(-1));
  des::Time& a = airtime_cache_[n];
  if (a < des::Time{}) a = airtime_for(params_, sender_byte_, n);
  return a;
}

des::Time PhyRadio::airtime_for(const phy::PhyParams& p, std::uint8_t sender_byte, std::size_t n) {
  const phy::FramingParams& f = p.framing;
  const std::vector<std::uint8_t> dummy(n, 0x80);
  std::size_t bytes = phy::encode_packet(f, sender_byte, dummy).size();
  if (f.crc && f.escaping) bytes += 2;
  const auto bit_ps = static_cast<std::int64_t>(std::llround(1e12 / p.radio.bit_rate_bps));
  const std::int64_t ps = static_cast<std::int64_t>(bytes) * 10 * bit_ps;
  return des::Time::ns((ps + 999) / 1000);
}

}  // namespace gremlins::mac
