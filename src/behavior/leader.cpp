#include "behavior/leader.hpp"

namespace gremlins::behavior {

void Leader::start() {
  serving_ = false;
  x_.mem.request_mask = kAllQuadrants;
  x_.act.set_leds(kAllQuadrants, false);
}

void Leader::stop() {
  serving_ = false;
  x_.act.set_leds(0, false);
}

bool Leader::admit(RobotId from, MissionRequest what) {
  const des::Time now = x_.sim.now();
  if (what == MissionRequest::busy) return false;
  if (!serving_) {
    // An "attempt over" from a robot that is not served changes nothing; any other
    // request makes its sender the partner (its "partner found" may have been lost).
    if (what == MissionRequest::abort) return false;
    serving_ = true;
    partner_ = from;
    served_since_ = now;
    return true;
  }
  if (from == partner_) {
    if (what == MissionRequest::abort) serving_ = false;
    return true;
  }
  if (what == MissionRequest::abort) return false;
  const des::Time tie = des::Time::from_seconds(controller().params().tau_s);
  if (what == MissionRequest::partner_found && now - served_since_ > tie) {
    // A takeover: the newcomer is served from now on.
    partner_ = from;
    served_since_ = now;
    x_.mem.request_mask = kAllQuadrants;
    x_.act.set_leds(kAllQuadrants, false);
    return false;
  }
  x_.act.request(from, MissionRequest::busy, 0);
  return false;
}

void Leader::request(RobotId from, MissionRequest what, int arg) {
  if (x_.p.leader_arbitrates && !admit(from, what)) return;
  switch (what) {
    case MissionRequest::quadrants:
      x_.mem.request_mask = static_cast<std::uint8_t>(arg & kAllQuadrants);
      x_.act.set_leds(x_.mem.request_mask, false);
      break;
    case MissionRequest::fine_led:
      x_.act.set_leds(0, true);
      break;
    case MissionRequest::abort:
      x_.mem.request_mask = kAllQuadrants;
      x_.act.set_leds(kAllQuadrants, false);
      break;
    case MissionRequest::partner_found:
    case MissionRequest::will_dock:
    case MissionRequest::busy:
      break;
  }
}

}  // namespace gremlins::behavior
