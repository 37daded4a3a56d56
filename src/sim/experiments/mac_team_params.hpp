#pragma once
// The experiment-file parameters of a MAC team (mac/team.hpp) that every MAC experiment
// shares (election, failure-detection, frame), and the checks that a team can run as
// configured.

#include <cstdint>
#include <string>
#include <vector>

#include "mac/params.hpp"
#include "mac/team.hpp"
#include "mac/team_series.hpp"
#include "phy/params.hpp"
#include "sim/experiments/mac_params.hpp"
#include "sim/experiments/phy_params.hpp"
#include "sim/schema.hpp"

namespace gremlins::sim {

// Throws ConfigError (through src) if the team cannot run as configured: more robots
// than the id width carries, or listen_s not longer than the longest silence of a
// running team (mac::SlotTiming::longest_silence), on which the election relies.
void check_team(std::int64_t robots, const phy::PhyParams& phy, const mac::MacParams& mac,
                const ConfigSource& src, const std::string& base);

// The join scheme that runs: mac.join_scheme under ar_tdma; "sync_assigned" under
// sync_assigned, which has its own (one join slot per frame, thesis backoff) whatever
// mac.join_scheme says. Reported as the metric join_scheme_used.
std::string join_scheme_used(const mac::MacParams& mac);

// `gremlins validate` warnings for keys a MAC experiment's params set that do not run as
// set: mac.join_scheme under mac.schedule sync_assigned.
std::vector<std::string> mac_overridden(const Json& params);

// Parameters every MAC experiment shares; Cfg must have these members.
template <class Cfg>
void add_team_params(Schema<Cfg>& s, std::int64_t robots, double duration_s) {
  s.group("phy", &Cfg::phy, phy_schema(mac::mac_phy_defaults()), "PHY parameters");
  s.group("mac", &Cfg::mac, mac_schema(), "MAC parameters");
  s.integer("robots", &Cfg::robots, robots, std::int64_t{1}, std::int64_t{65535}, "1",
            "team size N (more than 255 needs mac.id_bytes = 2 or \"auto\")");
  s.number("snr_db", &Cfg::snr_db, 30.0, Bounds::between(-20, 300), "dB",
           "SNR of the longest link (robots on a circle of that diameter)");
  s.number("duration_s", &Cfg::duration_s, duration_s, Bounds{0, phy::kMaxSimulatedS, true, false},
           "s",
           "simulated time (the longest a run may take; the PHY's picosecond clock covers 106 "
           "days)");
  s.choice("layout", &Cfg::layout, "ring", {"ring", "equal_snr"},
           "ring: robots on a circle, snr_db on the longest link; equal_snr: every link at "
           "snr_db (robots within the reference distance, reference loss set to match)");
  s.integer("series_max_points", &Cfg::series_max_points,
            static_cast<std::int64_t>(mac::kSeriesMaxPoints), std::int64_t{2},
            std::int64_t{1'000'000}, "1",
            "most points per series in the result's \"series\" (first, last and every change "
            "of leader kept; docs/trace.md, \"Series in results\")");
  s.check([](const Cfg& c, const ConfigSource& src, const std::string& base) {
    check_team(c.robots, c.phy, c.mac, src, base);
  });
}

}  // namespace gremlins::sim
