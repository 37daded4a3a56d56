#pragma once
// Every parameter of the MAC in one place: value, unit, default and the reason for the
// default. The thesis (section 5.4.2) gives the frame structure and no numbers; all the
// numbers below are assumptions stated as such (docs/mac.md discusses each).
// sim/experiments/mac_params.cpp exposes them to experiment files with the same defaults.

#include <cstdint>

#include "mac/messages.hpp"

namespace gremlins::mac {

enum class Schedule : std::uint8_t {
  // Thesis figure 5.17: sync, a poll + reply pair per member, join query + join slot,
  // then a data slot per member that answered "has data".
  ar_tdma,
  // Alternative: the sync message assigns slots (one join accepted per frame, in the
  // next sync); every member sends its sign-board in its own slot each frame, which is
  // also its proof of life. No poll round trips; then a join slot.
  sync_assigned,
};

struct MacParams {
  Schedule schedule = Schedule::ar_tdma;
  // Width of ids in messages, bytes: 1 (thesis, up to 254 robots) or 2.
  int id_bytes = 1;
  // Guard time added to every slot, s: absorbs the up-to-one-bit difference between a
  // packet's arrival (EOM stop-bit sample) and its true end, and UART sampling jitter.
  // Assumption: 1 ms (2.4 bit times at 2400 bit/s).
  double guard_s = 1e-3;
  // Power-up listen time, s, before a robot that heard nothing declares itself leader
  // (thesis: "monitors the communication channel for a short time"). Must exceed the
  // longest silence inside a running frame: guard gaps and any idle time set by
  // min_frame_period_s. Assumption: 0.5 s.
  double listen_s = 0.5;
  // Randomised listen (power-up and re-election): the listen time is extended by
  // U{0..K-1} claim slots of one sync slot each, K = max(claim_slots_min,
  // claim_slots_per_member * members known). Two robots conflict only if they draw the
  // same claim slot. Assumption: 8 and 4.
  int claim_slots_min = 8;
  int claim_slots_per_member = 4;
  // A leader without members ends each frame with an idle of U{0..lone_jitter_slots-1}
  // sync slots: two lone leaders whose frames coincide (half duplex: neither hears the
  // other) drift apart until one hears the other and the lower id yields. 1 = no jitter.
  // Assumption: 8.
  int lone_jitter_slots = 8;
  // The same jitter applies to the first frames of an elected leader: two followers that
  // drew the same claim slot become leaders at the same instant, adopt the same team and
  // run identical frames in lockstep (their identical polls even superpose cleanly), deaf
  // to each other for ever. Jitter separates them so that one hears the other's sync.
  // Assumption: 4 frames.
  int new_leader_jitter_frames = 4;
  // A leader alone for this many frames relinquishes and listens again with a doubled
  // claim window (0 = never). Without it, a mass power-up can leave dozens of lone leaders
  // whose overlapping frames jam each other for ever. Assumption: 8 frames.
  int lone_relinquish_frames = 8;
  // A member is removed after this many consecutive missed polls (thesis: 1).
  int missed_polls = 1;
  // A follower declares its leader lost when no sync arrived for missed_syncs times the
  // longest possible frame for the announced team size. Assumption: 2 (one lost sync is
  // tolerated; the thesis does not treat leader failure).
  int missed_syncs = 2;
  // Join backoff: after a failed join (not polled / not accepted in the next frame), a
  // robot skips U{0..W-1} join slots, W doubling from join_backoff_initial up to
  // join_backoff_max (binary exponential backoff over frames). Assumption: 2 and 256.
  int join_backoff_initial = 2;
  int join_backoff_max = 256;
  // A robot asks for a data slot when its board changed or it has not sent it for this
  // many frames (1 = every frame, the thesis's "once per frame").
  int board_refresh_frames = 1;
  // Frames start no more often than this, s (0 = back to back). The thesis's 3-robot
  // team ran "approximately one frame per second".
  double min_frame_period_s = 0.0;
  // A new leader elected after the old one's death starts from the member list it heard
  // polled in the old leader's last frame (ar_tdma only), instead of rebuilding the team
  // one join per frame.
  bool adopt_team = true;
  // Sign-board layout in the data message (messages.hpp): the 8-bit impatience and
  // acquiescence levels are optional telemetry (thesis figure 5.16 shows them; ALLIANCE
  // never reads them), and the ALLIANCE progression fields (completed sets, task
  // instance) are sent when the behaviour layer runs over the MAC. Each costs 2 bytes
  // (about 2.3 wire bytes after the 7-in-8 code) per data slot.
  bool board_levels = true;
  bool board_progress = false;
};

// The message layout these parameters give.
inline Layout layout_of(const MacParams& p) {
  Layout l;
  l.id_bytes = p.id_bytes;
  l.assignments = p.schedule == Schedule::sync_assigned;
  l.levels = p.board_levels;
  l.progress = p.board_progress;
  return l;
}

}  // namespace gremlins::mac
