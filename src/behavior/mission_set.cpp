#include "behavior/mission_set.hpp"

namespace gremlins::behavior {

const char* request_name(MissionRequest r) {
  switch (r) {
    case MissionRequest::quadrants:
      return "quadrant";
    case MissionRequest::partner_found:
      return "partner_found";
    case MissionRequest::will_dock:
      return "will_dock";
    case MissionRequest::fine_led:
      return "fine_led";
    case MissionRequest::abort:
      return "abort";
    case MissionRequest::busy:
      return "busy";
    case MissionRequest::accept:
      return "accept";
  }
  return "?";
}

void MissionSet::activate(Controller& c) {
  c_ = &c;
  start();
}

void MissionSet::deactivate() {
  if (!c_) return;
  c_ = nullptr;
  x_.sim.cancel(timer_);
  stop();
}

void MissionSet::after(double s, std::function<void()> f) {
  x_.sim.cancel(timer_);
  timer_ = x_.sim.schedule(des::Time::from_seconds(s), [this, f = std::move(f)] {
    if (c_) f();
  });
}

void MissionSet::after_sent(std::function<void()> f) {
  if (x_.sense.requests_sent()) {
    f();
    return;
  }
  after(x_.p.poll_s, [this, f = std::move(f)]() mutable { after_sent(std::move(f)); });
}

void MissionSet::request(RobotId from, MissionRequest what, int) {
  // The docking leader serves another partner: a set of the docking class yields.
  if (what == MissionRequest::busy && from == x_.mem.partner && c_ &&
      c_->table().class_of(id_) >= 0) {
    x_.mem.refused = true;
    fail();
  }
}

void MissionSet::complete() {
  if (c_) c_->complete(id_);
}

void MissionSet::fail() {
  if (c_) c_->fail(id_);
}

}  // namespace gremlins::behavior
