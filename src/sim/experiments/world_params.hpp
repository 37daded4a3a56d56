#pragma once
// The experiment-file schema of the docking world and the per-robot drive plant (group
// "world" of a mission experiment): world::WorldParams (arena, footprint, optics,
// prediction, shortcuts), robot::DriveParams ("drive") and robot::IrNoiseParams ("ir_noise").
// Defaults, units and reasons are those of world/world_params.hpp, robot/drive_plant.hpp
// and robot/ir_latch.hpp; docs/world.md has the table.

#include <string>

#include "mission/world_config.hpp"
#include "sim/schema.hpp"
#include "world/world_params.hpp"

namespace gremlins::sim {

using mission::WorldConfig;

Schema<world::ArenaParams> arena_schema();
Schema<world::FootprintParams> footprint_schema();
Schema<world::OpticsParams> optics_schema();
Schema<world::PredictionParams> prediction_schema();
Schema<world::ShortcutParams> shortcuts_schema();
Schema<robot::DriveParams> drive_schema();
Schema<robot::IrNoiseParams> ir_noise_schema();
// Groups "arena", "footprint", "optics", "prediction", "shortcuts", "drive", "ir_noise", and the
// constraints between them (check_world_config) as the schema's check, so a kind that
// embeds this schema as a group checks them when its document is resolved.
Schema<WorldConfig> world_schema();

// Cross-field constraints: throws ConfigError through `src` naming the key under `base`
// (e.g. "world") that breaks one, with its value.
void check_world_config(const WorldConfig& c, const ConfigSource& src, const std::string& base);

// world_schema().parse: parses and checks in one call.
WorldConfig parse_world_config(const Json& v, const ConfigSource& src, const std::string& base);

}  // namespace gremlins::sim
