#include "behavior/motivation.hpp"

#include <algorithm>
#include <limits>

namespace gremlins::behavior {

const char* reason_name(RateReason r) {
  switch (r) {
    case RateReason::fast:
      return "fast";
    case RateReason::slow:
      return "slow";
    case RateReason::reset:
      return "reset";
    case RateReason::suppressed:
      return "suppressed";
    case RateReason::inapplicable:
      return "inapplicable";
    case RateReason::acquiesced:
      return "acquiesced";
    case RateReason::ordered:
      return "ordered";
    case RateReason::active:
      return "active";
  }
  return "?";
}

const char* phi_from_name(PhiFrom v) {
  return v == PhiFrom::task ? "task" : "set";
}
const char* reset_name(ResetRule v) {
  return v == ResetRule::once_per_peer ? "once_per_peer" : "per_set";
}
const char* divisor_name(ProgressDivisor v) {
  return v == ProgressDivisor::max_one_gamma ? "max_one_gamma" : "one_plus_gamma";
}
const char* claims_name(ClaimRule v) {
  return v == ClaimRule::window ? "window" : "latest_board";
}

double AllianceParams::weight(int cls, int position) const {
  if (cls < 0 || static_cast<std::size_t>(cls) >= class_weights.size()) return 1.0;
  const auto& w = class_weights[static_cast<std::size_t>(cls)];
  return static_cast<std::size_t>(position) < w.size() ? w[static_cast<std::size_t>(position)]
                                                       : 1.0;
}

double AllianceParams::delta_slow_for(SetId s, RobotId peer) const {
  for (const auto& r : delta_slow_by_peer)
    if (r.peer == peer && (r.set == kIdle || r.set == s)) return r.delta_slow;
  return set(s).delta_slow;
}

double gamma_eff(const AllianceParams& p, int cls, std::uint8_t completed) {
  // one_plus_gamma sums from 1 (the order the sum has always been taken in).
  const bool plus = p.readings.divisor == ProgressDivisor::one_plus_gamma;
  double g = plus ? 1.0 : 0.0;
  for (int n = 0; completed != 0; ++n, completed >>= 1)
    if (completed & 1u) g += p.weight(cls, n);
  return plus ? g : std::max(1.0, g);
}

Impatience impatience(const AllianceParams& p, const TaskTable& table, SetId entry,
                      std::span<const PeerClaim> claims, des::Time now) {
  const SetParams& sp = p.set(entry);
  const des::Time patient_since = now - des::Time::from_seconds(sp.phi_s);
  const int cls = table.class_of(entry);
  Impatience out{sp.delta_fast, RateReason::fast, 0};
  double best = std::numeric_limits<double>::infinity();
  for (const auto& c : claims) {
    const des::Time since =
        p.readings.phi_from == PhiFrom::task ? c.task_first_heard : c.first_heard;
    if (since <= patient_since) continue;
    const double r = p.delta_slow_for(entry, c.peer) / gamma_eff(p, cls, c.completed);
    if (r < best) {
      best = r;
      out = {r, RateReason::slow, c.peer};
    }
  }
  return out;
}

AcquiesceRegime acquiescence_regime(const SetParams& s, AcquiesceRule rule, des::Time activated,
                                    des::Time now) {
  const des::Time in_set = now - activated;
  if (in_set > des::Time::from_seconds(s.lambda_s)) return AcquiesceRegime::lambda;
  if (in_set <= des::Time::from_seconds(s.psi_s) || rule == AcquiesceRule::lambda_only)
    return AcquiesceRegime::quiet;
  return AcquiesceRegime::claims;
}

GiveUp acquiescence(const SetParams& s, AcquiesceRule rule, RobotId self, des::Time activated,
                    des::Time task_entered, des::Time tie_window, std::span<const PeerClaim> claims,
                    des::Time now) {
  switch (acquiescence_regime(s, rule, activated, now)) {
    case AcquiesceRegime::lambda:
      return GiveUp::lambda;
    case AcquiesceRegime::quiet:
      return GiveUp::no;
    case AcquiesceRegime::claims:
      break;
  }
  for (const auto& c : claims) {
    if (rule == AcquiesceRule::any_claim) return GiveUp::psi;
    if (c.first_heard > task_entered + tie_window) return GiveUp::psi;
    if (c.first_heard > task_entered && c.peer < self) return GiveUp::psi;
  }
  return GiveUp::no;
}

SetId choose_activation(std::span<const double> m, const AllianceParams& p,
                        std::span<const SetId> candidates) {
  SetId best = kIdle;
  double best_ratio = 0;
  for (const SetId s : candidates) {
    const double ratio = m[s] / p.set(s).theta;
    if (ratio < 1.0) continue;
    if (best == kIdle || ratio > best_ratio || (ratio == best_ratio && s < best)) {
      best = s;
      best_ratio = ratio;
    }
  }
  return best;
}

}  // namespace gremlins::behavior
