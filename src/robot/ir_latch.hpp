#pragma once
// The CPLD detection latch of the optical array (thesis 6.3.3, figure 6.18): "When an
// infrared receiver module detects the emissions from another nearby Gremlin robot the
// CPLD stores a record of the detection and notifies the microcontroller ... [which] can
// query the CPLD regarding any recent detections [and] reset the detection history".
//
// One bit per receiver (front, rear, port, starboard). The geometry (world::World) says
// when a receiver can see an active LED; this class adds the receiver module's noise and
// the latch:
// - While a receiver sees an LED, each detection interval (detection_interval_s) detects
//   it with probability 1 - miss_probability; the first detection after the beam appears
//   (or after a reset while it is still there) sets the bit, so the delay is a geometric
//   number of intervals, sampled once per onset, not stepped.
// - False detections (ambient light, reflections) set a receiver's bit as a Poisson
//   process of rate false_rate_per_s, whatever it sees.
// - query() returns the bits set so far; reset() clears them. A bit stays set until reset.
// The caller tells the latch of visibility changes (from world events), asks
// next_set_time() for the next time a bit will be set (to schedule the CPLD's interrupt)
// and advances it with advance_to().

#include <array>
#include <cstdint>
#include <limits>

#include "des/random_streams.hpp"

namespace gremlins::robot {

struct IrNoiseParams {
  double detection_interval_s = 1e-3;  // one IR burst decision of a 38 kHz module (assumption)
  double miss_probability = 0.1;       // per interval while visible (assumption)
  double false_rate_per_s = 0.0;       // per receiver; the thesis reports none (assumption)
};

class IrLatch {
 public:
  static constexpr int kReceivers = 4;
  IrLatch(IrNoiseParams p, des::Engine rng, double t0 = 0);
  // Receiver r starts (true) or stops (false) seeing an active LED at time t.
  void set_visible(double t, int r, bool visible);
  // Applies every detection up to and including time t.
  void advance_to(double t);
  // The latched bits (1 << r) at time t.
  std::uint8_t query(double t);
  // Clears the latch at time t.
  void reset(double t);
  // The earliest pending detection (true or false) that will set a bit not yet set.
  double next_set_time() const;
  bool visible(int r) const { return visible_[r]; }

 private:
  double sample_detection(double t);
  double sample_false(double t);

  IrNoiseParams p_;
  des::Engine rng_;
  double now_;
  std::uint8_t bits_ = 0;
  std::array<bool, kReceivers> visible_{};
  std::array<double, kReceivers> pending_;  // next true detection (inf if none)
  std::array<double, kReceivers> false_;    // next false detection
};

}  // namespace gremlins::robot
