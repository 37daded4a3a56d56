#include "behavior/leader.hpp"

#include <algorithm>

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
  // A claim can be a takeover only once an observer that heard the partner's claim could
  // have grown impatient with it: theta / delta_slow of the class's entry set (at least
  // tau). An earlier claim comes from a robot that had not heard the partner yet.
  const Controller& c = controller();
  double window_s = c.params().tau_s;
  if (c.table().class_count() > 0) {
    const SetParams& e = c.params().set(c.table().class_spec(0).sets.front());
    if (e.delta_slow > 0) window_s = std::max(window_s, e.theta / e.delta_slow);
  }
  const des::Time tie = des::Time::from_seconds(window_s);
  if (what == MissionRequest::partner_found && now - served_since_ > tie) {
    // A takeover: the newcomer is served from now on, and the old partner told to yield.
    x_.act.request(partner_, MissionRequest::busy, 0);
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
