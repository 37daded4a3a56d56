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

// One frame period everywhere (mac::TeamRecorder::mean_frame_period_s): the broadcast
// period every robot's Comms reports, the medium's (the mission's request latency and
// trace) and its frame_period_s metric are one number, and the silence while the team
// elects a new leader is no part of it.
TEST(AllianceWorld, MacFramePeriodIsOneNumberWithoutTheElectionGap) {
  AllianceMedium m;
  m.medium = mission::MediumKind::mac;
  const behavior::TaskTable table(3, {{"c", {1, 2}}});
  AllianceWorld w(m, table, 3, 1.0, 10.0, des::RandomStreams(5, 0));
  w.sim().schedule_at(Time::s(10), [&] { w.kill(0); });  // the warm-started leader
  w.sim().schedule_at(Time::s(20), [&] { w.power_on(0); });
  w.sim().run_until(Time::s(60));
  const auto& rec = *w.recorder();
  ASSERT_GE(rec.leaders_elected, 1u);
  ASSERT_NE(rec.frames.back().leader, 0);
  const double period = w.broadcast_period_s();
  for (int r = 0; r < 3; ++r) EXPECT_EQ(w.comms(r).broadcast_period_s(), period);
  ASSERT_TRUE(w.stats().frame_period_s.has_value());
  EXPECT_EQ(*w.stats().frame_period_s, period);
  EXPECT_EQ(rec.mean_frame_period_s().value(), period);
  // Every frame from the first to the last, the election included, is longer.
  const auto& f = rec.frames;
  const double first_to_last = (f.back().t - f.front().t).to_seconds() / double(f.size() - 1);
  EXPECT_LT(period, first_to_last);
  EXPECT_LE(period, w.team()->timing().frame_longest(2).to_seconds());
}

}  // namespace
}  // namespace gremlins::sim
