#include "phy/transceiver.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "phy/channel.hpp"
#include "phy/framing.hpp"
#include "phy/path_loss.hpp"
#include "reception_record.hpp"

namespace gremlins::phy {
namespace {

using des::Time;

PhyParams noiseless() {
  PhyParams p;
  p.radio.noise_floor_dbm = -400;  // SNR ~ 300 dB: no bit errors while a carrier is on
  p.radio.sensitivity_dbm = -100;
  return p;
}

struct Bench {
  explicit Bench(PhyParams p, std::uint64_t seed = 1)
      : streams(seed, 0), ch(sim, std::move(p), streams) {}
  des::Simulator sim;
  des::RandomStreams streams;
  Channel ch;
  std::vector<ReceivedPacket> got;
  void listen(Transceiver& r) {
    r.on_receive([this](const ReceivedPacket& p) { got.push_back(p); });
  }
};

const std::vector<std::uint8_t> kData = {0x10, 0x20, 0x30, 0x40, 0x50};

TEST(Transceiver, PacketOverANoiselessLinkIsDeliveredIntactAtItsEomTime) {
  Bench b(noiseless());
  auto& tx = b.ch.add_transceiver({0, 0});
  auto& rx = b.ch.add_transceiver({5, 0});
  b.listen(rx);
  tx.power_on();
  rx.power_on();
  b.sim.run_until(Time::ms(10));
  tx.send(kData);
  b.sim.run_until(Time::s(1));
  ASSERT_EQ(b.got.size(), 1u);
  EXPECT_EQ(b.got[0].sender, tx.address());
  EXPECT_EQ(b.got[0].data, kData);
  EXPECT_FALSE(b.got[0].corrupt);
  // Sent at 10 ms + 1 ms turnaround; the EOM is byte 16 (0-based) of 17: its stop bit's
  // sample 10 lies 160 + 153/16 bit times after the start, plus the receiver's sample
  // clock phase (less than one tick).
  const double bit = 1.0 / 2400;
  const double eom_sample = 0.011 + (160 + 153.0 / 16) * bit;
  EXPECT_GE(b.got[0].arrival.to_seconds(), eom_sample - 1e-9);
  EXPECT_LE(b.got[0].arrival.to_seconds(), eom_sample + bit / 16 + 1e-9);
}

TEST(Transceiver, ReceiverWakingAtAnyBitOfThePreambleGetsThePacketIntact) {
  const Time send_at = Time::ms(10);
  const Time tx_start = send_at + Time::ms(1);  // turnaround
  const double bit = 1.0 / 2400;
  for (int cell = 0; cell < 50; ++cell) {
    for (const double frac : {0.0, 0.37, 0.81}) {
      Bench b(noiseless(), static_cast<std::uint64_t>(cell * 10 + 1));
      auto& tx = b.ch.add_transceiver({0, 0});
      auto& rx = b.ch.add_transceiver({3, 0});
      b.listen(rx);
      tx.power_on();
      b.sim.schedule_at(send_at, [&] { tx.send(kData); });
      // Ready (after the 3 ms turn-on) at tx_start + (cell + frac) bit times.
      const Time ready = tx_start + Time::from_seconds((cell + frac) * bit);
      b.sim.schedule_at(ready - Time::ms(3), [&] { rx.power_on(); });
      // Until just after the packet (17 bytes): later, noise can make phantom packets.
      b.sim.run_until(tx_start + Time::from_seconds(171 * bit));
      ASSERT_EQ(b.got.size(), 1u) << cell << " " << frac;
      EXPECT_EQ(b.got[0].data, kData) << cell << " " << frac;
      EXPECT_EQ(b.got[0].sender, tx.address());
      EXPECT_FALSE(b.got[0].corrupt);
    }
  }
}

TEST(Transceiver, ReceiverOutOfRangeHearsNothingAndAnInterfererOutOfRangeDoesNoHarm) {
  PhyParams p = noiseless();
  const double edge = range_m(p.radio);
  Bench b(p);
  auto& tx = b.ch.add_transceiver({0, 0});
  auto& near = b.ch.add_transceiver({edge * 0.9, 0});
  auto& far = b.ch.add_transceiver({edge * 1.1, 0});
  auto& jammer = b.ch.add_transceiver({edge * 0.9 + edge * 1.2, 0});  // far from `near`
  b.listen(near);
  b.listen(far);
  for (auto* r : {&tx, &near, &far, &jammer}) r->power_on();
  b.sim.run_until(Time::ms(10));
  tx.send(kData);
  jammer.send(std::vector<std::uint8_t>(5, 0xFF));
  b.sim.run_until(Time::ms(85));  // just past the packet: later, noise can make phantoms
  // `far` only hears noise (and the jammer, which is in its range: it may decode that).
  std::vector<int> senders_at_near, senders_at_far;
  for (const auto& g : b.got)
    (g.receiver == near.id() ? senders_at_near : senders_at_far).push_back(g.sender);
  ASSERT_EQ(senders_at_near.size(), 1u);
  EXPECT_EQ(senders_at_near[0], tx.address());
  for (int s : senders_at_far) EXPECT_NE(s, tx.address());
  for (const auto& g : b.got) {
    if (g.receiver == near.id()) {
      EXPECT_EQ(g.data, kData);
    }
  }
}

// Overlapping carriers superpose as OOK does: a cell reads 1 if either sender keys it.
// Two frame-aligned transmissions therefore deliver the bitwise OR of their bytes.
TEST(Transceiver, OverlappingTransmissionsOrTogether) {
  Bench b(noiseless());
  auto& a = b.ch.add_transceiver({0, 0});
  auto& c = b.ch.add_transceiver({0, 2});
  auto& rx = b.ch.add_transceiver({4, 1});
  b.listen(rx);
  for (auto* r : {&a, &c, &rx}) r->power_on();
  b.sim.run_until(Time::ms(10));
  const auto wire = encode_packet(b.ch.params().framing, a.address(), kData);
  std::vector<std::uint8_t> other(wire.size(), 0x00);
  const int first_data = som_index(b.ch.params().framing) + 2;
  for (std::size_t i = 0; i < kData.size(); ++i)
    other[static_cast<std::size_t>(first_data) + i] = 0x0F;
  a.send_wire(wire);
  c.send_wire(other);
  b.sim.run_until(Time::s(1));
  ASSERT_EQ(b.got.size(), 1u);
  ASSERT_EQ(b.got[0].data.size(), kData.size());
  for (std::size_t i = 0; i < kData.size(); ++i) EXPECT_EQ(b.got[0].data[i], kData[i] | 0x0F) << i;
}

TEST(Transceiver, CaptureThresholdLetsTheMuchStrongerSignalThrough) {
  for (const double capture : {0.0, 6.0}) {
    PhyParams p = noiseless();
    p.radio.capture_threshold_db = capture;
    Bench b(p);
    auto& a = b.ch.add_transceiver({0, 0});
    auto& c = b.ch.add_transceiver({60, 0});  // ~ 30 dB weaker at rx
    auto& rx = b.ch.add_transceiver({2, 0});
    b.listen(rx);
    for (auto* r : {&a, &c, &rx}) r->power_on();
    b.sim.run_until(Time::ms(10));
    a.send(kData);
    c.send(std::vector<std::uint8_t>(12, 0x0F));
    b.sim.run_until(Time::s(1));
    bool intact = false;
    for (const auto& g : b.got)
      intact = intact || (g.sender == a.address() && g.data == kData && !g.corrupt);
    EXPECT_EQ(intact, capture > 0) << capture;
  }
}

TEST(Transceiver, HalfDuplexRadioDoesNotReceiveWhileTransmitting) {
  Bench b(noiseless());
  auto& a = b.ch.add_transceiver({0, 0});
  auto& c = b.ch.add_transceiver({3, 0});
  b.listen(a);
  b.listen(c);
  a.power_on();
  c.power_on();
  b.sim.run_until(Time::ms(10));
  a.send(kData);
  c.send(kData);  // both in TX at the same time: neither hears the other
  b.sim.run_until(Time::s(1));
  EXPECT_TRUE(b.got.empty());
}

TEST(Transceiver, BackToBackPacketsAreAllDeliveredAndResultsAreReproducible) {
  auto run = [](std::uint64_t seed) {
    PhyParams p;  // default noise
    Bench b(p, seed);
    auto& a = b.ch.add_transceiver({0, 0});
    auto& r = b.ch.add_transceiver({distance_for_snr_db(p.radio, 30), 0});
    b.listen(r);
    a.power_on();
    r.power_on();
    b.sim.run_until(Time::ms(10));
    int sent = 0;
    a.on_sent([&] {
      if (++sent < 20) a.send(kData);
    });
    a.send(kData);
    b.sim.run_until(Time::s(3));
    std::vector<std::int64_t> arrivals;
    for (const auto& g : b.got)
      if (g.sender == a.address() && g.data == kData) arrivals.push_back(g.arrival.count_ns());
    return arrivals;
  };
  const auto x = run(5);
  EXPECT_GE(x.size(), 19u);
  EXPECT_EQ(x, run(5));
}

TEST(Transceiver, SenderBytesAreNeverFramingMarkersOrZero) {
  Bench b(noiseless());
  const FramingParams& f = b.ch.params().framing;
  for (int i = 0; i < 256; ++i) {
    const std::uint8_t a = b.ch.add_transceiver({0, 0}).address();
    EXPECT_NE(a, f.som);
    EXPECT_NE(a, f.eom);
    EXPECT_NE(a, f.esc);
    EXPECT_NE(a, 0);
  }
}

TEST(Transceiver, PowerOffDropsTheQueueAndTheEndOfItsCarrierDoesNotReviveIt) {
  Bench b(noiseless());
  auto& tx = b.ch.add_transceiver({0, 0});
  auto& rx = b.ch.add_transceiver({5, 0});
  b.listen(rx);
  tx.power_on();
  rx.power_on();
  b.sim.run_until(Time::ms(10));
  tx.send(kData);
  tx.send(kData);
  tx.send(kData);
  b.sim.run_until(Time::ms(30));  // the first packet is on the air
  ASSERT_EQ(tx.state(), RadioState::tx);
  tx.power_off();
  EXPECT_EQ(tx.queued(), 0u);
  tx.send(kData);  // ignored while off
  EXPECT_EQ(tx.queued(), 0u);
  b.sim.run_until(Time::s(2));
  EXPECT_EQ(tx.state(), RadioState::off);  // the carrier's end did not switch it back on
  EXPECT_LE(b.got.size(), 1u);             // at most the packet that was on the air
  tx.power_on();
  b.sim.run_until(Time::s(3));
  EXPECT_EQ(tx.state(), RadioState::rx);
  tx.send(kData);
  b.sim.run_until(Time::s(4));
  EXPECT_EQ(b.got.size() >= 1u, true);
  EXPECT_EQ(b.got.back().data, kData);
}

// A busy little team: 8 radios on a line (links from about 12 to 40 dB), each sending
// packets of random length at random times (many overlap), one radio switched off and on
// again, all with the sampling UART or with byte-level decoding. Everything delivered
// and counted must be identical.
using Trace = test_support::Reception;
using test_support::expect_same;

Trace busy_team(PhyParams p, bool byte_decode, std::uint64_t seed) {
  p.uart.byte_decode = byte_decode;
  Bench b(std::move(p), seed);
  constexpr int kRadios = 8;
  std::vector<Transceiver*> r;
  for (int i = 0; i < kRadios; ++i) {
    r.push_back(&b.ch.add_transceiver({distance_for_snr_db(b.ch.params().radio, 40) +
                                           i * distance_for_snr_db(b.ch.params().radio, 14) / 8,
                                       0}));
    b.listen(*r.back());
    r.back()->power_on();
  }
  des::Engine rng(seed * 7 + 3);
  for (int k = 0; k < 400; ++k) {
    const int who = static_cast<int>(rng() % kRadios);
    const Time at = Time::ms(static_cast<std::int64_t>(5 + rng() % 60'000));
    std::vector<std::uint8_t> data(1 + rng() % 24);
    for (auto& d : data) d = static_cast<std::uint8_t>(rng());
    b.sim.schedule_at(at, [&, who, data] { r[static_cast<std::size_t>(who)]->send(data); });
  }
  b.sim.schedule_at(Time::s(20), [&] { r[3]->power_off(); });
  b.sim.schedule_at(Time::ms(20'333), [&] { r[3]->power_on(); });
  b.sim.run_until(Time::s(62));
  Trace t;
  t.got = std::move(b.got);
  for (auto* x : r) t.stats.push_back(x->stats());
  return t;
}

TEST(Transceiver, ByteLevelDecodingDeliversExactlyWhatSamplingEveryBitDoes) {
  struct Case {
    const char* name;
    PhyParams p;
  };
  std::vector<Case> cases;
  cases.push_back({"defaults", PhyParams{}});
  PhyParams esc;
  esc.framing.escaping = true;
  esc.framing.crc = true;
  cases.push_back({"crc+escaping", esc});
  PhyParams fast;
  fast.uart.clock_offset_ppm = 15000;  // 1.5 % fast clock: sample phases drift per byte
  cases.push_back({"clock +1.5%", fast});
  PhyParams slow;
  slow.uart.clock_offset_ppm = -15000;
  slow.radio.capture_threshold_db = 6;
  cases.push_back({"clock -1.5%, capture", slow});
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const Trace bits = busy_team(c.p, false, 11);
    const Trace bytes = busy_team(c.p, true, 11);
    expect_same(bits, bytes, false);
    std::uint64_t all = 0, fast_bytes = 0, sampled_fast = 0;
    for (const auto& s : bytes.stats) {
      all += s.bytes;
      fast_bytes += s.byte_decoded;
    }
    for (const auto& s : bits.stats) sampled_fast += s.byte_decoded;
    EXPECT_EQ(sampled_fast, 0u);
    // The shortcut is exercised (the rest is mostly noise between packets).
    EXPECT_GT(fast_bytes, all / 8) << fast_bytes << " of " << all;
    EXPECT_GT(bits.got.size(), 500u);
  }
}

}  // namespace
}  // namespace gremlins::phy
