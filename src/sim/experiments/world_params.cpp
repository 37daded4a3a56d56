#include "sim/experiments/world_params.hpp"

#include <cmath>

#include "sim/experiments/robot_params.hpp"

namespace gremlins::sim {

using namespace world;

Schema<ArenaParams> arena_schema() {
  Schema<ArenaParams> s;
  const ArenaParams d;
  s.number("side_m", &ArenaParams::side_m, d.side_m, Bounds::above(0), "m",
           "side of the square mission area (thesis 7.1: 5 ft)");
  s.number("area_per_robot_m2", &ArenaParams::area_per_robot_m2, d.area_per_robot_m2,
           Bounds::at_least(0), "m^2",
           "the side grows to sqrt(robots * this) for large teams (5'x5' / 3 robots)");
  s.number("chain_margin_m", &ArenaParams::chain_margin_m, d.chain_margin_m, Bounds{}, "m",
           "the side is at least robots x the docked pitch + this, so the chain fits (< 0: "
           "no such floor)");
  s.number("stairs_width_m", &ArenaParams::stairs_width_m, d.stairs_width_m, Bounds::above(0), "m",
           "width of the first riser on the +x wall (assumption)");
  s.number("boundary_margin_m", &ArenaParams::boundary_margin_m, d.boundary_margin_m,
           Bounds::at_least(0), "m",
           "distance from a wall at which the boundary is sensed (assumption)");
  return s;
}

Schema<FootprintParams> footprint_schema() {
  Schema<FootprintParams> s;
  const FootprintParams d;
  s.number("length_m", &FootprintParams::length_m, d.length_m, Bounds::above(0), "m",
           "base length with the front plate (assumption)");
  s.number("width_m", &FootprintParams::width_m, d.width_m, Bounds::above(0), "m",
           "base width (assumption)");
  s.number("plate_overlap_m", &FootprintParams::plate_overlap_m, d.plate_overlap_m,
           Bounds::at_least(0), "m",
           "front plate over the partner's rear plate when docked (pitch 0.10 m)");
  s.number("front_switch_offset_m", &FootprintParams::front_switch_offset_m,
           d.front_switch_offset_m, Bounds::above(0), "m",
           "lateral position of each front-plate bumper switch (assumption)");
  s.number("switch_travel_m", &FootprintParams::switch_travel_m, d.switch_travel_m,
           Bounds::above(0), "m", "actuation travel of a bumper switch (assumption)");
  s.number("rear_plate_width_m", &FootprintParams::rear_plate_width_m, d.rear_plate_width_m,
           Bounds::above(0), "m", "width of the tapered rear docking plate (assumption)");
  s.number("taper_tolerance_m", &FootprintParams::taper_tolerance_m, d.taper_tolerance_m,
           Bounds::at_least(0), "m",
           "lateral offset the rear plate's taper corrects (thesis 6.2.2: 2 cm)");
  return s;
}

Schema<OpticsParams> optics_schema() {
  Schema<OpticsParams> s;
  const OpticsParams d;
  const Bounds angle{0, 90, true, true};
  s.number("ring_radius_m", &OpticsParams::ring_radius_m, d.ring_radius_m, Bounds::at_least(0), "m",
           "radius of the 16-LED circle and of the receivers (assumption)");
  s.number("led_half_angle_deg", &OpticsParams::led_half_angle_deg, d.led_half_angle_deg, angle,
           "deg", "emission half-angle of a ring LED (assumption)");
  s.number("led_range_m", &OpticsParams::led_range_m, d.led_range_m, Bounds::above(0), "m",
           "detection range of a ring LED (assumption)");
  s.number("fine_led_half_angle_deg", &OpticsParams::fine_led_half_angle_deg,
           d.fine_led_half_angle_deg, angle, "deg",
           "half-angle of the narrow fine-docking LED (thesis 6.3.3: narrow; assumption)");
  s.number("fine_led_range_m", &OpticsParams::fine_led_range_m, d.fine_led_range_m,
           Bounds::above(0), "m", "detection range of the fine-docking LED (assumption)");
  s.number("receiver_half_angle_deg", &OpticsParams::receiver_half_angle_deg,
           d.receiver_half_angle_deg, angle, "deg",
           "reception half-angle of a 38 kHz receiver module (assumption)");
  return s;
}

Schema<PredictionParams> prediction_schema() {
  Schema<PredictionParams> s;
  const PredictionParams d;
  s.number("horizon_s", &PredictionParams::horizon_s, d.horizon_s, Bounds::above(0), "s",
           "look-ahead of one event prediction");
  s.number("min_step_s", &PredictionParams::min_step_s, d.min_step_s, Bounds::above(0), "s",
           "smallest step of the conservative advancement (crossings closer may merge)");
  s.number("time_tolerance_s", &PredictionParams::time_tolerance_s, d.time_tolerance_s,
           Bounds::above(0), "s", "precision of predicted crossing times");
  s.number("contact_slop_m", &PredictionParams::contact_slop_m, d.contact_slop_m, Bounds::above(0),
           "m", "bodies stop this far from what they touch");
  s.number("grid_cell_m", &PredictionParams::grid_cell_m, d.grid_cell_m, Bounds::above(0), "m",
           "cell size of the spatial grid");
  return s;
}

Schema<ShortcutParams> shortcuts_schema() {
  Schema<ShortcutParams> s;
  const ShortcutParams d;
  s.boolean("shared_polls", &ShortcutParams::shared_polls, d.shared_polls,
            "exact: a visibility poll makes one neighbour query and one pose per neighbour "
            "for its four receivers, and none while no emitter is in reach (false: the "
            "per-receiver reference path)");
  s.boolean("dark_affected", &ShortcutParams::dark_affected, d.dark_affected,
            "exact: a change of an unlit robot beyond an occluder's reach of every emitter "
            "marks no optical prediction stale but its own, found without the wide neighbour "
            "query (false: the query and its tests)");
  s.boolean("pose_memo", &ShortcutParams::pose_memo, d.pose_memo,
            "exact: each robot keeps its last computed pose until its motion or chain "
            "changes, so the tests and predictions of one instant compute it once");
  return s;
}

Schema<robot::DriveParams> drive_schema() {
  using robot::DriveParams;
  Schema<DriveParams> s;
  const DriveParams d;
  s.group("motor", &DriveParams::motor, motor_schema(), "drive gear motors (dc_motor.hpp)");
  s.group("battery", &DriveParams::battery, battery_schema(), "NiMH pack (nimh_battery.hpp)");
  s.number("wheel_radius_m", &DriveParams::wheel_radius_m, d.wheel_radius_m, Bounds::above(0), "m",
           "drive wheel radius (as the climb model)");
  s.number("track_m", &DriveParams::track_m, d.track_m, Bounds::above(0), "m",
           "wheel separation (assumption)");
  s.number("mass_kg", &DriveParams::mass_kg, d.mass_kg, Bounds::above(0), "kg",
           "robot mass (base + top tiers of the climb model)");
  s.number("rolling_coefficient", &DriveParams::rolling_coefficient, d.rolling_coefficient,
           Bounds::at_least(0), "1", "rolling resistance per weight (as the climb model)");
  s.number("electronics_current_a", &DriveParams::electronics_current_a, d.electronics_current_a,
           Bounds::at_least(0), "A", "logic, LEDs and radio (as the climb model)");
  s.number("hbridge_drop_v", &DriveParams::hbridge_drop_v, d.hbridge_drop_v, Bounds::at_least(0),
           "V", "motor driver drop (as the climb model)");
  s.number("counts_per_rev", &DriveParams::counts_per_rev, d.counts_per_rev, Bounds::above(0), "1",
           "encoder counts per wheel turn (assumption)");
  s.number("slip_sd", &DriveParams::slip_sd, d.slip_sd, Bounds::at_least(0), "1",
           "sd of each wheel's slip factor per segment (assumption)");
  s.number("slip_limit", &DriveParams::slip_limit, d.slip_limit, Bounds{0, 1, true, true}, "1",
           "truncation of the slip factor (assumption)");
  return s;
}

Schema<robot::IrNoiseParams> ir_noise_schema() {
  using robot::IrNoiseParams;
  Schema<IrNoiseParams> s;
  const IrNoiseParams d;
  s.number("detection_interval_s", &IrNoiseParams::detection_interval_s, d.detection_interval_s,
           Bounds::above(0), "s", "one detection decision of a receiver module (assumption)");
  s.number("miss_probability", &IrNoiseParams::miss_probability, d.miss_probability,
           Bounds{0, 1, false, true}, "1",
           "chance that an interval misses a visible LED (assumption)");
  s.number("false_rate_per_s", &IrNoiseParams::false_rate_per_s, d.false_rate_per_s,
           Bounds::at_least(0), "1/s", "false detections per receiver per second (assumption)");
  return s;
}

Schema<WorldConfig> world_schema() {
  Schema<WorldConfig> s;
  s.shared();
  s.group("arena", &WorldConfig::arena, arena_schema(), "mission area (thesis 7.1)");
  s.group("footprint", &WorldConfig::footprint, footprint_schema(),
          "footprint and docking plates (thesis 6.2)");
  s.group("optics", &WorldConfig::optics, optics_schema(), "optical array (thesis 6.3.3)");
  s.group("prediction", &WorldConfig::prediction, prediction_schema(), "event prediction numerics");
  s.group("shortcuts", &WorldConfig::shortcuts, shortcuts_schema(),
          "exact shortcuts of the world's queries (same results either way)");
  s.group("drive", &WorldConfig::drive, drive_schema(), "drive motors, encoders and pack");
  s.group("ir_noise", &WorldConfig::ir_noise, ir_noise_schema(),
          "receiver noise of the CPLD latch");
  s.check(check_world_config);
  return s;
}

void check_world_config(const WorldConfig& c, const ConfigSource& src, const std::string& base) {
  const auto fail = [&](const char* k, double got, const std::string& expected) {
    const Json v = got;
    src.fail(join_path(base, k), expected, &v);
  };
  const auto& f = c.footprint;
  if (f.plate_overlap_m >= f.length_m)
    fail("footprint.plate_overlap_m", f.plate_overlap_m,
         "a plate overlap below footprint.length_m");
  if (f.front_switch_offset_m > f.width_m / 2)
    fail("footprint.front_switch_offset_m", f.front_switch_offset_m,
         "a switch offset within footprint.width_m / 2");
  if (f.rear_plate_width_m > f.width_m)
    fail("footprint.rear_plate_width_m", f.rear_plate_width_m,
         "a plate no wider than footprint.width_m");
  if (f.switch_travel_m <= c.prediction.contact_slop_m)
    fail("footprint.switch_travel_m", f.switch_travel_m,
         "a switch travel above prediction.contact_slop_m (switches must close at contact)");
  if (f.taper_tolerance_m > f.rear_plate_width_m / 2 - f.front_switch_offset_m + 1e-12)
    fail("footprint.taper_tolerance_m", f.taper_tolerance_m,
         "a tolerance at most rear_plate_width_m / 2 - front_switch_offset_m (both switches "
         "must still land on the plate)");
  if (c.optics.ring_radius_m >= std::min(f.length_m, f.width_m) / 2)
    fail("optics.ring_radius_m", c.optics.ring_radius_m,
         "a ring inside the footprint (below min(length, width) / 2)");
  if (c.arena.stairs_width_m > c.arena.side_m)
    fail("arena.stairs_width_m", c.arena.stairs_width_m, "a riser no wider than arena.side_m");
  if (2 * (c.arena.boundary_margin_m + f.radius_m()) >= c.arena.side_m)
    fail("arena.boundary_margin_m", c.arena.boundary_margin_m,
         "a margin that leaves room for a robot inside the arena");
  if (c.prediction.min_step_s >= c.prediction.horizon_s)
    fail("prediction.min_step_s", c.prediction.min_step_s, "a step below prediction.horizon_s");
  if (c.prediction.time_tolerance_s > c.prediction.min_step_s)
    fail("prediction.time_tolerance_s", c.prediction.time_tolerance_s,
         "a tolerance at most prediction.min_step_s");
}

WorldConfig parse_world_config(const Json& v, const ConfigSource& src, const std::string& base) {
  return world_schema().parse(v, src, base);
}

}  // namespace gremlins::sim
