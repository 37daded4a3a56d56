#pragma once
// The medium an ALLIANCE team runs over (the experiment key `medium`):
//   ideal  behavior::IdealMedium: boards every rho_s, `ideal.latency_s` later, each lost
//          with probability `ideal.loss` (fast; for tests and sweeps);
//   mac    AR-TDMA over the bit-level PHY (mac::Team): with warm_start robot 0 leads every
//          other robot from t = 0 (the election is not part of the experiment), else every
//          radio stays off until power_on and the team elects its leader itself. Each robot
//          posts its board through its MAC, which sends it in its data slot once per
//          frame, so rho is ignored and the measured frame period is reported. The boards
//          carry the ALLIANCE progression fields (mac.board_progress is forced on);
//          `mac.board_levels` decides whether the levels go too.
// Either way one des::Simulator runs everything; robot r's Comms is comms(r)
// (mac_comms.hpp over the MAC).
// Random streams: "alliance/medium/loss" (ideal loss), "alliance/broadcast-phase"
// (ideal), the MAC team's own streams.
// The schema of MediumConfig, with its defaults' reasons, and the checks against the team
// are in sim/experiments/alliance_world.hpp.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "behavior/comms.hpp"
#include "behavior/ideal_medium.hpp"
#include "behavior/task_table.hpp"
#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "mac/params.hpp"
#include "mac/team.hpp"
#include "phy/params.hpp"

namespace gremlins::mission {

enum class MediumKind { ideal, mac };
const char* medium_name(MediumKind k);

struct MediumConfig {
  MediumKind medium = MediumKind::ideal;
  behavior::IdealMediumParams ideal;
  phy::PhyParams phy = mac::mac_phy_defaults();  // as every MAC experiment: CRC and escaping
  mac::MacParams mac;
  double snr_db = 30;
  std::string layout = "equal_snr";
};

// What the medium counted over a run.
struct MediumStats {
  MediumKind medium = MediumKind::ideal;
  std::uint64_t board_changes = 0;  // ideal: boards posted that differed from the last
  std::uint64_t frames = 0;         // mac: frames started
  std::uint64_t boards_received = 0;
  // mac: the frame period over the run, mac::TeamRecorder::mean_frame_period_s (the mean
  // over consecutive frames of one leadership; none before the first period).
  std::optional<double> frame_period_s;
};

class MacComms;

// The classes a sign-board can inhibit (mac::SignBoard::inhibited_classes is 8 bits).
constexpr int kMaxBoardClasses = 8;

class Medium {
 public:
  // warm_start false (medium mac): every radio stays off until power_on(r), and the team
  // elects its leader itself (the mission's power-up sequence). Medium mac: throws
  // std::invalid_argument if the table has more than kMaxBoardClasses classes (a class
  // without a bit on the board would inhibit nobody).
  Medium(const MediumConfig& m, const behavior::TaskTable& table, int robots, double rho_s,
         double retention_s, const des::RandomStreams& streams, bool warm_start = true);
  ~Medium();
  Medium(const Medium&) = delete;
  Medium& operator=(const Medium&) = delete;

  des::Simulator& sim();
  behavior::Comms& comms(int robot);
  // Robot dies: silent on the medium from now on.
  void kill(int robot);
  // Medium mac: powers robot's radio up (cold start); no-op on the ideal medium.
  void power_on(int robot);
  // The MAC team and its recorder (medium mac), null on the ideal medium.
  mac::Team* team() { return team_.get(); }
  mac::TeamRecorder* recorder() { return rec_.get(); }
  // rho (ideal) or the frame period measured so far (mac:
  // mac::TeamRecorder::mean_frame_period_s, 0 before the first period). The mission's
  // request latency and the period_s of its trace's mac_frame records are this.
  double broadcast_period_s() const;
  MediumStats stats() const;

 private:
  MediumKind kind_;
  double rho_s_;
  std::unique_ptr<des::Simulator> own_sim_;
  std::unique_ptr<behavior::IdealMedium> ideal_;
  std::vector<behavior::Comms*> endpoints_;
  std::unique_ptr<mac::TeamRecorder> rec_;
  std::unique_ptr<mac::Team> team_;
  std::vector<std::unique_ptr<MacComms>> mac_comms_;
};

}  // namespace gremlins::mission
