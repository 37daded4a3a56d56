#include "mac/slot_timing.hpp"

#include <algorithm>

namespace gremlins::mac {

SlotTiming SlotTiming::from(const Radio& r, const MacParams& p) {
  const Layout l = layout_of(p);
  SlotTiming t;
  t.turnaround = r.turnaround();
  t.guard = des::Time::from_seconds(p.guard_s);
  t.min_frame_period = des::Time::from_seconds(p.min_frame_period_s);
  t.schedule = p.schedule;
  auto len = [&](MsgType m) { return 2 * t.turnaround + r.airtime(wire_size(m, l)) + t.guard; };
  t.sync = len(MsgType::sync);
  t.poll = len(MsgType::poll);
  t.reply = len(MsgType::poll_reply);
  t.join_query = len(MsgType::join_query);
  t.join_reply = len(MsgType::join_reply);
  t.data = len(MsgType::data);
  return t;
}

des::Time SlotTiming::frame_ar(std::int64_t members, std::int64_t data_slots) const {
  return sync + members * (poll + reply) + join_query + join_reply + data_slots * data;
}

des::Time SlotTiming::frame_sa(std::int64_t slots) const {
  return sync + (1 + slots) * data + join_reply;
}

des::Time SlotTiming::frame_full(std::int64_t members) const {
  const des::Time f =
      schedule == Schedule::ar_tdma ? frame_ar(members, members + 1) : frame_sa(members);
  return std::max(f, min_frame_period);
}

}  // namespace gremlins::mac
