#include "sim/experiments/alliance_world.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace gremlins::sim {
namespace {

using des::Time;

// Addressed requests over the MAC medium: the bit-level PHY, a warm-started team, one
// request field per data slot.
TEST(AllianceWorld, RequestsOverTheMacReachTheirAddresseeWithinAFrameOrTwo) {
  AllianceMedium m;
  m.medium = mission::MediumKind::mac;
  m.mac.request_fields = 1;
  const behavior::TaskTable table(3, {{"c", {1, 2}}});
  const des::RandomStreams streams(11, 0);
  AllianceWorld w(m, table, 3, 1.0, 10.0, streams);
  std::vector<behavior::Request> got;
  w.comms(2).on_request([&](const behavior::Request& r) { got.push_back(r); });
  w.sim().schedule_at(Time::s(20), [&] { EXPECT_TRUE(w.comms(1).send_request(2, 4, 9)); });
  w.sim().run_until(Time::s(30));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].from, 1);
  EXPECT_EQ(got[0].to, 2);
  EXPECT_EQ(got[0].what, 4);
  EXPECT_EQ(got[0].arg, 9);
  const double period = w.broadcast_period_s();
  ASSERT_GT(period, 0);
  EXPECT_LE(got[0].received.to_seconds() - 20.0, 2 * period + 0.5);
  // Without request fields the MAC cannot carry them, and says so.
  AllianceMedium plain;
  plain.medium = mission::MediumKind::mac;
  AllianceWorld w2(plain, table, 2, 1.0, 10.0, streams);
  EXPECT_FALSE(w2.comms(1).send_request(0, 1, 1));
}

}  // namespace
}  // namespace gremlins::sim
