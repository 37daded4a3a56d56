#include "behavior/leader.hpp"

namespace gremlins::behavior {

void Leader::start() {
  x_.mem.request_mask = kAllQuadrants;
  x_.act.set_leds(kAllQuadrants, false);
}

void Leader::stop() {
  x_.act.set_leds(0, false);
}

void Leader::request(RobotId, MissionRequest what, int arg) {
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
      break;
  }
}

}  // namespace gremlins::behavior
