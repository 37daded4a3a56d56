#pragma once
// The experiment-file schema of mac::MacParams (group "mac" in every MAC experiment).
// Defaults are those of mac/params.hpp, where each one's reason is given.

#include "mac/params.hpp"
#include "sim/schema.hpp"

namespace gremlins::sim {

Schema<mac::MacParams> mac_schema();

}  // namespace gremlins::sim
