#pragma once
// Kind "phy-throughput": the PHY's performance benchmark. One transmitter sends
// back-to-back packets (random payloads of data_bytes) to `receivers` receivers placed on
// a circle at the distance that gives snr_db, for duration_s simulated seconds. Bit
// errors occur (about 2e-4 per bit at the default 20 dB), so the noise path is exercised.
// timing.real_time_factor = simulated seconds per wall-clock second.

#include <memory>

#include "sim/experiment.hpp"

namespace gremlins::sim {

std::unique_ptr<ExperimentKind> make_phy_throughput_experiment();

}  // namespace gremlins::sim
