#pragma once
// The docking world and the per-robot drive plant of a mission, as one value: the
// world's parameters (arena, footprint, optics, prediction, shortcuts; world/world_params.hpp), the
// drive plant (robot/drive_plant.hpp) and the IR receivers' noise (robot/ir_latch.hpp).
// The experiment-file group "world" that fills it, and the cross-field constraints
// between its parts, are in sim/experiments/world_params.hpp; docs/world.md has the table.

#include "robot/drive_plant.hpp"
#include "robot/ir_latch.hpp"
#include "world/world_params.hpp"

namespace gremlins::mission {

struct WorldConfig {
  world::ArenaParams arena{};
  world::FootprintParams footprint{};
  world::OpticsParams optics{};
  world::PredictionParams prediction{};
  world::ShortcutParams shortcuts{};
  robot::DriveParams drive{};
  robot::IrNoiseParams ir_noise{};
  world::WorldParams world() const { return {arena, footprint, optics, prediction, shortcuts}; }
};

}  // namespace gremlins::mission
