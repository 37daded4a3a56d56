#pragma once
// What the mission's behaviour sets command (thesis 5.3.1, 6.2, 6.3.3): motion primitives
// of the differential drive measured by the wheel encoders, the LED quadrants and the fine
// docking LED, addressed requests to another robot, and the docking mechanism. Each
// primitive ends with an event the assembly delivers to the active set
// (mission_set.hpp): motion_done, contact (the footprint touched something; the drive
// stops), boundary (the footprint entered the boundary zone), dock_result.

#include <cstdint>

#include "behavior/board.hpp"

namespace gremlins::behavior {

// Addressed requests (thesis 5.3.1): switch the leader's quadrants to the mask `arg`
// (determine-relative-position), "partner found", "I will dock", light the fine rear LED
// and darken the quadrants (navigate-to-rear step 4), "attempt over" (relight all), and the
// leader's answers "busy" (it serves another partner) and "accept" (it serves this robot;
// both only with sets.leader_arbitrates: leader.hpp).
enum class MissionRequest : std::uint8_t {
  quadrants,
  partner_found,
  will_dock,
  fine_led,
  abort,
  busy,
  accept
};
const char* request_name(MissionRequest r);

class MissionActuators {
 public:
  virtual ~MissionActuators() = default;
  // Straight by distance_m (< 0: reverse) at the drive duty; motion_done when the
  // encoders have measured it.
  virtual void drive(double distance_m) = 0;
  // In place by angle_rad (> 0 counter-clockwise); motion_done when measured.
  virtual void turn(double angle_rad) = 0;
  // Straight ahead until halt() or a contact.
  virtual void forward() = 0;
  virtual void halt() = 0;
  virtual void set_leds(std::uint8_t quadrants, bool fine) = 0;
  virtual void request(RobotId to, MissionRequest what, int arg) = 0;
  // Raise the lift, lower the front plate over `leader`'s rear plate and drive the
  // coupling screw; dock_result(ok) when done (ok = coupled).
  virtual void perform_dock(RobotId leader) = 0;
};

}  // namespace gremlins::behavior
