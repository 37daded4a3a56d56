#pragma once
// Hooks through which experiments and traces watch the behaviour layer (ground truth;
// robots see only their Comms). All default to no-ops; times are simulated instants.

#include "behavior/board.hpp"
#include "behavior/motivation.hpp"
#include "des/time.hpp"

namespace gremlins::behavior {

enum class ActivationCause : std::uint8_t { impatience, ordered, forced };
enum class EndCause : std::uint8_t {
  completed,          // the set finished; the next set of its class follows, if any
  acquiesced_psi,     // yielded to a peer that claims the task (after psi)
  acquiesced_lambda,  // gave up after lambda
  failed,             // the set's own sensing ended it without success
  inapplicable,       // sensory feedback turned 0 while active (e.g. the task was done)
  stopped,            // the robot stopped (died or was switched off)
};
const char* cause_name(ActivationCause c);
const char* cause_name(EndCause c);

class AllianceObserver {
 public:
  virtual ~AllianceObserver() = default;
  virtual void activated(RobotId, SetId, des::Time, ActivationCause) {}
  virtual void deactivated(RobotId, SetId, des::Time, EndCause) {}
  // A change point of m_j(t): from `t` on, m grows by `rate` per second (sampled at the
  // robot's updates) starting from `m`, for `reason`, until the next change point.
  virtual void motivation(RobotId, SetId, des::Time /*t*/, double /*m*/, double /*rate*/,
                          double /*theta*/, RateReason) {}
  // The first board from `sender` heard showing it in `set` (of this task instance).
  virtual void claim_heard(RobotId /*receiver*/, RobotId /*sender*/, SetId, des::Time) {}
};

}  // namespace gremlins::behavior
