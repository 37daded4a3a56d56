#include "sim/experiments/alliance_world.hpp"

#include <algorithm>
#include <random>

#include "sim/experiments/mac_team_params.hpp"

namespace gremlins::sim {

Schema<behavior::IdealMediumParams> ideal_medium_schema() {
  using P = behavior::IdealMediumParams;
  const P d;
  Schema<P> s;
  s.shared();
  s.number("latency_s", &P::latency_s, d.latency_s, Bounds::between(0, 3600), "s",
           "from a broadcast to its reception (assumption: 10 ms, one short radio packet)");
  s.number("loss", &P::loss, d.loss, Bounds{0, 1, false, true}, "1",
           "probability that one receiver misses one broadcast (independent)");
  return s;
}

void check_medium(const AllianceMedium& m, std::size_t robots, double duration_s,
                  const ConfigSource& src) {
  if (m.medium != mission::MediumKind::mac) return;
  if (duration_s >= phy::kMaxSimulatedS) {
    const Json got = duration_s;
    src.fail("duration_s",
             "less than " + format_number(phy::kMaxSimulatedS) +
                 " s with medium \"mac\" (the PHY's picosecond clock covers 106 days)",
             &got);
  }
  mac::MacParams run = m.mac;  // as it runs: "auto" ids resolved for this team size
  run.id_bytes = mac::resolve_id_bytes(m.mac.id_bytes, static_cast<std::int64_t>(robots));
  const mac::Layout l = mac::layout_of(run);
  if (robots > static_cast<std::size_t>(l.max_id()) + 1) {
    const Json got = robots;
    src.fail("mac.id_bytes",
             "an id width that numbers " + std::to_string(robots) + " robots (1 byte: at most " +
                 std::to_string(static_cast<int>(l.max_id()) + 1) + "; set mac.id_bytes = 2)",
             &got);
  }
  check_team(static_cast<std::int64_t>(robots), m.phy, m.mac, src, "");
}

void add_medium_metrics(const mission::MediumStats& st, Json& m) {
  m["medium"] = mission::medium_name(st.medium);
  if (st.medium == mission::MediumKind::ideal) {
    m["board_changes"] = st.board_changes;
    return;
  }
  m["frames"] = st.frames;
  m["boards_received"] = st.boards_received;
  m["frame_period_s"] = st.frame_period_s ? Json(*st.frame_period_s) : Json(nullptr);
}

}  // namespace gremlins::sim
