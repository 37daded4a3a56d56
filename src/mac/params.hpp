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

enum class JoinScheme : std::uint8_t {
  // Thesis (figure 5.17): one join slot per frame; a robot whose join failed skips
  // U{0..W-1} join slots, W doubling (join_backoff_initial .. join_backoff_max).
  thesis,
  // * Several join slots per frame, sized by the leader from the outcome of the last
  // frame's join slots (ar_tdma only). The join query announces k slots and a
  // participation probability q; each joiner answers with probability q in one slot
  // drawn uniformly. After the frame the leader estimates the contenders as
  // successes + 2.39 x collided slots (Schoute's estimator for framed ALOHA: a collided
  // slot held 2.39 contenders on average at one contender per slot), the backlog as
  // contenders / q - successes, and sets k = clamp(ceil(backlog), 1, join_slots_max),
  // q = min(1, k / backlog): about one contender per slot, the throughput optimum 1/e.
  // A collided slot is one in which a packet arrived that the leader could not use
  // (corrupt, or failed decode). A robot not accepted simply contends again.
  adaptive,
  // * Join bursts sized for the join rate (ar_tdma only; docs/mac.md "Joining at scale").
  // The adaptive scheme's limits at 1000 robots: at most join_slots_max (32) slots per
  // frame, about 12 joins per 288 s frame, and k = backlog slots, which admits only 1/e
  // of the last few joiners per frame. Two rules replace them:
  //  - the join phase is split into bursts of at most join_slots_max slots, each opened
  //    by its own join query (which announces the bursts that follow), so no silence is
  //    longer than one burst (the listen_s check is unchanged) however many slots the
  //    frame has: up to K_max(n) = max(join_slots_max, floor(join_share x F(n) / L(jr)))
  //    (F(n): the full frame of n members, L(jr): a join slot);
  //  - the leader sizes the join phase for joins per second of frame, not per slot: with
  //    b contenders in K slots a frame admits about b exp(-b/K) robots and lasts
  //    F + K L, so K = b/2 + sqrt(b^2/4 + b F / L) (L: a join slot plus its share of the
  //    burst's join query), capped at K_max(n); q = min(1, K / b) as in adaptive.
  // A joiner answers in at most one slot of a frame's join phase, drawn uniformly over
  // the slots that follow the first join query it hears; a follower's data slots follow
  // the last burst, whose position every join query of the frame gives.
  bursts,
};

struct MacParams {
  Schedule schedule = Schedule::ar_tdma;
  // How robots join a team (ar_tdma; sync_assigned always has one join slot and backs
  // off as in the thesis scheme).
  // Default bursts: at 10, 30 and 100 robots powered within 1 s it formed as fast as or
  // faster than adaptive (docs/mac.md), and it is the one that forms 1000.
  JoinScheme join_scheme = JoinScheme::bursts;
  // adaptive: most join slots per frame. 32 x L(join reply) = 2.1 s (2.7 s with CRC),
  // which bounds the silence that listen_s must exceed. Assumption: 32 (a 100-robot
  // power-up then admits about 12 robots per frame; 16 formed it in 280-350 s, 32 in
  // 215-270 s).
  // bursts: most join slots after one join query (the same silence bound).
  int join_slots_max = 32;
  // bursts: the join phase may take up to this share of the full frame (K_max above).
  // Cost: a frame up to join_share longer, and the followers' leader-death deadline
  // (missed_syncs x the longest frame) as much; a larger team gets more join slots per
  // frame, in proportion (n > 48 with 2-byte ids and the MAC experiments' CRC). Assumption:
  // 0.2 (1000 robots powered within 1 s formed in 3 341 s with 0.1, too close to an
  // hour; docs/mac.md "Joining at scale" has the measurements).
  double join_share = 0.2;
  // Robot ids in use are 0 .. fleet_size - 1 (0 = every id the layout can carry). An id
  // or a count from the wire beyond it is a garbled or superposed packet and is ignored,
  // so wire data can neither size memory nor stretch a timer. Not an experiment key: the
  // MAC experiments set it to `robots`.
  std::uint32_t fleet_size = 0;
  // Width of ids in messages, bytes: 1 (thesis, up to 255 robots), 2, or 0 = "auto":
  // 1 for up to 255 robots, 2 above (resolved against the team size by
  // resolve_id_bytes before any Mac exists; mac::Team reports the width that ran).
  int id_bytes = 1;
  // Guard time added to every slot, s: absorbs the up-to-one-bit difference between a
  // packet's arrival (EOM stop-bit sample) and its true end, and UART sampling jitter.
  // Assumption: 1 ms (2.4 bit times at 2400 bit/s).
  double guard_s = 1e-3;
  // Power-up listen time, s, before a robot that heard nothing declares itself leader
  // (thesis: "monitors the communication channel for a short time"). Must exceed the
  // longest silence inside a running frame (SlotTiming::longest_silence: empty join slots,
  // a lone leader's idle jitter, min_frame_period_s idle, guard gaps), which experiments
  // check when they are resolved. Assumption: 3.5 s (the longest silence is 3.0 s with
  // the defaults and the MAC experiments' CRC + escaping, 3.2 s with 2-byte ids; the
  // first version's 0.5 s was shorter than its 8 jitter slots alone, 517 ms).
  double listen_s = 3.5;
  // Randomised listen (power-up and re-election): the listen time is extended by
  // U{0..K-1} claim slots of one sync slot each, K = max(claim_slots_min,
  // claim_slots_per_member * members known). Two robots conflict only if they draw the
  // same claim slot. Assumption: 8 and 4.
  // * After a leader's death (ar_tdma) the members of its last poll list claim in the
  // order of that list instead: rank r waits listen_s + r sync slots, so no two of them
  // claim in the same slot; robots not in the list draw from the K slots after it.
  // * At power-up the window K doubles (up to claim_slots_max) each time the listener
  // hears a packet it cannot use (a collision of simultaneous claimants) and its listen
  // starts again: after a mass power-up the claimants thin out instead of jamming.
  int claim_slots_min = 8;
  int claim_slots_per_member = 4;
  // Largest claim window after collisions, sync slots. Assumption: 1024 (76 s).
  int claim_slots_max = 1024;
  // * A listener whose claim falls while a carrier is on the air (Radio::carrier_sensed:
  // the detector output of an ASK receiver) does not claim: ranked claimants wait one
  // sync slot, others listen again with a doubled window. Without it every robot of a
  // mass power-up whose listen ends during the first claimant's sync claims as well.
  // Assumption: true (the thesis's radio exposes its detector output to the UART).
  bool claim_carrier_sense = true;
  // A packet received with no carrier in range (RadioPacket::carrier false: the
  // receiver's noise in silence read as a packet, which at the default PHY happens about
  // once every few seconds of silence) is ignored. Without it such a phantom restarts a
  // listener's listen as if claimants had collided, so the first robot powered, alone on
  // the air, often never claims before the second one does (thesis 7.2: the first robot
  // powered becomes the leader). Assumption: true (as claim_carrier_sense, it uses the
  // ASK detector's output); false = every unusable packet counts as a collision.
  bool ignore_phantoms = true;
  // A leader without members ends each frame with an idle of U{0..lone_jitter_slots-1}
  // sync slots: two lone leaders whose frames coincide (half duplex: neither hears the
  // other) drift apart until one hears the other and the lower id yields. 1 = no jitter.
  // Assumption: 4 (the idle then lasts at most 3 sync slots, 221 ms).
  int lone_jitter_slots = 4;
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
  // A member is removed after this many consecutive missed polls. The thesis removes
  // after 1; with the PHY's 0.1-0.5% packet loss at 30 dB that removed about 10 healthy
  // robots of a 100-robot team every 10 minutes, so the default tolerates one lost reply
  // (a dead follower is then dropped one frame later). Assumption: 2.
  int missed_polls = 2;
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
  // Addressed request fields in every data message (messages.hpp, 0..kMaxRequestFields):
  // the behaviour layer's point-to-point requests (thesis 5.3.1: "turn on your port
  // quadrant", "partner found", "I will dock") ride in the sender's data slot, so their
  // latency is the frame's. 0 (default) keeps the data message as it was; each field costs
  // id_bytes + 2 bytes per data slot. Requests beyond the fields wait for the next slot.
  int request_fields = 0;
  // Outgoing requests a robot queues at most; a request beyond this is dropped (and
  // counted in MacStats::requests_dropped): a full queue means the caller outpaces the
  // frame and older requests would be stale anyway.
  int request_queue = 16;
};

// Robots that 1-byte ids can number (ids 0..254; 0xFF means "none").
inline constexpr std::int64_t kMaxRobotsOneByteIds = 255;
// id_bytes as it runs for a team of `robots`: "auto" (0) becomes 1 up to 255 robots, 2
// above; 1 and 2 stay as set.
inline int resolve_id_bytes(int id_bytes, std::int64_t robots) {
  if (id_bytes != 0) return id_bytes;
  return robots > kMaxRobotsOneByteIds ? 2 : 1;
}

// The message layout these parameters give (id_bytes resolved: 1 or 2).
inline Layout layout_of(const MacParams& p) {
  Layout l;
  l.id_bytes = p.id_bytes == 0 ? 1 : p.id_bytes;
  l.join_bursts = p.schedule == Schedule::ar_tdma && p.join_scheme == JoinScheme::bursts;
  l.assignments = p.schedule == Schedule::sync_assigned;
  l.levels = p.board_levels;
  l.progress = p.board_progress;
  l.requests = p.request_fields;
  return l;
}

}  // namespace gremlins::mac
