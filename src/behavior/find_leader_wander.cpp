#include "behavior/find_leader_wander.hpp"

namespace gremlins::behavior {

namespace {
constexpr double kGoldenAngleRad = 2.39996;
}

void FindLeaderWander::start() {
  x_.sense.receivers();
  turning_ = false;
  backing_ = false;
  jams_ = 0;
  x_.act.drive(x_.p.wander_leg_m);
  after(x_.p.poll_s, [this] { poll(); });
}

void FindLeaderWander::stop() {
  x_.act.halt();
}

void FindLeaderWander::poll() {
  if (x_.sense.receivers() != 0) {
    x_.act.halt();
    x_.mem.found = true;
    complete();
    return;
  }
  after(x_.p.poll_s, [this] { poll(); });
}

void FindLeaderWander::change_direction() {
  x_.act.halt();
  turning_ = true;
  x_.act.turn((jams_ == 0 ? 1.0 : jam_turn_sign(jams_)) * kGoldenAngleRad);
}

void FindLeaderWander::motion_done() {
  if (backing_) {
    backing_ = false;
    change_direction();
  } else if (turning_) {
    turning_ = false;
    x_.act.drive(x_.p.wander_leg_m);
  } else {
    jams_ = 0;  // a whole leg
    change_direction();
  }
}

void FindLeaderWander::contact() {
  x_.act.halt();
  if (backing_) {  // backed into something: turn from here
    backing_ = false;
    return change_direction();
  }
  turning_ = false;
  backing_ = true;
  x_.act.drive(jam_back_m(++jams_, x_.p.contact_back_m));
}

void FindLeaderWander::boundary() {
  if (!turning_ && !backing_) change_direction();
}

}  // namespace gremlins::behavior
