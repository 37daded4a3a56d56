#pragma once
// The 2-D docking world of the Gremlin mission: rigid footprints moving in closed-form
// segments (world/motion_segment.hpp) in the arena of thesis 7.1, contacts with walls, the
// first riser and other robots, the optical array's geometric visibility, the docking
// plates, and coupled chains. Plain geometry: no kernel, no randomness. Times are seconds
// as doubles; the caller converts them to kernel time and schedules the predicted events
// (docs/world.md, "Using the world from the kernel").
//
// Contract of the event prediction. next_motion_event(id, t) returns the first time after
// t at which, with every body keeping its current segment, (a) one of the chain's
// footprints comes within contact_slop of a wall or a robot outside the chain ("contact"),
// (b) a front-plate or stair switch of the chain opens or closes ("switches"), or (c) a
// footprint enters or leaves the boundary zone ("boundary"); next_optical_event(id, t)
// returns the first change of the visibility of a receiver the body listens to ("optics").
// Without a change within horizon_s while something relevant moves, the result is a
// "horizon" event at t + horizon_s (re-predict then); it is "none" at +infinity only while
// the whole world is at rest (and, for optics, while no LED is on or the body listens to
// nothing). When the world leaves rest or its first LED comes on, the next affected_by()
// lists every body. Optical predictions cover only the receivers the body listens to
// (set_listening(); all four by default): a change of an unlistened receiver is no event.
// Whenever a body's segment, LEDs or coupling change, the predictions of the bodies
// returned by affected_by() are stale and must be recomputed: that is the only coupling
// between robots, so a command costs a few neighbours' predictions, not N.
//
// Contact model (a simplification, docs/world.md): a body that reaches contact stops
// (stop()), with no sliding, pushing or rebound; it stays stopped, pressing, until the
// next command. A command that drives into the touching obstacle produces a contact event
// immediately. Chains are rigid: a coupled robot moves with the root of its chain, and a
// contact of any member stops the whole chain.
//
// The definitions: world.cpp (bodies, segments, LEDs, chains, docking), world_sensors.cpp,
// world_motion_prediction.cpp, world_optical_prediction.cpp and world_affected.cpp.

#include <cstdint>
#include <limits>
#include <vector>

#include "world/arena.hpp"
#include "world/docking.hpp"
#include "world/footprint.hpp"
#include "world/motion_segment.hpp"
#include "world/optics.hpp"
#include "world/spatial_grid.hpp"
#include "world/world_params.hpp"

namespace gremlins::world {

enum class WorldEventKind : std::uint8_t { none, contact, switches, boundary, optics, horizon };
const char* to_string(WorldEventKind k);

struct WorldEvent {
  double t = std::numeric_limits<double>::infinity();       // first time in the new state
  double before = std::numeric_limits<double>::infinity();  // last time in the old state
  WorldEventKind kind = WorldEventKind::none;
};

// The bumper switches of one robot (thesis 6.2.2 front plate, 6.3.1 base-tier stair switch).
struct Bumpers {
  bool front_left = false;
  bool front_right = false;
  bool stair = false;
};

// Work counters of the predictions (for benchmarks and tests of their cost).
struct PredictionStats {
  std::int64_t motion_predictions = 0;
  std::int64_t motion_evaluations = 0;  // evaluations of the motion margins
  std::int64_t optical_predictions = 0;
  std::int64_t optical_evaluations = 0;  // evaluations of the listened receivers' margins
};

class World {
 public:
  World(WorldParams p, int robots);
  const WorldParams& params() const { return p_; }
  const Arena& arena() const { return arena_; }
  const Footprint& footprint() const { return fp_; }
  const OpticalArray& optics() const { return optics_; }
  int size() const { return static_cast<int>(bodies_.size()); }

  // Puts an uncoupled body at rest at `pose` at time t.
  void place(int id, const Pose& pose, double t);
  // From time t the chain of `id` follows (v, omega) (see motion_segment.hpp). Returns
  // false, leaving the chain stopped and blocked (pressing, its wheels stalled), when the
  // chain was stopped by a contact at this same instant t and the new motion drives deeper
  // into that contact: the contact was reported at t already, nothing can have moved since,
  // and reporting it again would answer every such command with another contact at the
  // same instant (a loop in zero simulated time). A motion that leaves the contact, or the
  // same command at any later time, is accepted.
  bool set_motion(int id, double t, double v, double omega);
  // Stops the chain of `id` at its pose at time t (a contact); blocked() is then true
  // until the next accepted set_motion.
  void stop(int id, double t);
  bool blocked(int id) const { return bodies_[bodies_[id].root].blocked; }
  Pose pose(int id, double t) const;
  const MotionSegment& segment(int id) const { return bodies_[bodies_[id].root].seg; }
  void set_leds(int id, LedState s);
  LedState leds(int id) const { return bodies_[id].leds; }
  // The receivers (bit r = receiver r, as visible()) whose changes next_optical_event(id)
  // predicts; default all four. A robot searching the leader listens to one receiver, one
  // in docking-approach to its front receiver. Changing it makes id's own optical
  // prediction stale (only id's).
  void set_listening(int id, std::uint8_t receiver_mask) {
    bodies_[id].listen = receiver_mask & 0x0f;
  }
  std::uint8_t listening(int id) const { return bodies_[id].listen; }

  // Sensors at time t (geometry only; noise and latching are robot::IrLatch's).
  Bumpers bumpers(int id, double t) const;
  bool in_boundary_zone(int id, double t) const;
  // Bit r set iff receiver r detects an active LED of some robot.
  std::uint8_t visible(int id, double t) const;
  // The visibility margin of receiver r (see optics.hpp); > 0 iff it detects something.
  double receiver_margin(int id, int r, double t) const;
  // Whether receiver r of `id` detects LED source `led` (0..15, or -1 for the fine LED)
  // of `emitter`, ignoring whether that LED is switched on.
  bool sees(int id, int r, int emitter, int led, double t) const;

  WorldEvent next_motion_event(int id, double t);
  const PredictionStats& stats() const { return stats_; }
  WorldEvent next_optical_event(int id, double t);
  // Bodies (ascending, `id`'s chain included) whose predictions change with `id`'s: the
  // union of the two lists of the overload below.
  void affected_by(int id, double t, std::vector<int>& out);
  // The same split by prediction (both ascending): `motion` the bodies whose
  // next_motion_event is stale (within contact reach of id's chain over the horizon),
  // `optics` those whose next_optical_event is (id's chain, and listeners within optical
  // reach when id emits, emitted since the last call, or may cut a line of sight to an
  // emitter near them).
  void affected_by(int id, double t, std::vector<int>& motion, std::vector<int>& optics);

  // Docking (thesis 6.2.2, 5.3.1 perform-dock).
  Alignment alignment(int follower, int leader, double t) const;
  // If aligned, couples `follower` (and its chain) behind `leader`: the taper centres it
  // on the leader's centre line at the docked pitch, and from then on it moves with the
  // leader's chain. Returns the alignment; nothing changes when it is not aligned.
  Alignment couple(int follower, int leader, double t);
  // Splits the chain at `id`: `id` and the members coupled behind it become a chain of
  // their own, at rest.
  void decouple(int id, double t);
  int root(int id) const { return bodies_[id].root; }
  // The chain of a root, front to rear.
  const std::vector<int>& chain(int root_id) const { return bodies_[root_id].chain; }

 private:
  struct Body {
    MotionSegment seg{};  // of the root only
    int root = 0;
    Pose offset{};  // in the root's frame
    LedState leds{};
    std::uint8_t listen = 0x0f;
    bool blocked = false;
    double stopped_at = -1;           // time of the last stop() (roots)
    bool lit_since_affected = false;  // emitted at some time since the last affected_by
    // Largest |v| and |omega| of the segments replaced since the last affected_by (roots).
    double prev_v = 0, prev_w = 0;
    std::vector<int> chain;  // of a root: its members, front to rear (itself first)
    // The last pose computed, at memo_t, valid while memo_epoch == epoch_.
    mutable Pose memo{};
    mutable double memo_t = std::numeric_limits<double>::quiet_NaN();
    mutable std::uint64_t memo_epoch = 0;
  };

  void set_segment(int root_id, const MotionSegment& seg);
  double speed_bound(int id) const;
  // Speed bounds of the body's centre and of its ring of optical elements [m/s].
  double centre_speed(int id) const;
  double ring_speed(int id) const;
  double turn_rate(int id) const { return std::abs(bodies_[bodies_[id].root].seg.omega); }
  void anchor_chain(int root_id, double t);
  void rebin(double t);
  double reach(double t, double t_end) const;
  void neighbours(int id, double t, double radius, std::vector<int>& out);
  bool dark_and_far(std::size_t nc, double range, double rad, double rho, double horizon) const;
  double switch_value(Vec2 p, int self, const std::vector<int>& others,
                      const std::vector<Pose>& poses) const;

  WorldParams p_;
  Arena arena_;
  Footprint fp_;
  OpticalArray optics_;
  SpatialGrid grid_;
  std::vector<Body> bodies_;
  std::vector<int> emitters_;  // bodies with an LED on, ascending
  int moving_roots_ = 0;       // roots whose segment moves
  // Set when the world leaves rest or its first LED comes on: the next affected_by lists
  // every body, since any prediction may have been "none".
  bool wake_all_ = false;
  PredictionStats stats_;
  // Advanced by every change of a segment or a chain: a memoised pose from an older epoch
  // is stale.
  std::uint64_t epoch_ = 1;
  double last_rebin_ = 0;
  double vcap_ = 0;
  // Scratch buffers of the predictions.
  std::vector<int> cand_, tmp_, near_, emit_, occ_, aff2_;
  std::vector<double> f0_, f1_, fm_, safe_, flo_;
  std::vector<int> all_, merged_;
  std::vector<Pose> poses_;
  std::vector<Quad> quads_;
  std::vector<double> speed_;
  std::vector<Frame> frames_;
  std::vector<int> aff_emit_;  // affected_by: emitters outside the chain
  std::vector<Vec2> chain_p_, emit_p_;
  std::vector<double> chain_b_, emit_s_;
};

}  // namespace gremlins::world
