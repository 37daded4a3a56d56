#pragma once
// The climbing model's predictions against the thesis's 34 trials (table_c1.hpp;
// docs/robot.md, "Validation"): what was not calibrated, each with its own test
// (climb_validation.hpp), and a Holm adjustment across them; the calibrated power-failure
// times are tested too but kept outside the family. sim/experiments/climb_trials.cpp
// writes the outcome as the climb-trials kind's "validation" block.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "des/random_streams.hpp"
#include "mission/climb/climb_faults.hpp"

namespace gremlins::mission {

// One climbing trial of a Monte Carlo (mission::ClimbResult, reduced).
struct TrialSummary {
  std::string outcome, mechanism, cause;
  int stair_reached = 0;
  double time_s = 0;
  long steps = 0;
  int failed_robot = 0;  // ClimbResult::failed_robot
  ClimbExposure exposure{};
};

enum class FitMethod { exact_multinomial, ks_bootstrap };
// "exact multinomial", "Kolmogorov-Smirnov, bootstrap".
const char* method_name(FitMethod m);

// One test of the family.
struct FitTest {
  std::string name;  // "failed_stair_reached", "<outcome>_times"
  FitMethod method = FitMethod::exact_multinomial;
  double p = 0, p_holm = 0;
  bool rejected_at_5pct = false;  // p_holm < 0.05
  // exact_multinomial: the stair reached among failed trials, table C.1's counts and the
  // model's shares per stair.
  std::vector<std::int64_t> thesis_counts;
  std::vector<double> model_shares;
  // ks_bootstrap: the sample sizes and the KS statistic against the model's times on the
  // table's 15 s grid.
  std::size_t thesis_n = 0, model_n = 0;
  double statistic = 0;
};

struct TableC1Validation {
  // failed_stair_reached, then mechanical_times, sensor_times and success_times.
  std::vector<FitTest> tests;
  double calibrated_power_p = 0;  // the power failures' times (KS, bootstrap; not in the family)
  bool any_rejected_at_5pct = false;  // family-wise, after Holm
  int draws = 0;                      // bootstrap samples per KS test
};

// Compares `model` (the trials of a three-robot, three-stair Monte Carlo) with table C.1;
// the bootstraps draw `draws` samples each from the stream "validation/bootstrap".
TableC1Validation validate_against_table_c1(const std::vector<TrialSummary>& model,
                                            const des::RandomStreams& streams, int draws);

}  // namespace gremlins::mission
