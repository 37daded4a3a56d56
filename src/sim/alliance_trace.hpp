#pragma once
// The behaviour layer's events as trace lines (docs/trace.md):
//   {"t", "ev": "activate",   "robot", "set", "cause"}
//   {"t", "ev": "deactivate", "robot", "set", "cause"}
//   {"t", "ev": "motivation", "robot", "set", "m", "rate", "theta", "reason"}
//   {"t", "ev": "board",      "robot" (receiver), "from", "set"}   first time heard in a set
// and alliance_trace_meta(), the header's description of the behaviour sets; and the
// trace of the mission layer's ALLIANCE scenarios (ScenarioTrace).

#include <string>
#include <utility>

#include "behavior/observer.hpp"
#include "behavior/task_table.hpp"
#include "mission/alliance/scenario_observer.hpp"
#include "sim/trace.hpp"

namespace gremlins::sim {

class AllianceTrace final : public behavior::AllianceObserver {
 public:
  explicit AllianceTrace(TraceWriter& w) : w_(w) {}
  void activated(behavior::RobotId r, behavior::SetId s, des::Time t,
                 behavior::ActivationCause c) override;
  void deactivated(behavior::RobotId r, behavior::SetId s, des::Time t,
                   behavior::EndCause c) override;
  void motivation(behavior::RobotId r, behavior::SetId s, des::Time t, double m, double rate,
                  double theta, behavior::RateReason reason) override;
  void claim_heard(behavior::RobotId receiver, behavior::RobotId sender, behavior::SetId s,
                   des::Time t) override;

 private:
  TraceWriter& w_;
  std::string buf_;
};

// {"sets": [{"id", "name", "class", "task"}...], "classes": [{"name", "sets"}...]}
Json alliance_trace_meta(const behavior::TaskTable& table);

// The trace of an ALLIANCE scenario (mission/alliance/): the header when the scenario
// starts (kind, alliance_trace_meta of its table, then the members of `extra`), then
// every event as AllianceTrace writes it.
class ScenarioTrace final : public mission::ScenarioObserver {
 public:
  ScenarioTrace(TraceWriter& w, std::string kind, Json extra)
      : w_(w), kind_(std::move(kind)), extra_(std::move(extra)), trace_(w) {}
  void started(const behavior::TaskTable& table) override;
  void activated(behavior::RobotId r, behavior::SetId s, des::Time t,
                 behavior::ActivationCause c) override {
    trace_.activated(r, s, t, c);
  }
  void deactivated(behavior::RobotId r, behavior::SetId s, des::Time t,
                   behavior::EndCause c) override {
    trace_.deactivated(r, s, t, c);
  }
  void motivation(behavior::RobotId r, behavior::SetId s, des::Time t, double m, double rate,
                  double theta, behavior::RateReason reason) override {
    trace_.motivation(r, s, t, m, rate, theta, reason);
  }
  void claim_heard(behavior::RobotId a, behavior::RobotId b, behavior::SetId s,
                   des::Time t) override {
    trace_.claim_heard(a, b, s, t);
  }

 private:
  TraceWriter& w_;
  std::string kind_;
  Json extra_;
  AllianceTrace trace_;
};

}  // namespace gremlins::sim
