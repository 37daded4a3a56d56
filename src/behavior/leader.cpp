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

void Leader::serve(RobotId r) {
  serving_ = true;
  partner_ = r;
  served_since_ = x_.sim.now();
  told_busy_.clear();
  x_.act.request(r, MissionRequest::accept, 0);
}

void Leader::tell_busy(RobotId r) {
  // Once per robot and partner: the leader's own requests leave one per data slot, and a
  // queue of repeated answers would hold back the partner's "accept".
  if (std::find(told_busy_.begin(), told_busy_.end(), r) != told_busy_.end()) return;
  told_busy_.push_back(r);
  x_.act.request(r, MissionRequest::busy, 0);
}

bool Leader::admit(RobotId from, MissionRequest what) {
  if (what == MissionRequest::busy || what == MissionRequest::accept) return false;
  if (!serving_) {
    // Only "partner found" claims the leader: a quadrant request still on its way from a
    // robot that was refused must not.
    if (what != MissionRequest::partner_found) return false;
    serve(from);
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
  if (what == MissionRequest::partner_found &&
      x_.sim.now() - served_since_ > des::Time::from_seconds(window_s)) {
    // A takeover: the newcomer is served from now on, and the old partner told to yield.
    const RobotId old = partner_;
    serve(from);
    tell_busy(old);
    x_.mem.request_mask = kAllQuadrants;
    x_.act.set_leds(kAllQuadrants, false);
    return false;
  }
  tell_busy(from);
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
    case MissionRequest::accept:
      break;
  }
}

}  // namespace gremlins::behavior
