#include "sim/experiments/mac_params.hpp"

#include <string>

#include "mac/messages.hpp"

namespace gremlins::sim {

Schema<mac::MacParams> mac_schema() {
  using P = mac::MacParams;
  const P d;
  Schema<P> s;
  s.shared();
  s.custom(
      "schedule", &P::schedule, d.schedule, "string", "", "\"ar_tdma\" or \"sync_assigned\"",
      [](const Json& v, const ConfigSource& src, const std::string& path) {
        if (v.is_string() && v.get<std::string>() == "ar_tdma") return mac::Schedule::ar_tdma;
        if (v.is_string() && v.get<std::string>() == "sync_assigned")
          return mac::Schedule::sync_assigned;
        src.fail(path, "\"ar_tdma\" or \"sync_assigned\"", &v);
      },
      [](mac::Schedule x) {
        return Json(x == mac::Schedule::ar_tdma ? "ar_tdma" : "sync_assigned");
      },
      "frame schedule: thesis AR-TDMA (polls) or slots assigned in the sync message");
  s.custom(
      "join_scheme", &P::join_scheme, d.join_scheme, "string", "",
      "\"bursts\", \"adaptive\" or \"thesis\"",
      [](const Json& v, const ConfigSource& src, const std::string& path) {
        const std::string x = v.is_string() ? v.get<std::string>() : "";
        if (x == "bursts") return mac::JoinScheme::bursts;
        if (x == "adaptive") return mac::JoinScheme::adaptive;
        if (x == "thesis") return mac::JoinScheme::thesis;
        src.fail(path, "\"bursts\", \"adaptive\" or \"thesis\"", &v);
      },
      [](mac::JoinScheme x) {
        return Json(x == mac::JoinScheme::bursts     ? "bursts"
                    : x == mac::JoinScheme::adaptive ? "adaptive"
                                                     : "thesis");
      },
      "ar_tdma joining: join bursts sized for joins per second of frame, up to join_share of "
      "the frame (bursts), k join slots per frame sized from the last frame's collisions "
      "(adaptive), or one join slot with binary exponential backoff (thesis)");
  s.integer("join_slots_max", &P::join_slots_max, d.join_slots_max, 1, 255, "1",
            "adaptive: most join slots per frame; bursts: most join slots after one join "
            "query (both bound the silence listen_s must exceed)");
  s.number("join_share", &P::join_share, d.join_share, Bounds::between(0, 10), "1",
           "bursts: the join phase may take up to this share of the full frame (at least "
           "join_slots_max slots)");
  s.custom(
      "id_bytes", &P::id_bytes, d.id_bytes, "integer or string", "", "1, 2 or \"auto\"",
      [](const Json& v, const ConfigSource& src, const std::string& path) {
        if (v.is_string() && v.get<std::string>() == "auto") return 0;
        if (v.is_number() && (v.get<double>() == 1 || v.get<double>() == 2))
          return static_cast<int>(v.get<double>());
        src.fail(path, "1, 2 or \"auto\"", &v);
      },
      [](int x) { return x == 0 ? Json("auto") : Json(x); },
      "bytes per robot id in messages (1: up to 255 robots, 2: up to 65535, \"auto\": 1 up "
      "to 255 robots, 2 above; the metric id_bytes reports the width that ran)");
  s.number("guard_s", &P::guard_s, d.guard_s, Bounds::between(0, 1), "s",
           "guard time added to every slot (arrival-vs-end and UART jitter)");
  s.number("listen_s", &P::listen_s, d.listen_s, Bounds::between(0, 3600), "s",
           "power-up / re-election listen time before claiming leadership");
  s.integer("claim_slots_min", &P::claim_slots_min, d.claim_slots_min, 1, 1'000'000, "1",
            "randomised listen: at least this many claim slots (one sync slot each)");
  s.integer("claim_slots_per_member", &P::claim_slots_per_member, d.claim_slots_per_member, 0,
            1'000'000, "1", "randomised listen: claim slots per member of the lost team");
  s.boolean("claim_carrier_sense", &P::claim_carrier_sense, d.claim_carrier_sense,
            "a claim that falls while a carrier is on the air is put off (carrier detect)");
  s.boolean("ignore_phantoms", &P::ignore_phantoms, d.ignore_phantoms,
            "a packet decoded with no carrier in range (receiver noise) is ignored");
  s.integer("claim_slots_max", &P::claim_slots_max, d.claim_slots_max, 1, 1'000'000, "1",
            "power-up listen: the claim window doubles per unusable packet heard, up to this");
  s.integer("lone_jitter_slots", &P::lone_jitter_slots, d.lone_jitter_slots, 1, 1'000'000, "1",
            "a leader without members idles U{0..k-1} sync slots after each frame");
  s.integer("new_leader_jitter_frames", &P::new_leader_jitter_frames, d.new_leader_jitter_frames, 0,
            1'000'000, "1",
            "an elected leader jitters its first k frames like a lone one (breaks lockstep)");
  s.integer("lone_relinquish_frames", &P::lone_relinquish_frames, d.lone_relinquish_frames, 0,
            1'000'000, "1",
            "a leader alone this many frames listens again, claim window doubled (0: never)");
  s.integer("missed_polls", &P::missed_polls, d.missed_polls, 1, 1'000'000, "1",
            "consecutive missed polls (sync_assigned: silent slots) before removal (thesis: 1)");
  s.integer("missed_syncs", &P::missed_syncs, d.missed_syncs, 1, 1'000'000, "1",
            "leader lost after this many longest-frame times without a sync");
  s.integer("join_backoff_initial", &P::join_backoff_initial, d.join_backoff_initial, 1, 1'000'000,
            "1", "join backoff window after the first failed join, join slots");
  s.integer("join_backoff_max", &P::join_backoff_max, d.join_backoff_max, 1, 1'000'000, "1",
            "largest join backoff window (binary exponential), join slots");
  s.integer("board_refresh_frames", &P::board_refresh_frames, d.board_refresh_frames, 1, 1'000'000,
            "1", "an unchanged sign-board is resent every k frames (1: every frame)");
  s.number("min_frame_period_s", &P::min_frame_period_s, d.min_frame_period_s,
           Bounds::between(0, 3600), "s", "frames start no more often than this (0: back to back)");
  s.boolean("adopt_team", &P::adopt_team, d.adopt_team,
            "a new leader polls the members it heard polled by the dead one (ar_tdma)");
  s.boolean("board_levels", &P::board_levels, d.board_levels,
            "data messages carry the 8-bit impatience / acquiescence levels (telemetry)");
  s.boolean("board_progress", &P::board_progress, d.board_progress,
            "data messages carry the ALLIANCE completed-set mask and task instance (always "
            "on when ALLIANCE runs over the MAC)");
  s.integer("request_fields", &P::request_fields, d.request_fields, 0, mac::kMaxRequestFields, "1",
            "addressed request fields per data message (0: none; the mission needs at least 1)");
  s.integer("request_queue", &P::request_queue, d.request_queue, 1, 1'000'000, "1",
            "outgoing addressed requests a robot queues at most (more are dropped)");
  s.check([](const P& p, const ConfigSource& src, const std::string& base) {
    // Both windows grow from the first value up to the second (params.hpp).
    if (p.claim_slots_max < p.claim_slots_min) {
      const Json v = p.claim_slots_max;
      src.fail(join_path(base, "claim_slots_max"),
               "at least claim_slots_min (" + std::to_string(p.claim_slots_min) + ")", &v);
    }
    if (p.join_backoff_max < p.join_backoff_initial) {
      const Json v = p.join_backoff_max;
      src.fail(join_path(base, "join_backoff_max"),
               "at least join_backoff_initial (" + std::to_string(p.join_backoff_initial) + ")",
               &v);
    }
  });
  return s;
}

}  // namespace gremlins::sim
