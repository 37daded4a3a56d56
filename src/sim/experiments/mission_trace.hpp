#pragma once
// The mission's trace (docs/trace.md, version 2): a mission::MissionObserver that writes
// each call as one JSON line through a TraceWriter, and the ALLIANCE events through
// AllianceTrace.

#include <optional>
#include <vector>

#include "mission/observer.hpp"
#include "sim/alliance_trace.hpp"
#include "sim/trace.hpp"

namespace gremlins::sim {

class MissionTrace final : public mission::MissionObserver {
 public:
  explicit MissionTrace(TraceWriter& w) : w_(w) {}

  void started(const mission::MissionConfig& cfg, const behavior::TaskTable& table,
               double side_m) override;
  void pose(double t, int robot, const world::Pose& p, double v, double omega) override;
  void battery(double t, int robot, double charge_ah, double v) override;
  void ir(double t, int robot, std::uint8_t receivers) override;
  void leds(double t, int robot, std::uint8_t quadrants, bool fine) override;
  void fsm(double t, int robot, behavior::MissionState s) override;
  void bumpers(double t, int robot, const behavior::BumperState& b) override;
  void request(double t, int from, int to, behavior::MissionRequest what, int arg) override;
  void dock_attempt(double t, int follower, int leader, bool ok,
                    const world::Alignment& a) override;
  void couple(double t, int follower, int leader) override;
  void role(double t, int robot, mission::Role role, bool on) override;
  void power(double t, int robot, bool on) override;
  void mac_frame(double t, int leader, const std::vector<mac::RobotId>& slots,
                 double period_s) override;
  void climb_progress(const mission::ClimbResult& r, double t0, double now,
                      const behavior::GaitTable& gait, const std::vector<int>& chain,
                      const std::vector<double>& start_charge_ah) override;
  void climb_end(double t, const std::string& outcome, const std::string& mechanism) override;
  void decouple(double t, int robot) override;
  void fault(const mission::FaultEvent& e) override;
  void alliance_as_run(double t, const mission::AllianceAsRun& a) override;
  void ended(double t, const std::string& reason) override;

  void activated(behavior::RobotId r, behavior::SetId s, des::Time t,
                 behavior::ActivationCause c) override {
    atrace_->activated(r, s, t, c);
  }
  void deactivated(behavior::RobotId r, behavior::SetId s, des::Time t,
                   behavior::EndCause c) override {
    atrace_->deactivated(r, s, t, c);
  }
  void motivation(behavior::RobotId r, behavior::SetId s, des::Time t, double m, double rate,
                  double theta, behavior::RateReason reason) override {
    atrace_->motivation(r, s, t, m, rate, theta, reason);
  }
  void claim_heard(behavior::RobotId a, behavior::RobotId b, behavior::SetId s,
                   des::Time t) override {
    atrace_->claim_heard(a, b, s, t);
  }

 private:
  void write(const Json& j) { w_.line(j.dump()); }

  TraceWriter& w_;
  std::optional<AllianceTrace> atrace_;
  std::size_t climb_written_ = 0;  // climb samples written so far
  int climb_state_ = -1;           // the last gait state written as a `climb` record
  std::vector<int> climb_targets_;
};

}  // namespace gremlins::sim
