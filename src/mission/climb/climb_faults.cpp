#include "mission/climb/climb_faults.hpp"

namespace gremlins::mission {

ClimbFaults::ClimbFaults(const FaultParams& p, bool randomize, std::size_t robots,
                         const des::RandomStreams& streams, const std::string& prefix)
    : p_(p), randomize_(randomize), chain_rng_(streams.stream(prefix + "chain/faults")) {
  for (std::size_t k = 0; k < robots; ++k)
    robot_rng_.push_back(streams.stream(prefix + "robot/" + std::to_string(k + 1) + "/faults"));
}

bool ClimbFaults::draw(std::mt19937_64& rng, double p) {
  const double q = p * p_.scale;
  return q > 0 && std::uniform_real_distribution<double>(0, 1)(rng) < q;
}

bool ClimbFaults::bumper_snags(std::size_t k) {
  ++exposure_.riser_contacts;
  return randomize_ && draw(robot_rng_[k], p_.bumper_snag_per_contact);
}

std::optional<ClimbFaults::LiftFault> ClimbFaults::lift_move(std::size_t k) {
  ++exposure_.lift_moves;
  if (!randomize_) return std::nullopt;
  const bool jam = draw(robot_rng_[k], p_.lift_jam_per_move);
  const bool shaft = draw(robot_rng_[k], p_.shaft_coupling_per_move);
  if (!jam && !shaft) return std::nullopt;
  const double f = std::uniform_real_distribution<double>(0.05, 0.95)(robot_rng_[k]);
  return LiftFault{jam, f};
}

bool ClimbFaults::opto_misses(std::size_t k) {
  ++exposure_.limit_events;
  return randomize_ && draw(robot_rng_[k], p_.opto_miss_per_limit);
}

bool ClimbFaults::switch_sticks(std::size_t k) {
  ++exposure_.switch_events;
  return randomize_ && draw(robot_rng_[k], p_.stair_switch_stuck_per_event);
}

std::optional<double> ClimbFaults::coupling_disengages_after_s() {
  ++exposure_.drive_starts;
  if (!randomize_ || !draw(chain_rng_, p_.coupling_disengage_per_drive)) return std::nullopt;
  return std::uniform_real_distribution<double>(0, p_.coupling_window_s)(chain_rng_);
}

}  // namespace gremlins::mission
