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
// and every frame lasts at least min_frame_period. With the adaptive join scheme an
// ar_tdma frame has k >= 1 join slots: F + (k - 1) L(join reply). With the bursts
// scheme its K join slots come in B = ceil(K / join_slots_max) bursts, each after its
// own join query: F + (K - 1) L(join reply) + (B - 1) L(join query), and K is at most
// join_slots_cap(n) = max(join_slots_max, floor(join_share F(n) / L(join reply))).
//
// Timing assumption the election relies on (MacParams::listen_s): a robot that hears
// nothing for listen_s concludes that no team exists, so listen_s must exceed the
// longest silence of a running team, longest_silence():
//   2 turnaround + guard          between the packets of two consecutive slots
//   + k_max L(join reply)         every join slot of a frame (bursts: of one burst;
//                                 the next burst's join query ends the silence) empty
//   + (J - 1) L(sync)             a lone or new leader's idle jitter (J = lone_jitter_slots)
//   + max(0, min_frame_period - F_lone)   idle before the next frame of a lone leader
// (a frame in which members fail to answer is longer still; that is a failure, which
// the listener then rightly treats like one).

#include <cstddef>
#include <functional>

#include "des/time.hpp"
#include "mac/messages.hpp"
#include "mac/params.hpp"
#include "mac/radio.hpp"

namespace gremlins::mac {

struct SlotTiming {
  // The message layout the slots are sized for (layout_of the parameters; with the bursts
  // scheme the join query's bursts byte only when the team can need a second burst).
  Layout layout;
  des::Time turnaround;
  des::Time guard;
  des::Time min_frame_period;
  Schedule schedule = Schedule::ar_tdma;
  des::Time sync, poll, reply, join_query, join_reply, data;  // slot lengths L(m)
  std::int64_t join_slots_max = 1;  // join slots after one join query (adaptive, bursts)
  bool join_bursts = false;         // the bursts join scheme, in a team that can need 2+ bursts
  double join_share = 0;            // bursts: the join phase's share of the frame, at most
  std::int64_t lone_jitter_slots = 1;

  static SlotTiming from(const Radio& r, const MacParams& p);
  // The same from an airtime function (wire bytes -> on-air time) and the turnaround, for
  // checks made before any radio exists.
  static SlotTiming from(const std::function<des::Time(std::size_t)>& airtime, des::Time turnaround,
                         const MacParams& p);
  // Delay from a trigger packet's arrival to the start of the slot that follows it.
  des::Time response_delay() const { return turnaround + guard; }
  // ar_tdma: n members, `data_slots` data slots (leader's included).
  des::Time frame_ar(std::int64_t members, std::int64_t data_slots) const;
  // sync_assigned: `slots` member slots.
  des::Time frame_sa(std::int64_t slots) const;
  // Frame length when every member and the leader send data, floored by min_frame_period
  // (one join slot: the steady frame).
  des::Time frame_full(std::int64_t members) const;
  // The most join slots a frame of a leader with `members` members may have.
  std::int64_t join_slots_cap(std::int64_t members) const;
  // Join bursts (join queries) of a join phase of k slots: ceil(k / join_slots_max).
  std::int64_t join_bursts_for(std::int64_t k) const;
  // A join phase of k slots: its queries and slots.
  des::Time join_phase(std::int64_t k) const;
  // The longest frame: frame_full with join_slots_cap join slots (follower deadlines).
  des::Time frame_longest(std::int64_t members) const;
  // The longest silence of a running team (see above).
  des::Time longest_silence() const;
};

}  // namespace gremlins::mac
