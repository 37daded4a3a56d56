#pragma once
// Keys of a mission the file may set whose value the mission replaces at run time, and
// why (`gremlins validate` lists them as warnings; the result's alliance_as_run and
// climb.gait report the values that ran). A rescaling or substitution the model makes is
// never silent: this is its list, kept beside the code that does it (docking.cpp,
// climbing.cpp).

#include <functional>
#include <string>
#include <vector>

#include "mission/mission_config.hpp"

namespace gremlins::mission {

struct OverriddenKey {
  std::string key;  // dotted, as the experiment file spells it
  std::string why;  // what runs instead
};

// The keys among those `is_set` says the file set that `c` replaces at run time.
std::vector<OverriddenKey> overridden_keys(const MissionConfig& c,
                                           const std::function<bool(const std::string&)>& is_set);

}  // namespace gremlins::mission
