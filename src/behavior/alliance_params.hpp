#pragma once
// Every parameter of one robot's ALLIANCE motivational behaviours (thesis 3.2.2, with the
// behaviour-class extensions of 5.3.2 and 5.3.3). The thesis gives the symbols and no
// numbers; defaults are chosen per experiment (sim/experiments/alliance_params.hpp
// documents each default and its reason). Units: motivation is dimensionless, rates are
// motivation per second, times are seconds.
//
// Per behaviour set j (index j-1 of `sets`):
//   theta       threshold of activation; the set activates when m_j reaches it.
//   delta_fast  impatience rate while no peer is performing the task of j.
//   delta_slow  impatience rate while a peer k performs it, divided by gamma_eff(k)
//               (progression, 5.3.2). Overridden per peer by `delta_slow_by_peer`.
//   phi         how long a peer may stay in one set of the task and still slow us down:
//               once its current set was first heard before t - phi we are impatient at
//               delta_fast again.
//   psi         time in j after which this robot yields j to a peer that claims the task.
//   lambda      time in j after which this robot gives j up regardless.
// Per robot:
//   tau         a peer whose last board is older than tau is taken as gone.
//   rho         period of this robot's board broadcasts (ideal medium; over the MAC the
//               board goes out once per frame and rho is ignored).
//   update_period  motivations are updated this often; each robot's updates start at a
//               random (seeded) phase in [0, update_period) so identical robots do not
//               move in lockstep.
//   class_weights[c][n]  k_n of set n of class c in gamma = sum k_n h(a_n) (5.3.2).
//   phi_from, reset, divisor, claims  how four formulas of 3.2.2 / 5.3.2 are read (the
//               enums below); the defaults are the "refined" reading, and
//               Readings::thesis() is the formulas as printed.

#include <cstdint>
#include <vector>

#include "behavior/board.hpp"

namespace gremlins::behavior {

struct SetParams {
  double theta = 128;
  double delta_fast = 12.8;
  double delta_slow = 6.4;
  double phi_s = 60;
  double psi_s = 10;
  double lambda_s = 60;
};

struct PeerRate {
  RobotId peer = 0;
  SetId set = kIdle;  // kIdle: every set
  double delta_slow = 0;
};

// Which peer claims make an active robot yield after psi (acquiescence).
enum class AcquiesceRule : std::uint8_t {
  // Any peer heard claiming the task within tau (the thesis's formula as printed). Two
  // robots that activate the class at once then both yield after psi.
  any_claim,
  // Only a peer whose claim on the task was first heard after this robot entered the task
  // (the peer took the task over from us). A claim first heard within tau of our own
  // entry is a near-simultaneous start, not a takeover: then only the higher id yields,
  // so two robots that claimed at once do not both give up. Default.
  later_claims,
  // No peer claim makes the robot yield; only lambda ends the set. For a task whose
  // arbiter tells claimants to yield (the mission's docking leader with
  // sets.leader_arbitrates: leader.hpp), so that a robot the arbiter serves does not give
  // up to one it refused.
  lambda_only,
};

// The rule's name as the experiment files spell it ("any_claim", ...).
constexpr const char* acquiesce_name(AcquiesceRule r) {
  return r == AcquiesceRule::any_claim     ? "any_claim"
         : r == AcquiesceRule::lambda_only ? "lambda_only"
                                           : "later_claims";
}

// Where phi_ij counts from (3.2.2: comm_received(i,k,j,0,t-phi) = 0).
enum class PhiFrom : std::uint8_t {
  // From the first board heard from peer k about the task (any set of the class) in the
  // current task instance: the thesis as printed. k slows us down for phi in all.
  task,
  // From the first board heard showing k in its current set: every set k enters slows
  // us down for another phi (the refined reading).
  set,
};

// When impatience_reset sets m_j to 0 (3.2.2: "only valid once for each robot r_k").
enum class ResetRule : std::uint8_t {
  once_per_peer,  // once per (peer, task instance): the thesis as printed
  per_set,        // once per (peer, set, task instance): each new stage of k reassures us
};

// The divisor of delta_slow in progression (5.3.2: delta_slow / gamma_kc,
// gamma = sum of k_n over k's completed sets, 0 before the first completion).
enum class ProgressDivisor : std::uint8_t {
  max_one_gamma,   // max(1, gamma): gamma as printed, 1 before the first completion
  one_plus_gamma,  // 1 + gamma: the first completion already counts
};

// Which of a peer's boards make it a claimant (comm_received(i,k,j,t-tau,t) = 1).
enum class ClaimRule : std::uint8_t {
  // A board from k about the task arrived within tau: the thesis as printed. A peer that
  // left the task still counts until tau after its last board about it.
  window,
  // As window, and k's latest board heard still shows the task: a peer that left the
  // task stops counting as soon as its next board arrives.
  latest_board,
};

const char* phi_from_name(PhiFrom v);
const char* reset_name(ResetRule v);
const char* divisor_name(ProgressDivisor v);
const char* claims_name(ClaimRule v);

// The four readings together.
struct Readings {
  PhiFrom phi_from = PhiFrom::set;
  ResetRule reset = ResetRule::per_set;
  ProgressDivisor divisor = ProgressDivisor::one_plus_gamma;
  ClaimRule claims = ClaimRule::latest_board;
  // The formulas as printed in 3.2.2 and 5.3.2.
  static constexpr Readings thesis() {
    return {PhiFrom::task, ResetRule::once_per_peer, ProgressDivisor::max_one_gamma,
            ClaimRule::window};
  }
  // The reading fitted to figure 7.8 (the defaults).
  static constexpr Readings refined() { return {}; }
};

struct AllianceParams {
  std::vector<SetParams> sets;  // index = set id - 1
  std::vector<PeerRate> delta_slow_by_peer;
  std::vector<std::vector<double>> class_weights;  // [class][position]; missing = 1
  double tau_s = 5;
  double rho_s = 1;
  double update_period_s = 0.1;
  AcquiesceRule acquiesce = AcquiesceRule::later_claims;
  Readings readings;
  // Post the 8-bit impatience/acquiescence levels on the board (telemetry).
  bool post_levels = true;
  // Run only the updates at which something can happen (controller.hpp, "Event-driven
  // updates"): exact, the same results and traces as false (every update run, the
  // reference). Used only where the Comms and the Sensors can notify (else ignored).
  bool event_driven = true;
  // An active robot whose medium versions its claims (Comms::claims_version: the MAC)
  // skips an update's claims reading when the claims are unchanged since its last
  // reading and the reading can change nothing (no new peer to count, and acquiescence
  // gave no the last time in the same regime): exact, the same results and traces as
  // false (every update reads). Not used on the event-driven path.
  bool reuse_claims = true;

  const SetParams& set(SetId s) const { return sets[static_cast<std::size_t>(s) - 1]; }
  double weight(int cls, int position) const;
  double delta_slow_for(SetId s, RobotId peer) const;
};

}  // namespace gremlins::behavior
