#pragma once
// What an ALLIANCE scenario (alliance_takeover.hpp, alliance_tasks.hpp) reports while it
// runs: started() once with the scenario's task table, before any event, then every
// ALLIANCE event (activations, motivations, boards heard) as it happens, in
// simulated-time order. A listener must not call back into the scenario or the kernel.
// sim's trace of these scenarios (sim/alliance_trace.hpp) is one.
// Also a fan-out, so that a scenario's own metrics observer and a listener both hear.

#include <vector>

#include "behavior/observer.hpp"
#include "behavior/task_table.hpp"

namespace gremlins::mission {

class ScenarioObserver : public behavior::AllianceObserver {
 public:
  virtual void started(const behavior::TaskTable&) {}
};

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

}  // namespace gremlins::mission
