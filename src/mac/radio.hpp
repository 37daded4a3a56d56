#pragma once
// The MAC's narrow view of a half-duplex radio (DESIGN principle 6). Two implementations:
// PhyRadio (phy_radio.hpp) over the bit-level phy::Transceiver, and FakeRadio
// (fake_radio.hpp) for tests: exact slot timing without bits.
//
// Contract
// - send(payload) keys one packet: after turnaround() the carrier is on for
//   airtime(payload.size()); then the radio turns back (turnaround()) and listens.
//   Packets queued while transmitting follow back to back.
// - on_receive is called once per packet a receiver assembled, at its arrival time
//   (at most airtime after the carrier started); `data` is only valid during the call.
// - A powered-off radio neither sends nor receives; power_on() listens after turn_on().
// - airtime(n) is the exact on-air duration of a packet of n MAC payload bytes
//   (framing included), the quantity every slot length is derived from (slot_timing.hpp).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>

#include "des/time.hpp"

namespace gremlins::mac {

struct RadioPacket {
  std::span<const std::uint8_t> data;
  des::Time arrival;
  bool corrupt = false;  // the receiver's own judgement (PHY framing error / CRC)
  // A carrier was in range while the packet was received (the detector saw energy);
  // false: decoded from receiver noise in silence, a phantom.
  bool carrier = true;
};

class Radio {
 public:
  virtual ~Radio() = default;
  virtual void power_on() = 0;
  virtual void power_off() = 0;
  virtual void send(std::span<const std::uint8_t> payload) = 0;
  virtual void on_receive(std::function<void(const RadioPacket&)> f) = 0;
  virtual void on_sent(std::function<void()> f) = 0;
  virtual des::Time airtime(std::size_t payload_bytes) const = 0;
  virtual des::Time turnaround() const = 0;
  virtual des::Time turn_on() const = 0;
  // Carrier detect: another radio's carrier is on the air here now (an ASK receiver's
  // detector output is high without decoding anything). false if the radio cannot tell.
  virtual bool carrier_sensed() const { return false; }
};

}  // namespace gremlins::mac
