#pragma once
// The medium an ALLIANCE experiment runs over, chosen by the experiment key `medium`:
//   "ideal"  behavior::IdealMedium: boards every rho_s, `ideal.latency_s` later, each lost
//            with probability `ideal.loss` (fast; for tests and sweeps);
//   "mac"    AR-TDMA over the bit-level PHY (mac::Team): robot 0 leads every other robot
//            from t = 0 (warm start: the election is not part of these experiments), each
//            robot posts its board through its MAC, which sends it in its data slot once
//            per frame, so rho is ignored and the measured frame period is reported.
//            The boards carry the ALLIANCE progression fields (mac.board_progress is
//            forced on); `mac.board_levels` decides whether the levels go too.
// Either way one des::Simulator runs everything; robot r's Comms is comms(r).
// Random streams: "alliance/medium/loss" (ideal loss), "alliance/broadcast-phase"
// (ideal), the MAC team's own streams.

#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "behavior/comms.hpp"
#include "behavior/ideal_medium.hpp"
#include "behavior/task_table.hpp"
#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "mac/params.hpp"
#include "mac/team.hpp"
#include "phy/params.hpp"
#include "sim/experiments/mac_params.hpp"
#include "sim/experiments/phy_params.hpp"
#include "sim/schema.hpp"

namespace gremlins::sim {

struct AllianceMedium {
  std::string medium = "ideal";
  behavior::IdealMediumParams ideal;
  phy::PhyParams phy = mac::mac_phy_defaults();  // as every MAC experiment: CRC and escaping
  mac::MacParams mac;
  double snr_db = 30;
  std::string layout = "equal_snr";
};

Schema<behavior::IdealMediumParams> ideal_medium_schema();

// Adds the medium's keys (medium, ideal, phy, mac, snr_db, layout) at the top level of an
// experiment whose Cfg derives from AllianceMedium.
template <class Cfg>
void add_medium_params(Schema<Cfg>& s) {
  static_assert(std::is_base_of_v<AllianceMedium, Cfg>);
  const AllianceMedium d;
  s.choice("medium", static_cast<std::string Cfg::*>(&AllianceMedium::medium), d.medium,
           {"ideal", "mac"},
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

class AllianceWorld {
 public:
  // warm_start false (medium mac): every radio stays off until power_on(r), and the team
  // elects its leader itself (the mission's power-up sequence).
  AllianceWorld(const AllianceMedium& m, const behavior::TaskTable& table, int robots, double rho_s,
                double retention_s, const des::RandomStreams& streams, bool warm_start = true);
  ~AllianceWorld();
  AllianceWorld(const AllianceWorld&) = delete;
  AllianceWorld& operator=(const AllianceWorld&) = delete;

  des::Simulator& sim();
  behavior::Comms& comms(int robot);
  // Robot dies: silent on the medium from now on.
  void kill(int robot);
  // Medium mac: powers robot's radio up (cold start); no-op on the ideal medium.
  void power_on(int robot);
  // The MAC team and its recorder (medium mac), null on the ideal medium.
  mac::Team* team() { return team_.get(); }
  mac::TeamRecorder* recorder() { return rec_.get(); }
  // rho (ideal) or the mean frame period measured so far (mac; 0 before two frames).
  double broadcast_period_s() const;
  // Medium-specific metrics: "medium", and for the MAC its frames, boards received and
  // frame period.
  void add_metrics(Json& m) const;

 private:
  class MacComms;
  std::string kind_;
  double rho_s_;
  std::unique_ptr<des::Simulator> own_sim_;
  std::unique_ptr<behavior::IdealMedium> ideal_;
  std::vector<behavior::Comms*> endpoints_;
  std::unique_ptr<mac::TeamRecorder> rec_;
  std::unique_ptr<mac::Team> team_;
  std::vector<std::unique_ptr<MacComms>> mac_comms_;
};

}  // namespace gremlins::sim
