#pragma once
// Geometry of the optical array (thesis 6.3.3, figures 6.17-6.20; parameters in
// world_params.hpp). An emitter is an LED of another robot; a receiver is one of the four
// IR modules. The detection model of the 38 kHz link is geometric:
//
//   visible(E -> R) <=> |R - E| <= range  and  R in the LED's emission cone
//                       and E in the receiver's reception cone
//                       and the segment E-R misses every other footprint
//
// and the world predicts the times at which that predicate changes from the signed margin
//
//   m = min(range - |d|, d.n1, d.n2, -d.n3, -d.n4, occlusion clearances),   d = R - E,
//
// where n1, n2 are the inward normals of the emission cone's edges and n3, n4 those of the
// reception cone (both half-angles below 90 degrees), and each clearance is the signed
// distance between the segment and an occluding footprint. visible <=> m > 0. World's
// predictions use the cone terms in the equivalent angular form of world/centre_cone.hpp,
// whose rates follow the bodies' turn rates (docs/world.md, "Next-event prediction").

#include <array>
#include <cstdint>

#include "world/geometry.hpp"
#include "world/world_params.hpp"

namespace gremlins::world {

enum class Quadrant : std::uint8_t { front = 0, rear = 1, port = 2, starboard = 3 };
enum class ReceiverId : std::uint8_t { front = 0, rear = 1, port = 2, starboard = 3 };
inline constexpr int kLeds = 16;
inline constexpr int kReceivers = 4;

// What a robot's array emits: a bit per quadrant (1 << Quadrant) and the fine docking LED.
struct LedState {
  std::uint8_t quadrants = 0;
  bool fine = false;
  bool any() const { return quadrants != 0 || fine; }
  static std::uint8_t bit(Quadrant q) {
    return static_cast<std::uint8_t>(1u << static_cast<int>(q));
  }
};

// An LED or receiver in its body's frame: position, axis angle, cone half-angle [rad].
struct OpticalElement {
  Vec2 p;
  double axis = 0;
  double half_angle = 0;
  double range = 0;  // emitters only
  // Inward unit normals of the cone's two edges, in the body frame.
  Vec2 n1{}, n2{};
};

// An element at p (body frame) with the given axis and half-angle [rad], and its normals.
OpticalElement element(Vec2 p, double axis, double half_angle, double range = 0);

class OpticalArray {
 public:
  explicit OpticalArray(OpticsParams p = {});
  const OpticsParams& params() const { return p_; }
  // LED j (0..15) of the ring, and the quadrant it belongs to.
  const OpticalElement& led(int j) const { return leds_[j]; }
  static Quadrant quadrant_of(int led);
  const OpticalElement& fine_led() const { return fine_; }
  const OpticalElement& receiver(int r) const { return receivers_[r]; }
  double max_range() const;

  // Geometric margin (metres; > 0 iff inside both cones and in range; occlusion excluded)
  // of emitter `e` on a body at `ep` towards receiver `r` on a body at `rp`.
  static double cone_margin(const OpticalElement& e, const Pose& ep, const OpticalElement& r,
                            const Pose& rp);
  // The same with the bodies' rotations evaluated once.
  static double cone_margin(const OpticalElement& e, const Frame& ef, const OpticalElement& r,
                            const Frame& rf);

 private:
  OpticsParams p_;
  std::array<OpticalElement, kLeds> leds_;
  OpticalElement fine_;
  std::array<OpticalElement, kReceivers> receivers_;
};

}  // namespace gremlins::world
