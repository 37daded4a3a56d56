#pragma once
// Radio adapter onto the bit-level phy::Transceiver.
//
// The adapter frames packets itself (Transceiver::send_wire of phy::encode_packet) with a
// sender byte of 0x80 | (transceiver id & 0x7F): the PHY's default sender byte (id + 1)
// equals SOM or EOM for transceivers 1 and 2 and would truncate their packets when the
// PHY's escaping option is off. The MAC carries full ids in its own messages
// (messages.hpp) and ignores the sender byte.
//
// airtime(n): 10 bit times per wire byte (8N1) for the framed packet of n coded bytes;
// the 7-in-8 code never produces a marker, so escaping adds nothing except possibly to
// the two CRC bytes, for which the worst case (both escaped) is assumed.

#include <vector>

#include "mac/radio.hpp"
#include "phy/transceiver.hpp"

namespace gremlins::mac {

class PhyRadio final : public Radio {
 public:
  PhyRadio(phy::Channel& ch, phy::Transceiver& t);
  phy::Transceiver& transceiver() { return t_; }
  // Total on-air time of the packets this radio sent.
  des::Time airtime_sent() const { return sent_air_; }
  std::uint64_t packets_sent() const { return sent_; }

  // power_off() during a transmission takes effect when the packet has left the antenna
  // (the PHY does not model cutting a carrier short); nothing more is sent meanwhile.
  void power_on() override;
  void power_off() override;
  void send(std::span<const std::uint8_t> payload) override;
  void on_receive(std::function<void(const RadioPacket&)> f) override;
  void on_sent(std::function<void()> f) override { sent_cb_ = std::move(f); }
  des::Time airtime(std::size_t payload_bytes) const override;
  // The same for a radio with these parameters and sender byte, before any exists.
  static des::Time airtime_for(const phy::PhyParams& p, std::uint8_t sender_byte,
                               std::size_t payload_bytes);
  des::Time turnaround() const override { return ta_; }
  des::Time turn_on() const override { return turn_on_; }
  bool carrier_sensed() const override { return t_.carrier_present(); }

 private:
  void packet_left();

  phy::Transceiver& t_;
  des::Simulator& sim_;
  std::function<void()> sent_cb_;
  bool off_pending_ = false;
  const phy::FramingParams& f_;
  std::int64_t bit_ps_;
  const phy::PhyParams& params_;
  des::Time ta_, turn_on_;
  std::uint8_t sender_byte_;
  des::Time sent_air_;
  std::uint64_t sent_ = 0;
  // airtime(n) by n, computed once (it encodes a dummy packet): every received packet
  // asks for its length's. Unset entries are negative.
  mutable std::vector<des::Time> airtime_cache_;
};

}  // namespace gremlins::mac
