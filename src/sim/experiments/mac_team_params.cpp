#include "sim/experiments/mac_team_params.hpp"

#include <string>

#include "mac/phy_radio.hpp"
#include "mac/slot_timing.hpp"
#include "sim/config_error.hpp"

namespace gremlins::sim {

void check_team(std::int64_t robots, const phy::PhyParams& phy, const mac::MacParams& mac,
                const ConfigSource& src, const std::string& base) {
  mac::MacParams run = mac;  // as it runs: "auto" ids resolved for this team size
  run.id_bytes = mac::resolve_id_bytes(mac.id_bytes, robots);
  const mac::Layout l = mac::layout_of(run);
  if (robots > static_cast<std::int64_t>(l.max_id()) + 1) {
    const Json v = robots;
    std::string what = "at most " + std::to_string(l.max_id() + 1);
    what += " robots with mac.id_bytes = " + std::to_string(run.id_bytes);
    what += " (set mac.id_bytes = 2 or \"auto\" for more)";
    src.fail(join_path(base, "robots"), what, &v);
  }
  const auto t = mac::SlotTiming::from(
      [&phy](std::size_t n) { return mac::PhyRadio::airtime_for(phy, 0x80, n); },
      des::Time::from_seconds(phy.radio.turnaround_s), run);
  const des::Time silence = t.longest_silence();
  if (des::Time::from_seconds(mac.listen_s) <= silence) {
    const Json v = mac.listen_s;
    src.fail(join_path(base, "mac.listen_s"),
             "more than the longest silence of a running team, " +
                 format_number(silence.to_seconds()) +
                 " s (empty join slots + idle jitter + min_frame_period_s idle + gaps; "
                 "docs/mac.md)",
             &v);
  }
}

std::string join_scheme_used(const mac::MacParams& mac) {
  if (mac.schedule == mac::Schedule::sync_assigned) return "sync_assigned";
  switch (mac.join_scheme) {
    case mac::JoinScheme::bursts:
      return "bursts";
    case mac::JoinScheme::adaptive:
      return "adaptive";
    case mac::JoinScheme::thesis:
      return "thesis";
  }
  return "?";
}

std::vector<std::string> mac_overridden(const Json& params) {
  std::vector<std::string> out;
  const Json* m = params.contains("mac") && params["mac"].is_object() ? &params["mac"] : nullptr;
  if (m == nullptr || !m->contains("join_scheme")) return out;
  const Json& sched = m->contains("schedule") ? (*m)["schedule"] : Json("ar_tdma");
  if (sched.is_string() && sched.get<std::string>() == "sync_assigned")
    out.push_back(
        "mac.join_scheme: does not apply under mac.schedule \"sync_assigned\", which has its "
        "own joining (one join slot per frame, binary exponential backoff); the metric "
        "join_scheme_used says \"sync_assigned\"");
  return out;
}

}  // namespace gremlins::sim
