#pragma once
// Slot lengths of both schedules, derived from the radio's packet airtimes and turnaround
// (never from constants). A slot carries one packet:
//
//   L(m) = turnaround + airtime(m) + turnaround + guard
//
// (switch to transmit, the packet, switch back to receive, guard). The leader starts each
// slot at an exact time. A robot answering a message m schedules its own slot to start at
// arrival(m) + turnaround + guard, its estimate of the end of m's slot (arrival is at
// most one bit before the true end of m's airtime).
//
// ar_tdma frame with n members of which d (plus the leader) send data:
//   F = L(sync) + n (L(poll) + L(reply)) + L(join query) + L(join reply) + (d) L(data)
// sync_assigned frame with s member slots:
//   F = L(sync) + (1 + s) L(data) + L(join reply)
// and every frame lasts at least min_frame_period.

#include "des/time.hpp"
#include "mac/messages.hpp"
#include "mac/params.hpp"
#include "mac/radio.hpp"

namespace gremlins::mac {

struct SlotTiming {
  des::Time turnaround;
  des::Time guard;
  des::Time min_frame_period;
  Schedule schedule = Schedule::ar_tdma;
  des::Time sync, poll, reply, join_query, join_reply, data;  // slot lengths L(m)

  static SlotTiming from(const Radio& r, const MacParams& p);
  // Delay from a trigger packet's arrival to the start of the slot that follows it.
  des::Time response_delay() const { return turnaround + guard; }
  // ar_tdma: n members, `data_slots` data slots (leader's included).
  des::Time frame_ar(std::int64_t members, std::int64_t data_slots) const;
  // sync_assigned: `slots` member slots.
  des::Time frame_sa(std::int64_t slots) const;
  // Frame length when every member and the leader send data, floored by min_frame_period.
  des::Time frame_full(std::int64_t members) const;
};

}  // namespace gremlins::mac
