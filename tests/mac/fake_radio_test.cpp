#include "mac/fake_radio.hpp"

#include <gtest/gtest.h>

namespace gremlins::mac {
namespace {

using des::Time;

struct Rx {
  std::vector<Time> at;
};

TEST(FakeRadio, DeliversAtTheEndOfTurnaroundPlusAirtime) {
  des::Simulator sim;
  FakeMedium m(sim);
  auto& a = m.add();
  auto& b = m.add();
  Rx rb;
  b.on_receive([&](const RadioPacket& p) { rb.at.push_back(p.arrival); });
  a.power_on();
  b.power_on();
  const std::vector<std::uint8_t> pl(4, 0x80);
  sim.schedule(Time::ms(10), [&] { a.send(pl); });
  sim.run();
  ASSERT_EQ(rb.at.size(), 1u);
  EXPECT_EQ(rb.at[0], Time::ms(10) + Time::ms(1) + a.airtime(4));
}

TEST(FakeRadio, OverlappingCarriersDestroyBothPackets) {
  des::Simulator sim;
  FakeMedium m(sim);
  auto& a = m.add();
  auto& b = m.add();
  auto& c = m.add();
  int heard = 0;
  c.on_receive([&](const RadioPacket&) { ++heard; });
  for (auto* r : {&a, &b, &c}) r->power_on();
  const std::vector<std::uint8_t> pl(4, 0x80);
  sim.schedule(Time::ms(10), [&] { a.send(pl); });
  sim.schedule(Time::ms(30), [&] { b.send(pl); });
  sim.run();
  EXPECT_EQ(heard, 0);
  EXPECT_TRUE(m.log()[0].collided);
  EXPECT_TRUE(m.log()[1].collided);
}

TEST(FakeRadio, ATransmittingOrUnreadyRadioIsDeaf) {
  des::Simulator sim;
  FakeMedium m(sim);
  auto& a = m.add();
  auto& b = m.add();
  int heard_b = 0;
  b.on_receive([&](const RadioPacket&) { ++heard_b; });
  const std::vector<std::uint8_t> pl(4, 0x80);
  a.power_on();
  sim.run_until(Time::ms(5));
  b.power_on();  // ready 3 ms later: misses a carrier starting at 5 ms + 1 ms
  a.send(pl);
  sim.run();
  EXPECT_EQ(heard_b, 0);
  sim.schedule(Time::ms(1), [&] { a.send(pl); });
  sim.run();
  EXPECT_EQ(heard_b, 1);
}

TEST(FakeRadio, AlignedPacketsOrTogetherAsOnThePhyAndFailTheCrc) {
  for (const bool crc : {false, true}) {
    des::Simulator sim;
    FakeTiming t;
    t.crc = crc;
    FakeMedium m(sim, t);
    auto& a = m.add();
    auto& b = m.add();
    auto& c = m.add();
    std::vector<RadioPacket> got;
    std::vector<std::vector<std::uint8_t>> data;
    c.on_receive([&](const RadioPacket& p) {
      got.push_back(p);
      data.emplace_back(p.data.begin(), p.data.end());
    });
    for (auto* r : {&a, &b, &c}) r->power_on();
    const std::vector<std::uint8_t> pa = {0x81, 0x90}, pb = {0x82, 0x90};
    sim.schedule(Time::ms(10), [&] { a.send(pa); });
    sim.schedule(Time::ms(10) + Time::us(100), [&] { b.send(pb); });  // within half a bit
    sim.schedule(Time::ms(500), [&] { a.send(pa); });
    sim.schedule(Time::ms(500) + Time::ms(5), [&] { b.send(pb); });  // 12 bits apart
    sim.run();
    ASSERT_EQ(got.size(), 1u) << crc;  // the misaligned pair is destroyed
    EXPECT_EQ(data[0], (std::vector<std::uint8_t>{0x83, 0x90}));
    EXPECT_EQ(got[0].corrupt, crc);
  }
}

}  // namespace
}  // namespace gremlins::mac
