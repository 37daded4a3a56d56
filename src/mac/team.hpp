#pragma once
// A robot team for the MAC experiments (election, failure-detection, frame) and the MAC's
// whole-stack tests: one phy::Channel, one PhyRadio + Mac per robot, robots evenly on
// a circle whose diameter gives `snr_db` on the longest link (shorter links are better),
// or (layout "equal_snr") every link at exactly `snr_db`: the robots stand within the
// PHY's reference distance d0 (where path loss is flat) and the reference loss is set to
// tx_power - noise_floor - snr_db. equal_snr is an idealisation; both layouts run at
// about the same speed (the channel shares its error tables among receivers).
// Every Mac gets fleet_size = robots (ids from the wire beyond the team are ignored).
// Random streams: the channel's own, and "mac/robot/<i>" per robot.
//
// TeamRecorder is the ground-truth observer every MAC experiment shares. The experiment-file
// parameters of a team (and their checks) are in sim/experiments/mac_team_params.hpp.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "mac/mac.hpp"
#include "mac/phy_radio.hpp"
#include "phy/channel.hpp"
#include "phy/params.hpp"

namespace gremlins::mac {

// PHY defaults wherever the MAC runs: as phy/params.hpp, but with the CRC (and the
// escaping that keeps CRC bytes from reading as markers) on. Without the CRC
// two packets superposed on the air (on-off keying ORs them) can decode as a valid
// packet that nobody sent, e.g. a sync from leader A|B when A and B claim together.
phy::PhyParams mac_phy_defaults();

class Team {
 public:
  Team(const phy::PhyParams& phy, const MacParams& mac, int robots, double snr_db,
       const des::RandomStreams& streams, MacObserver* observer,
       const std::string& layout = "ring");

  des::Simulator& sim() { return sim_; }
  int size() const { return static_cast<int>(macs_.size()); }
  Mac& mac(int i) { return *macs_[static_cast<std::size_t>(i)]; }
  const Mac& mac(int i) const { return *macs_[static_cast<std::size_t>(i)]; }
  PhyRadio& radio(int i) { return *radios_[static_cast<std::size_t>(i)]; }
  const SlotTiming& timing() const { return timing_; }
  // The MAC parameters every robot runs: as given, with fleet_size = robots and id_bytes
  // resolved ("auto" -> 1 or 2, resolve_id_bytes).
  const MacParams& params() const { return params_; }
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
  SlotTiming timing_;
  MacParams params_;
  double diameter_m_ = 0;
  std::vector<std::unique_ptr<PhyRadio>> radios_;
  std::vector<std::unique_ptr<Mac>> macs_;
};

// Subclasses that override became_leader, yielded or frame_started call the base: the
// frame periods follow them.
class TeamRecorder : public MacObserver {
 public:
  struct Event {
    RobotId a, b;
    des::Time t;
  };
  std::uint64_t leaders_elected = 0, yields = 0, join_failures = 0, boards = 0;
  std::vector<des::Time> join_times;
  std::vector<Event> removals, additions, losses;
  // Frame starts: leader, time, members.
  struct Frame {
    RobotId leader;
    des::Time t;
    std::size_t members;
  };
  std::vector<Frame> frames;
  std::function<void(const Frame&)> on_frame;

  // Observers that see every event after the recorder has recorded it (a frame's period
  // is recorded when `forward` sees the frame; on_frame runs last).
  std::vector<MacObserver*> forward;

  void became_leader(RobotId r, des::Time) override;
  void yielded(RobotId r, RobotId, des::Time) override;
  void frame_started(RobotId l, des::Time t, std::size_t m) override;
  void member_added(RobotId l, RobotId r, des::Time t) override;
  void member_removed(RobotId l, RobotId r, des::Time t) override;
  void member_left(RobotId l, RobotId r, des::Time t) override;
  void join_sent(RobotId r, des::Time t) override;
  void join_failed(RobotId r, des::Time t) override;
  void joined(RobotId r, RobotId l, des::Time t) override;
  void leader_lost(RobotId r, des::Time t) override;
  void board_received(RobotId r, RobotId from, des::Time t) override;
  void powered(RobotId r, bool on, des::Time t) override;
  void stopped_leading(RobotId r, des::Time t) override;

  // Join slots answered by two or more robots (join replies less than `window` apart).
  std::uint64_t join_collisions(des::Time window) const;

  // The frame period, the one definition every user of the MAC shares (the MAC
  // experiments' frame_period_s; over mission::Medium the broadcast period that scales
  // the mission's ALLIANCE times, its trace's mac_frame period_s and its frame_period_s
  // metric): the interval between two consecutive frames of one leadership. A leadership
  // begins when its robot becomes leader (became_leader; a warm-started leader's at its
  // first frame: Mac::start_as_leader, which only warm starts use, emits no
  // became_leader) and ends when the robot stops leading (stopped_leading: a yield, a
  // hand-over, relinquishing, power-off) or at its next became_leader, so the gap of
  // an election (a dead leader's last frame to the first frame it leads after it was
  // revived and re-elected) is no period, nor are the frames other leaders sent
  // meanwhile. Two leaders at once (a conflict) each keep their own periods. Recorded as
  // each frame starts; the running mean needs no pass over `frames`.
  //
  // The periods so far, in the order their second frame started, of those whose first
  // frame had exactly `members` members (every period if members < 0).
  std::vector<double> frame_periods_s(std::int64_t members) const;
  // The mean of every period so far (whatever the members; the sum is exact in ns), none
  // before the first: O(1).
  std::optional<double> mean_frame_period_s() const;
  std::size_t frame_period_count() const { return periods_.size(); }
  // Each robot's join delay (s): from its latest power-on to the latest time `leader`
  // added it, for each robot of `members` in that order (the election's per-robot join
  // time: with `members` the final team, the join that put it there). A robot never
  // powered on, never added by `leader`, or added only before its latest power-on is
  // skipped.
  std::vector<double> join_delays_s(RobotId leader, const std::vector<RobotId>& members) const;
  // The latest period recorded (the one the latest frame closed, if it closed one).
  std::optional<double> latest_frame_period_s() const {
    if (periods_.empty()) return std::nullopt;
    return periods_.back().length.to_seconds();
  }

 private:
  struct Period {
    des::Time length;
    std::size_t members;  // of its first frame
  };
  struct Latest {  // a robot's latest frame in its current leadership
    bool leading = false;
    des::Time t;
    std::size_t members = 0;
  };
  std::vector<Latest> latest_;                        // by robot id
  std::vector<std::optional<des::Time>> powered_on_;  // latest power-on, by robot id
  std::vector<Period> periods_;
  des::Time period_sum_;  // of periods_
  Latest& latest(RobotId r);
};

}  // namespace gremlins::mac
