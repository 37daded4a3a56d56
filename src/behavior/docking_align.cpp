#include "behavior/docking_align.hpp"

namespace gremlins::behavior {

void DockingAlign::start() {
  tries_ = 0;
  step_ = Step::idle;
  check();
}

void DockingAlign::stop() {
  x_.act.halt();
}

void DockingAlign::check() {
  const BumperState b = x_.sense.bumpers();
  if (b.front_left && b.front_right) {
    complete();
    return;
  }
  if ((!b.front_left && !b.front_right) || tries_ >= x_.p.align_tries) {
    x_.act.request(x_.mem.partner, MissionRequest::abort, 0);
    fail();
    return;
  }
  ++tries_;
  left_ = b.front_left;
  step_ = Step::back;
  x_.act.drive(-x_.p.align_back_m);
}

void DockingAlign::motion_done() {
  if (step_ == Step::back) {
    step_ = Step::turn;
    x_.act.turn(left_ ? x_.p.align_turn_rad : -x_.p.align_turn_rad);
  } else if (step_ == Step::turn) {
    step_ = Step::approach;
    x_.act.forward();
  }
}

void DockingAlign::contact() {
  x_.act.halt();
  if (step_ == Step::approach || step_ == Step::turn) {
    step_ = Step::idle;
    check();
  }
}

}  // namespace gremlins::behavior
