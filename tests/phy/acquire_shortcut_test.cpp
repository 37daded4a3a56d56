// UartParams::acquire_shortcut: a transmission's error-free bytes and packets read once
// for every receiver (clean_decode.hpp) against each receiver feeding every byte, and
// against sampling every bit. Random teams: link SNRs from hopeless to clean, clock
// offsets, packet lengths, overlapping transmissions, receivers switched off and on
// mid-frame, framing options, and receivers that reply at once from their callback (a
// delivery during a commit). Everything delivered, when, and every counter must match;
// the receivers' clock-phase streams are drawn at each switch-on, so packets after the
// later switch-ons also check that those streams stayed in step.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "phy/channel.hpp"
#include "phy/framing.hpp"
#include "phy/path_loss.hpp"
#include "phy/transceiver.hpp"
#include "reception_record.hpp"

namespace gremlins::phy {
namespace {

using des::Time;

using Outcome = test_support::Reception;
using test_support::expect_same;

struct Team {
  PhyParams p;
  int radios = 4;
  std::vector<double> x_m;
  std::uint64_t seed = 1;
  int packets = 60;
  bool reply = false;     // radio 0 answers every packet it gets at once
  int min_receivers = 1;  // the shared decode for every transmission, however few receive
};

Outcome run(const Team& t, bool byte_decode, bool shortcut) {
  PhyParams p = t.p;
  p.uart.byte_decode = byte_decode;
  p.uart.acquire_shortcut = shortcut;
  p.uart.acquire_min_receivers = t.min_receivers;
  des::Simulator sim;
  des::RandomStreams streams(t.seed, 0);
  Channel ch(sim, p, streams);
  Outcome out;
  std::vector<Transceiver*> r;
  for (int i = 0; i < t.radios; ++i) {
    r.push_back(&ch.add_transceiver({t.x_m[static_cast<std::size_t>(i)], 0}));
    r.back()->on_receive([&out, &r, i, &t](const ReceivedPacket& pk) {
      out.got.push_back(pk);
      if (t.reply && i == 0 && pk.data.size() > 1) r[0]->send({pk.data.begin(), pk.data.end() - 1});
    });
    r.back()->power_on();
  }
  std::mt19937_64 rng(t.seed * 31 + 7);
  for (int k = 0; k < t.packets; ++k) {
    const auto who = static_cast<std::size_t>(rng() % static_cast<std::uint64_t>(t.radios));
    const Time at = Time::us(static_cast<std::int64_t>(4000 + rng() % 8'000'000));
    std::vector<std::uint8_t> data(1 + rng() % 40);
    for (auto& d : data) d = static_cast<std::uint8_t>(rng() % 4 == 0 ? 0x02 + rng() % 2 : rng());
    const int kind = static_cast<int>(rng() % 6);
    if (kind >= 2) {
      sim.schedule_at(at, [&r, who, data] { r[who]->send(data); });
      continue;
    }
    // Raw wire bytes: two packets in one transmission, or a packet cut before its EOM
    // (the deframer is left inside a packet).
    std::vector<std::uint8_t> wire = encode_packet(p.framing, r[who]->address(), data);
    if (kind == 0) {
      const auto again = encode_packet(p.framing, 0x81, data);
      wire.insert(wire.end(), again.begin() + som_index(p.framing), again.end());
    } else {
      wire.resize(wire.size() - 1 - rng() % 3);
    }
    sim.schedule_at(at, [&r, who, wire] { r[who]->send_wire(wire); });
  }
  for (int k = 0; k < 6; ++k) {  // switch a radio off and on again at arbitrary instants
    const auto who = static_cast<std::size_t>(rng() % static_cast<std::uint64_t>(t.radios));
    const auto off = static_cast<std::int64_t>(rng() % 8'000'000);
    const auto on = off + static_cast<std::int64_t>(rng() % 300'000);
    sim.schedule_at(Time::us(off), [&r, who] { r[who]->power_off(); });
    sim.schedule_at(Time::us(on), [&r, who] { r[who]->power_on(); });
  }
  sim.run_until(Time::s(9));
  for (auto* x : r) out.stats.push_back(x->stats());
  return out;
}

TEST(AcquireShortcut, SharedCleanDecodeEqualsFeedingEveryByteOnRandomTeams) {
  std::mt19937_64 rng(2026);
  std::uint64_t jumps = 0, packets = 0;
  for (int c = 0; c < 40; ++c) {
    Team t;
    t.seed = 100 + static_cast<std::uint64_t>(c);
    t.radios = 2 + static_cast<int>(rng() % 4);
    t.p.uart.clock_offset_ppm = std::vector<double>{0, 0, 300, -4000, 15000, -15000}[rng() % 6];
    t.p.framing.escaping = rng() % 3 == 0;
    t.p.framing.crc = rng() % 3 == 0;
    if (rng() % 4 == 0) t.p.radio.capture_threshold_db = 6;
    if (rng() % 4 == 0) t.p.slicer.packet_error_draws = true;
    t.reply = rng() % 3 == 0;
    // Links from ~8 dB (errors everywhere) to ~60 dB (settled, error-free).
    for (int i = 0; i < t.radios; ++i)
      t.x_m.push_back(distance_for_snr_db(t.p.radio, 8.0 + static_cast<double>(rng() % 52)) *
                      (i % 2 == 0 ? 0.5 : 1.0) * static_cast<double>(i + 1) /
                      static_cast<double>(t.radios));
    SCOPED_TRACE(c);
    const Outcome fast = run(t, true, true);
    const Outcome bytes = run(t, true, false);
    const Outcome bits = run(t, false, false);
    expect_same(fast, bytes, true);
    expect_same(fast, bits, false);
    for (const auto& s : fast.stats) {
      jumps += s.chain_jumps;
      packets += s.packets;
    }
    for (const auto& s : bytes.stats) EXPECT_EQ(s.chain_jumps, 0u);
  }
  // The shortcut carries most packets of these teams.
  EXPECT_GT(jumps, packets / 2) << jumps << " jumps, " << packets << " packets";
}

TEST(AcquireShortcut, FewReceiversDecodeOnTheirOwnWithTheSameResults) {
  // Three radios: each transmission has at most two receivers in range, below the
  // default threshold, so nobody jumps; with a threshold of 1 the same team jumps, and both give
  // the reference's packets.
  Team t;
  t.radios = 3;
  t.x_m = {0, 2, 5};
  t.min_receivers = PhyParams{}.uart.acquire_min_receivers;
  ASSERT_GT(t.min_receivers, 2);
  const Outcome own = run(t, true, true);
  t.min_receivers = 1;
  const Outcome shared = run(t, true, true);
  const Outcome bytes = run(t, true, false);
  expect_same(own, bytes, true);
  expect_same(shared, bytes, true);
  std::uint64_t own_jumps = 0, shared_jumps = 0;
  for (const auto& s : own.stats) own_jumps += s.chain_jumps;
  for (const auto& s : shared.stats) shared_jumps += s.chain_jumps;
  EXPECT_EQ(own_jumps, 0u);
  EXPECT_GT(shared_jumps, 0u);
}

TEST(AcquireShortcut, KeyOffIsTheReferencePathAndBitSamplingIgnoresIt) {
  Team t;
  t.radios = 3;
  t.x_m = {0, 3, 6};
  t.p.uart.byte_decode = false;
  const Outcome a = run(t, false, true);
  const Outcome b = run(t, false, false);
  expect_same(a, b, true);
  for (const auto& s : a.stats) EXPECT_EQ(s.chain_jumps, 0u);
}

}  // namespace
}  // namespace gremlins::phy
