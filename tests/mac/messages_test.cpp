#include "mac/messages.hpp"

#include <gtest/gtest.h>

namespace gremlins::mac {
namespace {

std::vector<Message> samples(const Layout& l) {
  std::vector<Message> v;
  Message s;
  s.type = MsgType::sync;
  s.id = 7;
  s.seq = 200;
  s.count = 42;
  s.accept_id = l.assignments ? RobotId{9} : l.none();
  s.accept_slot = l.assignments ? 3 : 0;
  s.removed_id = l.none();
  s.slots = l.assignments ? 44 : 0;
  v.push_back(s);
  Message p;
  p.type = MsgType::poll;
  p.id = 2;
  p.count = 3;
  v.push_back(p);
  Message r;
  r.type = MsgType::poll_reply;
  r.id = 3;
  r.has_data = true;
  v.push_back(r);
  Message q;
  q.type = MsgType::join_query;
  q.id = 1;
  q.count = 16;
  v.push_back(q);
  Message j;
  j.type = MsgType::join_reply;
  j.id = 2;
  v.push_back(j);
  Message d;
  d.type = MsgType::data;
  d.id = 3;
  d.board = {0x02, 0x03, 0x10, 0xFF};  // marker values inside the board
  v.push_back(d);
  return v;
}

void expect_same(const Message& a, const Message& b, const Layout& l) {
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.id, b.id);
  if (a.type == MsgType::sync) {
    EXPECT_EQ(a.seq, b.seq);
    EXPECT_EQ(a.count, b.count);
    if (l.assignments) {
      EXPECT_EQ(a.accept_id, b.accept_id);
      EXPECT_EQ(a.accept_slot, b.accept_slot);
      EXPECT_EQ(a.removed_id, b.removed_id);
      EXPECT_EQ(a.slots, b.slots);
    }
  }
  if (a.type == MsgType::poll || a.type == MsgType::join_query) {
    EXPECT_EQ(a.count, b.count);
  }
  if (a.type == MsgType::join_query) {
    EXPECT_EQ(a.slots, b.slots);
    EXPECT_EQ(a.permit, b.permit);
  }
  if (a.type == MsgType::poll_reply) {
    EXPECT_EQ(a.has_data, b.has_data);
  }
  if (a.type == MsgType::data) {
    EXPECT_EQ(a.board, b.board);
  }
}

TEST(Messages, EveryTypeRoundTripsWithNarrowAndWideIdsAndBothSchedules) {
  for (const int w : {1, 2}) {
    for (const bool a : {false, true}) {
      const Layout l{w, a};
      for (auto m : samples(l)) {
        if (w == 2) m.id = static_cast<RobotId>(m.id + 700);
        if (m.type == MsgType::join_query) {
          m.slots = 5;
          m.permit = 77;
        }
        std::vector<std::uint8_t> wire;
        encode(m, l, wire);
        EXPECT_EQ(wire.size(), wire_size(m.type, l));
        const auto back = decode(wire, l);
        ASSERT_TRUE(back.has_value());
        expect_same(m, *back, l);
      }
    }
  }
}

TEST(Messages, NoWireByteCanBeAFramingMarker) {
  const Layout l{1, false};
  for (const auto& m : samples(l)) {
    std::vector<std::uint8_t> wire;
    encode(m, l, wire);
    for (const auto b : wire) {
      EXPECT_GE(b, 0x80);
      EXPECT_NE(b, 0x02);
      EXPECT_NE(b, 0x03);
    }
  }
}

TEST(Messages, CodedSizeIsCeilingOfEightSeventhsOfLogicalSize) {
  EXPECT_EQ(coded_size(1), 2u);
  EXPECT_EQ(coded_size(6), 7u);
  EXPECT_EQ(coded_size(7), 8u);
  EXPECT_EQ(coded_size(8), 10u);
  EXPECT_EQ(wire_size(MsgType::data, Layout{1, false}), 7u);
  EXPECT_EQ(wire_size(MsgType::poll, Layout{1, false}), 4u);
}

TEST(Messages, DecodeRejectsTruncationClearedTopBitsAndUnknownTypes) {
  const Layout l{1, false};
  Message d;
  d.type = MsgType::data;
  d.id = 5;
  std::vector<std::uint8_t> wire;
  encode(d, l, wire);
  auto cut = wire;
  cut.pop_back();
  EXPECT_FALSE(decode(cut, l).has_value());
  auto flipped = wire;
  flipped[2] &= 0x7F;
  EXPECT_FALSE(decode(flipped, l).has_value());
  const std::vector<std::uint8_t> logical = {9, 1};
  std::vector<std::uint8_t> unknown;
  code_7in8(logical, unknown);
  EXPECT_FALSE(decode(unknown, l).has_value());
  EXPECT_FALSE(decode({}, l).has_value());
}

TEST(Messages, NoneIdIsNeverAValidSender) {
  const Layout l{1, false};
  Message j;
  j.type = MsgType::join_reply;
  j.id = l.none();
  std::vector<std::uint8_t> wire;
  encode(j, l, wire);
  EXPECT_FALSE(decode(wire, l).has_value());
}

TEST(Messages, DataCarriesItsAddressedRequestFieldsUsedOrNot) {
  for (const int w : {1, 2}) {
    Layout l;
    l.id_bytes = w;
    l.requests = 3;
    Layout plain = l;
    plain.requests = 0;
    EXPECT_EQ(logical_size(MsgType::data, l),
              logical_size(MsgType::data, plain) + 3 * (static_cast<std::size_t>(w) + 2));
    Message m;
    m.type = MsgType::data;
    m.id = 5;
    m.board.active_set = 4;
    m.requests[0] = {9, 2, 200};
    m.requests[1] = {static_cast<RobotId>(w == 2 ? 700 : 0), 255, 0};
    m.request_count = 2;
    std::vector<std::uint8_t> wire;
    encode(m, l, wire);
    EXPECT_EQ(wire.size(), wire_size(MsgType::data, l));
    const auto back = decode(wire, l);
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->board, m.board);
    ASSERT_EQ(back->request_count, 2);  // the unused third field is not a request
    EXPECT_EQ(back->requests[0], m.requests[0]);
    EXPECT_EQ(back->requests[1], m.requests[1]);
    // Without request fields the same message is the old data message.
    wire.clear();
    encode(m, plain, wire);
    const auto old = decode(wire, plain);
    ASSERT_TRUE(old.has_value());
    EXPECT_EQ(old->request_count, 0);
  }
}

}  // namespace
}  // namespace gremlins::mac
