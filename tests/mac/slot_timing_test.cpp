#include "mac/slot_timing.hpp"

#include <gtest/gtest.h>

#include "mac/fake_radio.hpp"

namespace gremlins::mac {
namespace {

using des::Time;

TEST(SlotTiming, EverySlotIsTwoTurnaroundsAirtimeAndGuard) {
  des::Simulator sim;
  FakeMedium m(sim);
  auto& r = m.add();
  MacParams p;
  const auto t = SlotTiming::from(r, p);
  const Layout l = t.layout;
  const Time bit = m.timing().bit_time;
  auto expect = [&](MsgType type) {
    return 2 * Time::ms(1) + bit * (10 * (12 + static_cast<std::int64_t>(wire_size(type, l)))) +
           Time::ms(1);
  };
  EXPECT_EQ(t.sync, expect(MsgType::sync));
  EXPECT_EQ(t.poll, expect(MsgType::poll));
  EXPECT_EQ(t.reply, expect(MsgType::poll_reply));
  EXPECT_EQ(t.join_query, expect(MsgType::join_query));
  EXPECT_EQ(t.join_reply, expect(MsgType::join_reply));
  EXPECT_EQ(t.data, expect(MsgType::data));
  EXPECT_EQ(t.response_delay(), Time::ms(2));
}

TEST(SlotTiming, FrameLengthsFollowTheSlotSequence) {
  des::Simulator sim;
  FakeMedium m(sim);
  auto& r = m.add();
  MacParams p;
  auto t = SlotTiming::from(r, p);
  EXPECT_EQ(t.frame_ar(0, 0), t.sync + t.join_query + t.join_reply);
  EXPECT_EQ(t.frame_ar(3, 2),
            t.sync + 3 * (t.poll + t.reply) + t.join_query + t.join_reply + 2 * t.data);
  EXPECT_EQ(t.frame_full(3), t.frame_ar(3, 4));
  p.schedule = Schedule::sync_assigned;
  t = SlotTiming::from(r, p);
  EXPECT_EQ(t.frame_sa(5), t.sync + 6 * t.data + t.join_reply);
  EXPECT_EQ(t.frame_full(5), t.frame_sa(5));
  t.min_frame_period = Time::s(100);
  EXPECT_EQ(t.frame_full(5), Time::s(100));
}

TEST(SlotTiming, WideIdsLengthenTheSlotsThatCarryIds) {
  des::Simulator sim;
  FakeMedium m(sim);
  auto& r = m.add();
  MacParams p;
  const auto narrow = SlotTiming::from(r, p);
  p.id_bytes = 2;
  const auto wide = SlotTiming::from(r, p);
  EXPECT_GT(wide.poll, narrow.poll);
  EXPECT_GT(wide.sync, narrow.sync);
}

}  // namespace
}  // namespace gremlins::mac
