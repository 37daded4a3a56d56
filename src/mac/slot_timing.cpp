#include "mac/slot_timing.hpp"

#include <algorithm>
#include <cmath>

namespace gremlins::mac {

SlotTiming SlotTiming::from(const Radio& r, const MacParams& p) {
  return from([&r](std::size_t n) { return r.airtime(n); }, r.turnaround(), p);
}

SlotTiming SlotTiming::from(const std::function<des::Time(std::size_t)>& airtime,
                            des::Time turnaround, const MacParams& p) {
  SlotTiming t;
  t.layout = layout_of(p);
  t.turnaround = turnaround;
  t.guard = des::Time::from_seconds(p.guard_s);
  t.min_frame_period = des::Time::from_seconds(p.min_frame_period_s);
  t.schedule = p.schedule;
  const bool ar = p.schedule == Schedule::ar_tdma;
  t.join_slots_max = ar && p.join_scheme != JoinScheme::thesis ? std::max(p.join_slots_max, 1) : 1;
  t.join_bursts = ar && p.join_scheme == JoinScheme::bursts;
  t.join_share = t.join_bursts ? std::max(p.join_share, 0.0) : 0.0;
  t.lone_jitter_slots = std::max(p.lone_jitter_slots, 1);
  auto slots = [&] {
    auto len = [&](MsgType m) {
      return 2 * t.turnaround + airtime(wire_size(m, t.layout)) + t.guard;
    };
    t.sync = len(MsgType::sync);
    t.poll = len(MsgType::poll);
    t.reply = len(MsgType::poll_reply);
    t.join_query = len(MsgType::join_query);
    t.join_reply = len(MsgType::join_reply);
    t.data = len(MsgType::data);
  };
  slots();
  // * A team that can never need a second burst (join_slots_cap of its largest member
  // count is one burst) sends the join query without the bursts byte, as adaptive does.
  const std::int64_t fleet = p.fleet_size > 0 ? p.fleet_size : t.layout.max_id() + 1;
  if (t.join_bursts && t.join_slots_cap(fleet - 1) <= t.join_slots_max) {
    t.layout.join_bursts = false;
    t.join_bursts = false;
    slots();
  }
  return t;
}

des::Time SlotTiming::frame_ar(std::int64_t members, std::int64_t data_slots) const {
  return sync + members * (poll + reply) + join_query + join_reply + data_slots * data;
}

des::Time SlotTiming::frame_sa(std::int64_t slots) const {
  return sync + (1 + slots) * data + join_reply;
}

std::int64_t SlotTiming::join_slots_cap(std::int64_t members) const {
  if (!join_bursts) return join_slots_max;
  // A join query announces at most 255 bursts after itself.
  const std::int64_t most = 256 * join_slots_max;
  const double share = join_share * frame_full(members).to_seconds() / join_reply.to_seconds();
  const auto k = static_cast<std::int64_t>(std::min(std::floor(share), static_cast<double>(most)));
  return std::clamp(k, join_slots_max, most);
}

std::int64_t SlotTiming::join_bursts_for(std::int64_t k) const {
  return join_bursts ? std::max<std::int64_t>(1, (k + join_slots_max - 1) / join_slots_max) : 1;
}

des::Time SlotTiming::join_phase(std::int64_t k) const {
  return join_bursts_for(k) * join_query + k * join_reply;
}

des::Time SlotTiming::frame_longest(std::int64_t members) const {
  return frame_full(members) + join_phase(join_slots_cap(members)) - join_phase(1);
}

des::Time SlotTiming::longest_silence() const {
  const des::Time lone = frame_ar(0, 1);
  const des::Time idle = std::max(des::Time::zero(), min_frame_period - lone);
  return 2 * turnaround + guard + join_slots_max * join_reply + (lone_jitter_slots - 1) * sync +
         idle;
}

des::Time SlotTiming::frame_full(std::int64_t members) const {
  const des::Time f =
      schedule == Schedule::ar_tdma ? frame_ar(members, members + 1) : frame_sa(members);
  return std::max(f, min_frame_period);
}

}  // namespace gremlins::mac
