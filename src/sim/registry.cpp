#include "sim/registry.hpp"

#include "sim/experiments/alliance_takeover.hpp"
#include "sim/experiments/alliance_tasks.hpp"
#include "sim/experiments/battery_discharge.hpp"
#include "sim/experiments/climb.hpp"
#include "sim/experiments/climb_trials.hpp"
#include "sim/experiments/election.hpp"
#include "sim/experiments/failure_detection.hpp"
#include "sim/experiments/frame.hpp"
#include "sim/experiments/ishigami.hpp"
#include "sim/experiments/link.hpp"
#include "sim/experiments/mission.hpp"
#include "sim/experiments/motor_step.hpp"
#include "sim/experiments/phold.hpp"
#include "sim/experiments/phy_throughput.hpp"
#include "sim/experiments/uart_sync.hpp"

namespace gremlins::sim {

void Registry::add(std::unique_ptr<ExperimentKind> kind) {
  kinds_.push_back(std::move(kind));
}

const ExperimentKind* Registry::find(const std::string& name) const {
  for (const auto& k : kinds_) {
    if (k->name() == name) return k.get();
  }
  return nullptr;
}

std::vector<std::string> Registry::names() const {
  std::vector<std::string> out;
  for (const auto& k : kinds_) out.push_back(k->name());
  return out;
}

const Registry& builtin_registry() {
  static const Registry registry = [] {
    Registry r;
    r.add(make_phold_experiment());
    r.add(make_uart_sync_experiment());
    r.add(make_link_experiment());
    r.add(make_phy_throughput_experiment());
    r.add(make_motor_step_experiment());
    r.add(make_battery_discharge_experiment());
    r.add(make_climb_experiment());
    r.add(make_climb_trials_experiment());
    r.add(make_election_experiment());
    r.add(make_failure_detection_experiment());
    r.add(make_frame_experiment());
    r.add(make_alliance_takeover_experiment());
    r.add(make_alliance_tasks_experiment());
    r.add(make_ishigami_experiment());
    r.add(make_mission_experiment());
    r.add(make_docking_trials_experiment());
    return r;
  }();
  return registry;
}

}  // namespace gremlins::sim
