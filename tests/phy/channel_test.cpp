#include "phy/channel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "phy/path_loss.hpp"
#include "phy/transceiver.hpp"

namespace gremlins::phy {
namespace {

using des::Time;

const std::vector<std::uint8_t> kData = {0x91, 0xA2, 0xB3, 0xC4, 0xD5};

TEST(Channel, ReceiversAtTheSameNoiseLevelShareOneErrorTable) {
  des::Simulator sim;
  Channel ch(sim, {}, des::RandomStreams(1, 0));
  const double d = distance_for_snr_db(ch.params().radio, 25);
  auto& tx = ch.add_transceiver({0, 0});
  std::vector<Transceiver*> rx;
  for (int i = 0; i < 6; ++i) {
    const double a = i * 1.0472;  // the same distance, six directions
    rx.push_back(&ch.add_transceiver({d * std::cos(a), d * std::sin(a)}));
  }
  tx.power_on();
  for (auto* r : rx) r->power_on();
  sim.run_until(Time::ms(10));
  for (int k = 0; k < 5; ++k) tx.send(kData);
  sim.run_until(Time::s(2));
  // one table for the six receivers (cos/sin make their distances differ in the last
  // bits; the SNR grid maps them to one level)
  EXPECT_EQ(ch.error_tables_built(), 1u);
  EXPECT_EQ(&ch.error_table(-80.0), &ch.error_table(-80.0 + 1e-9));
}

// The tables of levels that share a slot of the channel's direct-mapped front (grid
// indices 1024 apart), asked for in turn, and after the cache was emptied: each is the
// table of its own level.
TEST(Channel, ErrorTablesOfLevelsThatShareACacheSlotStayApart) {
  des::Simulator sim;
  Channel ch(sim, {}, des::RandomStreams(1, 0));
  const RadioParams& r = ch.params().radio;
  const double step = ch.params().slicer.snr_step_db;
  ASSERT_GT(step, 0);
  const auto sigma_at = [&](double p_dbm) {
    const double snr = p_dbm - r.noise_floor_dbm - r.detector_loss_db;
    return sigma_for_snr_db(std::round(snr / step) * step);
  };
  const double p0 = r.noise_floor_dbm + r.detector_loss_db + 10.0;
  const double p1 = p0 + 1024 * step;
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(ch.error_table(p0).sigma(), sigma_at(p0));
    EXPECT_EQ(ch.error_table(p1).sigma(), sigma_at(p1));
  }
  EXPECT_EQ(ch.error_tables_built(), 2u);
  for (std::size_t i = 0; i <= Channel::kMaxTables; ++i)
    ch.error_table(p0 + static_cast<double>(i) * step);
  EXPECT_GT(ch.error_table_generation(), 0u);
  EXPECT_EQ(ch.error_table(p1).sigma(), sigma_at(p1));
  EXPECT_EQ(ch.error_table(p0).sigma(), sigma_at(p0));
}

struct Outcomes {
  int intact = 0, corrupt = 0, packets = 0;
};

// Packets from one transmitter to receivers at off-grid SNRs around 21-24 dB, where
// about one short packet in ten is lost.
Outcomes run_link(double step_db, std::uint64_t seed, bool packet_draws = false) {
  PhyParams p;
  p.slicer.snr_step_db = step_db;
  p.slicer.packet_error_draws = packet_draws;
  des::Simulator sim;
  Channel ch(sim, p, des::RandomStreams(seed, 0));
  auto& tx = ch.add_transceiver({0, 0});
  Outcomes o;
  std::vector<Transceiver*> rx;
  for (const double snr : {21.013, 21.977, 23.0071, 23.9937}) {
    const double d = distance_for_snr_db(p.radio, snr);
    auto& r = ch.add_transceiver({d, 0});
    r.on_receive([&o](const ReceivedPacket& pk) {
      if (pk.data == kData) o.intact += pk.corrupt ? 0 : 1;
      o.corrupt += pk.corrupt ? 1 : 0;
    });
    rx.push_back(&r);
  }
  tx.power_on();
  for (auto* r : rx) r->power_on();
  sim.run_until(Time::ms(10));
  for (int k = 0; k < 600; ++k) {
    tx.send(kData);
    sim.run_until(sim.now() + Time::ms(100));
  }
  o.packets = 600 * static_cast<int>(rx.size());
  return o;
}

double z_two_proportions(int a, int b, int n) {
  const double pa = static_cast<double>(a) / n, pb = static_cast<double>(b) / n;
  const double pool = (pa + pb) / 2;
  const double se = std::sqrt(2 * pool * (1 - pool) / n);
  return se > 0 ? (pa - pb) / se : 0.0;
}

TEST(Channel, SnrGridGivesTheSamePacketOutcomesAsExactPowersInDistribution) {
  // Shortcut (default 0.02 dB grid) against the exact per-power tables, independent
  // seeds: the intact and corrupt counts agree within 4 standard errors (a 0.01 dB
  // offset changes a loss rate near 10% by about 0.1%, far below the test's resolution;
  // a grid of 1 dB would fail it).
  const Outcomes grid = run_link(0.02, 11);
  const Outcomes exact = run_link(0.0, 12);
  ASSERT_EQ(grid.packets, exact.packets);
  const int lost = exact.packets - exact.intact;
  ASSERT_GT(lost, 50);  // the regime is informative: many packets lost
  ASSERT_LT(lost, exact.packets / 2);
  EXPECT_LT(std::abs(z_two_proportions(grid.intact, exact.intact, grid.packets)), 4.0);
  EXPECT_LT(std::abs(z_two_proportions(grid.corrupt, exact.corrupt, grid.packets)), 4.0);
}

TEST(Channel, PerPacketErrorDrawsGiveTheSamePacketOutcomesAsPerBlockDraws) {
  // The default per-packet draws against the per-block reference path, independent
  // seeds, in a regime where one packet in ten is lost: intact and corrupt counts agree
  // within 4 standard errors.
  const Outcomes packet = run_link(0.02, 21, true);
  const Outcomes block = run_link(0.02, 22, false);
  ASSERT_EQ(packet.packets, block.packets);
  const int lost = block.packets - block.intact;
  ASSERT_GT(lost, 50);
  ASSERT_LT(lost, block.packets / 2);
  EXPECT_LT(std::abs(z_two_proportions(packet.intact, block.intact, packet.packets)), 4.0);
  EXPECT_LT(std::abs(z_two_proportions(packet.corrupt, block.corrupt, packet.packets)), 4.0);
}

TEST(Channel, NoiseCellsShorterThanTheMinimumAreClampedNotDividedByZero) {
  PhyParams p;
  p.slicer.noise_cell_s = 1e-13;  // rounds to 0 ps
  des::Simulator sim;
  Channel ch(sim, p, des::RandomStreams(1, 0));
  EXPECT_EQ(ch.noise_cell_ps(), static_cast<Ps>(kMinNoiseCellS * 1e12));
  auto& r = ch.add_transceiver({0, 0});
  r.power_on();
  sim.run_until(Time::ms(50));  // decodes noise in bounded time
  EXPECT_GT(r.stats().bytes, 0u);
}

}  // namespace
}  // namespace gremlins::phy
