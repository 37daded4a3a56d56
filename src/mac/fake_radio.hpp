#pragma once
// A fake medium for MAC tests: exact slot timing without bits. Every radio hears every
// other one. A packet sent at t is on the air over [t + turnaround, t + turnaround +
// airtime) and is delivered at its end (priority phy::priority::delivery) to every
// radio that was listening (powered, turned on, not transmitting) over the whole
// interval, unless another carrier overlapped it or the drop filter says so.
// Overlapping carriers superpose as on the PHY (on-off keying: a bit is 1 if any carrier
// is on): packets of equal length that start within half a bit time of each other
// (two robots answering the same trigger) are delivered once, at the end of the last
// of them, as the bytewise OR of their payloads; any other overlap destroys every packet
// involved. FakeTiming::superpose = false destroys aligned packets too (no OR). With
// FakeTiming::crc (the MAC experiments' PHY default) an OR of packets that differ is
// delivered flagged corrupt, as a failed CRC would be; without it, as a valid packet.
//
// airtime(n) = (overhead_bytes + n) * 10 * bit_time, the shape of the PHY's framing.

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "des/simulator.hpp"
#include "mac/radio.hpp"

namespace gremlins::mac {

struct FakeTiming {
  des::Time bit_time = des::Time::ns(416'667);
  int overhead_bytes = 12;  // preamble 5, sync 4, SOM, sender, EOM
  des::Time turnaround = des::Time::ms(1);
  des::Time turn_on = des::Time::ms(3);
  bool superpose = true;
  bool crc = true;
};

class FakeMedium;

class FakeRadio final : public Radio {
 public:
  FakeRadio(FakeMedium& m, int index) : medium_(m), index_(index) {}
  int index() const { return index_; }
  bool powered() const { return powered_; }

  void power_on() override;
  void power_off() override;
  void send(std::span<const std::uint8_t> payload) override;
  void on_receive(std::function<void(const RadioPacket&)> f) override { rx_ = std::move(f); }
  void on_sent(std::function<void()> f) override { sent_ = std::move(f); }
  des::Time airtime(std::size_t payload_bytes) const override;
  des::Time turnaround() const override;
  des::Time turn_on() const override;
  bool carrier_sensed() const override;

 private:
  friend class FakeMedium;
  FakeMedium& medium_;
  int index_;
  bool powered_ = false;
  des::Time ready_at_;    // receiver listening from (after turn-on)
  des::Time busy_until_;  // transmitter (incl. the turnaround back) busy until
  std::function<void(const RadioPacket&)> rx_;
  std::function<void()> sent_;
};

class FakeMedium {
 public:
  struct Transmission {
    int from;
    des::Time start, end;
    std::vector<std::uint8_t> payload;
    bool collided = false;
    std::vector<std::size_t> overlaps;  // log indices of the transmissions it overlapped
  };
  // Return true to drop the packet at receiver `to`.
  using DropFilter = std::function<bool(const Transmission&, int to)>;

  FakeMedium(des::Simulator& sim, FakeTiming t = {}) : sim_(sim), t_(t) {}
  FakeRadio& add();
  FakeRadio& radio(int i) { return *radios_[static_cast<std::size_t>(i)]; }
  int size() const { return static_cast<int>(radios_.size()); }
  des::Simulator& sim() { return sim_; }
  const FakeTiming& timing() const { return t_; }
  void set_drop_filter(DropFilter f) { drop_ = std::move(f); }
  // Every transmission so far, in start order.
  const std::vector<Transmission>& log() const { return log_; }

 private:
  friend class FakeRadio;
  bool carrier_for(int index) const;
  void start(std::size_t tx);
  void finish(std::size_t tx);
  // The payload receivers get for a collided transmission, or nullopt if destroyed or
  // if another member of its superposed group delivers it.
  bool superposed(std::size_t k, std::vector<std::uint8_t>& out) const;
  des::Simulator& sim_;
  FakeTiming t_;
  std::vector<std::unique_ptr<FakeRadio>> radios_;
  std::vector<Transmission> log_;
  std::vector<std::size_t> active_;
  DropFilter drop_;
};

}  // namespace gremlins::mac
