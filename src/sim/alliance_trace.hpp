#pragma once
// The behaviour layer's events as trace lines (docs/trace.md):
//   {"t", "ev": "activate",   "robot", "set", "cause"}
//   {"t", "ev": "deactivate", "robot", "set", "cause"}
//   {"t", "ev": "motivation", "robot", "set", "m", "rate", "theta", "reason"}
//   {"t", "ev": "board",      "robot" (receiver), "from", "set"}   first time heard in a set
// and alliance_trace_meta(), the header's description of the behaviour sets.
// Also a fan-out so that an experiment's own metrics observer and the trace both listen.

#include <vector>

#include "behavior/observer.hpp"
#include "behavior/task_table.hpp"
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

class AllianceTee final : public behavior::AllianceObserver {
 public:
  void add(behavior::AllianceObserver* o) {
    if (o) list_.push_back(o);
  }
  void activated(behavior::RobotId r, behavior::SetId s, des::Time t,
                 behavior::ActivationCause c) override {
    for (auto* o : list_) o->activated(r, s, t, c);
  }
  void deactivated(behavior::RobotId r, behavior::SetId s, des::Time t,
                   behavior::EndCause c) override {
    for (auto* o : list_) o->deactivated(r, s, t, c);
  }
  void motivation(behavior::RobotId r, behavior::SetId s, des::Time t, double m, double rate,
                  double theta, behavior::RateReason reason) override {
    for (auto* o : list_) o->motivation(r, s, t, m, rate, theta, reason);
  }
  void claim_heard(behavior::RobotId a, behavior::RobotId b, behavior::SetId s,
                   des::Time t) override {
    for (auto* o : list_) o->claim_heard(a, b, s, t);
  }

 private:
  std::vector<behavior::AllianceObserver*> list_;
};

}  // namespace gremlins::sim
