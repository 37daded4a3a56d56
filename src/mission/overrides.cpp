#include "mission/overrides.hpp"

namespace gremlins::mission {

std::vector<OverriddenKey> overridden_keys(const MissionConfig& c,
                                           const std::function<bool(const std::string&)>& is_set) {
  std::vector<OverriddenKey> out;
  const auto add = [&](const char* key, const std::string& why) {
    if (is_set(key)) out.push_back({key, why});
  };
  const bool mac = c.medium == MediumKind::mac;
  const char* const frame =
      mac ? "the MAC frame period measured when docking starts" : "ideal.latency_s";
  if (c.frame_scaled_alliance) {
    const std::string f = frame;
    add("alliance.tau_s", "raised to tau_frames x " + f + " (frame_scaled_alliance)");
    add("alliance.psi_s",
        "raised to psi_frames x " + f + ", at most lambda_s (frame_scaled_alliance)");
    const std::string cls =
        " by max(1, P / reference_frame_s) in the docking class's sets, P = " + f +
        " (frame_scaled_alliance)";
    add("alliance.delta_slow_per_s", "divided" + cls);
    add("alliance.phi_s", "multiplied" + cls);
    add("alliance.lambda_s", "multiplied" + cls);
  }
  if (c.sets.leader_arbitrates) {
    add("alliance.acquiesce",
        "lambda_only for every set: the docking leader arbitrates "
        "(sets.leader_arbitrates)");
    add("sets.accept_wait_s", std::string("raised to two x ") + frame);
  }
  if (c.look_frames > 0) add("sets.look_s", std::string("raised to look_frames x ") + frame);
  if (c.climb && c.climb_params.gait.robots != c.robots)
    add("climb_params.gait",
        "the gait is for " + std::to_string(c.climb_params.gait.robots) + " robots, the team has " +
            std::to_string(c.robots) +
            ": the generated travelling wave for the chain's size runs (wave-" +
            std::to_string(c.robots) + " when the whole team docks)");
  return out;
}

}  // namespace gremlins::mission
