#include "behavior/docking_approach.hpp"

namespace gremlins::behavior {

void DockingApproach::start() {
  moving_ = false;
  lost_s_ = 0;
  x_.sense.receivers();
  after(x_.p.poll_s, [this] { poll(); });
}

void DockingApproach::stop() {
  x_.act.halt();
}

void DockingApproach::poll() {
  if (x_.sense.receivers() & kFront) {
    lost_s_ = 0;
    if (!moving_) {
      moving_ = true;
      x_.act.forward();
    }
  } else if (x_.sense.requests_sent()) {
    // The beam counts as lost only once the fine-LED request has gone on the air.
    lost_s_ += x_.p.poll_s;
    if (lost_s_ >= x_.p.beam_lost_s) {
      x_.act.halt();
      x_.act.request(x_.mem.partner, MissionRequest::abort, 0);
      fail();
      return;
    }
  }
  after(x_.p.poll_s, [this] { poll(); });
}

void DockingApproach::contact() {
  x_.act.halt();
  complete();
}

}  // namespace gremlins::behavior
