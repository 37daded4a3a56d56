#include "mac/phy_radio.hpp"

#include "phy/framing.hpp"
#include "phy/priorities.hpp"

namespace gremlins::mac {

PhyRadio::PhyRadio(phy::Channel& ch, phy::Transceiver& t)
    : t_(t),
      sim_(ch.sim()),
      f_(ch.params().framing),
      bit_ps_(ch.bit_ps()),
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
  t_.on_receive([f = std::move(f)](const phy::ReceivedPacket& p) {
    f(RadioPacket{p.data, p.arrival, p.corrupt});
  });
}

des::Time PhyRadio::airtime(std::size_t n) const {
  const std::vector<std::uint8_t> dummy(n, 0x80);
  std::size_t bytes = phy::encode_packet(f_, sender_byte_, dummy).size();
  if (f_.crc && f_.escaping) bytes += 2;
  const std::int64_t ps = static_cast<std::int64_t>(bytes) * 10 * bit_ps_;
  return des::Time::ns((ps + 999) / 1000);
}

}  // namespace gremlins::mac
