#pragma once
// Parameter schemas of the robot plant (src/robot) shared by the motor-step,
// battery-discharge, climb and climb-trials experiments: one place where every plant
// constant is named, bounded, given a unit and a default (docs/robot.md gives the
// sources). Groups: "motor", "battery", "lift", "body", "variation", "faults",
// "executor", "solver", "stairs".

#include <cstdint>

#include "sim/experiments/climb_types.hpp"
#include "sim/schema.hpp"

namespace gremlins::sim {

Schema<robot::MotorParams> motor_schema();
Schema<robot::BatteryParams> battery_schema();
Schema<robot::LiftParams> lift_schema();
// `sparse_option`: offer "sparse" (KLU), for systems with a sparse Jacobian (the chain).
Schema<robot::SolverOptions> solver_schema(double rtol, double atol, bool sparse_option = false);
Schema<BodyParams> body_schema();
Schema<VariationParams> variation_schema();
Schema<FaultParams> fault_schema(const FaultParams& defaults);
Schema<behavior::ExecutorParams> executor_schema();
Schema<world::StairsParams> stairs_schema();

// The calibrated defaults (docs/robot.md, "Calibration against table C.1").
FaultParams calibrated_faults();
VariationParams calibrated_variation();

// Configurations of the climb experiments: the plant and gait parameters plus their own.
struct ClimbConfig : ClimbParams {
  std::int64_t trial = 0;  // the trial whose streams are used
};
struct ClimbTrialsConfig : ClimbParams {
  std::int64_t trials = 340;
  std::int64_t threads = 0;                // 0 = every hardware thread
  std::int64_t validation_draws = 10'000;  // bootstrap samples per KS test
  bool reuse_workspace = true;             // a kernel and a solver memory per thread, not per trial
};

// The fields of ClimbParams, for a config derived from it (instantiated for the two above).
// `gait` accepts "table-5.1", "single-leg-N" (generated, N robots) or a table object.
template <class Cfg>
Schema<Cfg> climb_schema();

Json gait_to_json(const behavior::GaitTable& t);

// The constraints between fields that no single field's bounds express, checked when a
// document is resolved (so `gremlins validate` and a sweep's up-front check catch them).
// Each failure is ConfigSource::fail at the key path of the field that has to change.
// `base` is the path of the group within the document ("" or "body").
void check_lift(const robot::LiftParams& l, const ConfigSource& src, const std::string& base);
void check_body(const BodyParams& b, const ConfigSource& src, const std::string& base);
void check_climb(const ClimbParams& c, const ConfigSource& src);

// "m:ss".
std::string min_sec(double seconds);
// The parameters as run: the robot count follows the gait table.
ClimbParams prepared(const ClimbParams& c);

}  // namespace gremlins::sim
