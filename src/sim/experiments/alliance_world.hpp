#pragma once
// The experiment keys of the medium an ALLIANCE experiment runs over (`medium`, `ideal`,
// `phy`, `mac`, `snr_db`, `layout`; the medium itself is mission/medium.hpp), the checks
// against the team, and the medium's metrics.

#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "behavior/ideal_medium.hpp"
#include "mac/params.hpp"
#include "mac/team.hpp"
#include "mission/medium.hpp"
#include "phy/params.hpp"
#include "sim/experiments/mac_params.hpp"
#include "sim/experiments/phy_params.hpp"
#include "sim/schema.hpp"

namespace gremlins::sim {

// The medium's parameters and the medium itself live in the mission layer
// (mission/medium.hpp); the ALLIANCE kinds name them as before.
using AllianceMedium = mission::MediumConfig;
using AllianceWorld = mission::Medium;

Schema<behavior::IdealMediumParams> ideal_medium_schema();

// Adds the medium's keys (medium, ideal, phy, mac, snr_db, layout) at the top level of an
// experiment whose Cfg derives from AllianceMedium.
template <class Cfg>
void add_medium_params(Schema<Cfg>& s) {
  static_assert(std::is_base_of_v<AllianceMedium, Cfg>);
  const AllianceMedium d;
  s.choice("medium", static_cast<mission::MediumKind Cfg::*>(&AllianceMedium::medium), d.medium,
           {{"ideal", mission::MediumKind::ideal}, {"mac", mission::MediumKind::mac}},
           "ideal: broadcast every rho_s with fixed latency and loss; mac: AR-TDMA over the "
           "bit-level PHY (boards once per frame)");
  s.group("ideal", static_cast<behavior::IdealMediumParams Cfg::*>(&AllianceMedium::ideal),
          ideal_medium_schema(), "ideal medium parameters");
  s.group("phy", static_cast<phy::PhyParams Cfg::*>(&AllianceMedium::phy),
          phy_schema(mac::mac_phy_defaults()), "PHY parameters (medium mac)");
  s.group("mac", static_cast<mac::MacParams Cfg::*>(&AllianceMedium::mac), mac_schema(),
          "MAC parameters (medium mac)");
  s.number("snr_db", static_cast<double Cfg::*>(&AllianceMedium::snr_db), d.snr_db,
           Bounds::between(-20, 300), "dB", "medium mac: SNR of the longest link");
  s.choice("layout", static_cast<std::string Cfg::*>(&AllianceMedium::layout), d.layout,
           {"ring", "equal_snr"},
           "medium mac: robots on a circle (snr_db on the longest link) or every link at "
           "snr_db");
}

// Checks the medium against the team (mac): team size against the id width, the MAC's
// timing assumptions (check_team), and duration_s within the PHY's picosecond clock.
void check_medium(const AllianceMedium& m, std::size_t robots, double duration_s,
                  const ConfigSource& src);

// Medium-specific metrics: "medium", on the ideal medium its board changes, over the MAC
// its frames, boards received and frame period.
void add_medium_metrics(const mission::MediumStats& st, Json& m);

}  // namespace gremlins::sim
