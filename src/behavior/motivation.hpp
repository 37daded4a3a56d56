#pragma once
// The factors of the ALLIANCE motivation product as pure functions of a robot's
// parameters, the peers' claims as heard, and the clock (thesis 3.2.2, 5.3.2, 5.3.3).
// The Controller (controller.hpp) combines them once per update period:
//
//   m_j <- (m_j + impatience_j * dt) x activity_suppression_j x sensory_feedback_j
//          x acquiescence_j x impatience_reset_j
//
// Each factor here is tested against hand-worked cases (tests/behavior/motivation_test).

#include <cstdint>
#include <span>

#include "behavior/alliance_params.hpp"
#include "behavior/comms.hpp"
#include "behavior/task_table.hpp"
#include "des/time.hpp"

namespace gremlins::behavior {

// Why a motivation moves as it does; the trace records every change of it.
enum class RateReason : std::uint8_t {
  fast,          // nobody performs the task: delta_fast
  slow,          // a peer performs it: delta_slow / gamma_eff
  reset,         // a peer was first heard in a new set of the task: m = 0
  suppressed,    // another set of this robot is active: m = 0
  inapplicable,  // sensory feedback 0 (task done, not possible, or not next in order)
  acquiesced,    // this robot gave the set up: m = 0
  ordered,       // the previous set of the class completed: m = theta
  active,        // the set is active (its motivation is no longer integrated)
};
const char* reason_name(RateReason r);

// Progression (5.3.2): gamma = sum of this robot's weights k_n over the sets whose bits
// are set in `completed`. The thesis divides by gamma, which is 0 before the first
// completion: gamma_eff = 1 + gamma (ProgressDivisor::one_plus_gamma, a peer in its first
// set slows us down by delta_slow exactly and each completed set adds k_n) or
// max(1, gamma) (max_one_gamma: gamma as printed once a set is done; with unit weights
// 3 in the fourth stage, "three previous behavior set stages").
double gamma_eff(const AllianceParams& p, int cls, std::uint8_t completed);

struct Impatience {
  double rate = 0;
  RateReason reason = RateReason::fast;
  RobotId by = 0;  // the peer that set the slow rate
};

// impatience_j(t): min over peers k of delta_slow(k) / gamma_eff(k) over the claims heard
// within tau (the caller passes only those) first heard after now - phi_j: k's current
// set (PhiFrom::set, PeerClaim::first_heard) or k's first board about the task in this
// instance (PhiFrom::task, PeerClaim::task_first_heard); delta_fast_j if there is none.
Impatience impatience(const AllianceParams& p, const TaskTable& table, SetId entry,
                      std::span<const PeerClaim> claims, des::Time now);

// acquiescence_j(t) == 0: whether robot `self`, which entered set j at `activated` (and
// the task at `task_entered`), gives it up now. After lambda_j always; after psi_j if a
// peer claim on the task heard within tau (the caller passes only those) counts under
// the rule: any claim, or (later_claims) one first heard after task_entered + tie_window,
// or first heard after task_entered, within tie_window, from a lower id; (lambda_only)
// none.
enum class GiveUp : std::uint8_t { no, psi, lambda };
// Which part of acquiescence applies at `now` for a set entered at `activated`: lambda
// (over: gives up whatever the claims), quiet (within psi, or lambda_only: keeps the set
// whatever the claims) or claims (after psi: the claims decide). Once `claims`, a set
// stays so until lambda.
enum class AcquiesceRegime : std::uint8_t { quiet, claims, lambda };
AcquiesceRegime acquiescence_regime(const SetParams& s, AcquiesceRule rule, des::Time activated,
                                    des::Time now);
GiveUp acquiescence(const SetParams& s, AcquiesceRule rule, RobotId self, des::Time activated,
                    des::Time task_entered, des::Time tie_window, std::span<const PeerClaim> claims,
                    des::Time now);

// Picks the set to activate among those whose motivation reached its threshold: the
// highest m / theta; ties go to the lower set id. kIdle if none reached it.
SetId choose_activation(std::span<const double> m, const AllianceParams& p,
                        std::span<const SetId> candidates);

}  // namespace gremlins::behavior
