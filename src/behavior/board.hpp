#pragma once
// What one robot tells its teammates (thesis section 5.4.1, figure 5.16): ALLIANCE's
// broadcast "report on its activities". The behaviour layer's own view of a sign-board;
// a medium (comms.hpp) carries it, over the MAC or an ideal broadcast.
//
// Fields the model reads (always sent):
//   active_set  id of the active behaviour set, 1..255; 0 = idle.
//   completed   bit n set: the robot has completed the (n+1)-th set of the class of its
//               active set in the current task instance (progression, 5.3.2). Cleared
//               when the robot leaves the class. Classes hold at most 8 sets.
//   instance    which occurrence of the task the active set belongs to (in the mission:
//               the docking leader's id). Observers count a peer's reassurances once per
//               (peer, set, instance). 0 when the task has one instance only.
// Posted levels (optional telemetry, never read by the model; figure 5.16), 8-bit:
//   impatience    128 x the highest motivation among the robot's inactive sets over
//                 its threshold (128 = at threshold), saturating at 255.
//   acquiescence  128 x the time in the active set over its psi (128 = ready to yield to
//                 an impatient peer), saturating at 255; 0 when idle.

#include <cstdint>

namespace gremlins::behavior {

using RobotId = std::uint16_t;
using SetId = std::uint8_t;  // 0 = idle

inline constexpr SetId kIdle = 0;
inline constexpr int kMaxClassSets = 8;
inline constexpr int kMaxSets = 255;
// The 8-bit level that stands for "at threshold" (figure 5.16: a threshold of 128).
inline constexpr int kLevelAtThreshold = 128;

struct Board {
  SetId active_set = kIdle;
  std::uint8_t completed = 0;
  std::uint16_t instance = 0;
  std::uint8_t impatience = 0;
  std::uint8_t acquiescence = 0;
  friend bool operator==(const Board&, const Board&) = default;
};

// True if the fields the model reads differ (levels are telemetry only).
inline bool model_fields_differ(const Board& a, const Board& b) {
  return a.active_set != b.active_set || a.completed != b.completed || a.instance != b.instance;
}

// An 8-bit level: 128 x ratio, clamped to [0, 255].
inline std::uint8_t level_of(double ratio) {
  const double v = ratio * kLevelAtThreshold;
  if (!(v > 0)) return 0;
  if (v >= 255) return 255;
  return static_cast<std::uint8_t>(v);
}

}  // namespace gremlins::behavior
