#pragma once
// A robot team for the MAC experiments (election, failure-detection, frame) and the MAC's
// whole-stack tests: one phy::Channel, one PhyRadio + mac::Mac per robot, robots evenly on
// a circle whose diameter gives `snr_db` on the longest link (shorter links are better),
// or (layout "equal_snr") every link at exactly `snr_db`: the robots stand within the
// PHY's reference distance d0 (where path loss is flat) and the reference loss is set to
// tx_power - noise_floor - snr_db. equal_snr is an idealisation; both layouts run at
// about the same speed (the channel shares its error tables among receivers).
// Every Mac gets fleet_size = robots (ids from the wire beyond the team are ignored).
// Random streams: the channel's own, and "mac/robot/<i>" per robot.
//
// TeamRecorder is the ground-truth observer every MAC experiment shares.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "mac/mac.hpp"
#include "mac/phy_radio.hpp"
#include "phy/channel.hpp"
#include "sim/experiments/mac_params.hpp"
#include "sim/experiments/phy_params.hpp"

namespace gremlins::sim {

// PHY defaults wherever the MAC runs: as phy/params.hpp, but with the CRC (and the
// escaping that keeps CRC bytes from reading as markers) on. Without the CRC
// two packets superposed on the air (on-off keying ORs them) can decode as a valid
// packet that nobody sent, e.g. a sync from leader A|B when A and B claim together.
phy::PhyParams mac_phy_defaults();

// Throws ConfigError (through src) if the team cannot run as configured: more robots
// than the id width carries, or listen_s not longer than the longest silence of a
// running team (mac::SlotTiming::longest_silence), on which the election relies.
void check_team(std::int64_t robots, const phy::PhyParams& phy, const mac::MacParams& mac,
                const ConfigSource& src, const std::string& base);

// Parameters every MAC experiment shares; Cfg must have these members.
template <class Cfg>
void add_team_params(Schema<Cfg>& s, std::int64_t robots, double duration_s) {
  s.group("phy", &Cfg::phy, phy_schema(mac_phy_defaults()), "PHY parameters");
  s.group("mac", &Cfg::mac, mac_schema(), "MAC parameters");
  s.integer("robots", &Cfg::robots, robots, std::int64_t{1}, std::int64_t{65535}, "1",
            "team size N (more than 255 needs mac.id_bytes = 2)");
  s.number("snr_db", &Cfg::snr_db, 30.0, Bounds::between(-20, 300), "dB",
           "SNR of the longest link (robots on a circle of that diameter)");
  s.number("duration_s", &Cfg::duration_s, duration_s, Bounds{0, phy::kMaxSimulatedS, true, false},
           "s",
           "simulated time (the longest a run may take; the PHY's picosecond clock covers 106 "
           "days)");
  s.choice("layout", &Cfg::layout, "ring", {"ring", "equal_snr"},
           "ring: robots on a circle, snr_db on the longest link; equal_snr: every link at "
           "snr_db (robots within the reference distance, reference loss set to match)");
  s.check([](const Cfg& c, const ConfigSource& src, const std::string& base) {
    check_team(c.robots, c.phy, c.mac, src, base);
  });
}

class Team {
 public:
  Team(const phy::PhyParams& phy, const mac::MacParams& mac, int robots, double snr_db,
       const des::RandomStreams& streams, mac::MacObserver* observer,
       const std::string& layout = "ring");

  des::Simulator& sim() { return sim_; }
  int size() const { return static_cast<int>(macs_.size()); }
  mac::Mac& mac(int i) { return *macs_[static_cast<std::size_t>(i)]; }
  const mac::Mac& mac(int i) const { return *macs_[static_cast<std::size_t>(i)]; }
  mac::PhyRadio& radio(int i) { return *radios_[static_cast<std::size_t>(i)]; }
  const mac::SlotTiming& timing() const { return timing_; }
  double diameter_m() const { return diameter_m_; }

  // Robot `leader` leads all others from t = now (see Mac::start_as_leader).
  void warm_start(int leader);
  // Exactly one leader; every other powered robot follows it and is in its member list.
  bool formed() const;
  int leader() const;  // the lowest-id leader, or -1
  int powered() const;
  // Sum over radios of the on-air time of their packets.
  des::Time airtime_sent() const;

 private:
  des::Simulator sim_;
  phy::PhyParams phy_;
  phy::Channel channel_;
  mac::SlotTiming timing_;
  double diameter_m_ = 0;
  std::vector<std::unique_ptr<mac::PhyRadio>> radios_;
  std::vector<std::unique_ptr<mac::Mac>> macs_;
};

class TeamRecorder : public mac::MacObserver {
 public:
  struct Event {
    mac::RobotId a, b;
    des::Time t;
  };
  std::uint64_t leaders_elected = 0, yields = 0, join_failures = 0, boards = 0;
  std::vector<des::Time> join_times;
  std::vector<Event> removals, additions, losses;
  // Frame starts: leader, time, members.
  struct Frame {
    mac::RobotId leader;
    des::Time t;
    std::size_t members;
  };
  std::vector<Frame> frames;
  std::function<void(const Frame&)> on_frame;

  void became_leader(mac::RobotId, des::Time) override { ++leaders_elected; }
  void yielded(mac::RobotId, mac::RobotId, des::Time) override { ++yields; }
  void frame_started(mac::RobotId l, des::Time t, std::size_t m) override {
    frames.push_back({l, t, m});
    if (on_frame) on_frame(frames.back());
  }
  void member_added(mac::RobotId l, mac::RobotId r, des::Time t) override {
    additions.push_back({l, r, t});
  }
  void member_removed(mac::RobotId l, mac::RobotId r, des::Time t) override {
    removals.push_back({l, r, t});
  }
  void join_sent(mac::RobotId, des::Time t) override { join_times.push_back(t); }
  void join_failed(mac::RobotId, des::Time) override { ++join_failures; }
  void leader_lost(mac::RobotId r, des::Time t) override { losses.push_back({r, 0, t}); }
  void board_received(mac::RobotId, mac::RobotId, des::Time) override { ++boards; }

  // Join slots answered by two or more robots (join replies less than `window` apart).
  std::uint64_t join_collisions(des::Time window) const;
  // Intervals between consecutive frames of the same leader whose first frame had
  // exactly `members` members (any count if members < 0).
  std::vector<double> frame_periods_s(std::int64_t members) const;
};

}  // namespace gremlins::sim
