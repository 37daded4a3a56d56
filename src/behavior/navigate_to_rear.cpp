#include "behavior/navigate_to_rear.hpp"

#include <cmath>
#include <numbers>

namespace gremlins::behavior {

void NavigateToRear::start() {
  pass_ = 0;
  replans_ = 0;
  backing_ = false;
  aside_ = 0;
  plan();
}

void NavigateToRear::plan() {
  ++pass_;
  legs_.clear();
  k_ = 0;
  const auto est = x_.sense.leader_estimate();
  if (!est) {
    fail();
    return;
  }
  // The side the leader was seen from (determine-relative-position), else the robot's.
  const int side = x_.mem.side == kPort ? 1 : x_.mem.side == kStarboard ? -1 : 0;
  legs_ = rear_route(*est, x_.p.standoff_m, x_.p.side_clearance_m, side);
  next();
}

void NavigateToRear::next() {
  while (k_ < legs_.size() && std::abs(legs_[k_].amount) < 1e-4) ++k_;
  if (k_ == legs_.size() && pass_ < x_.p.nav_passes) {
    plan();
    return;
  }
  if (k_ == legs_.size()) {
    // Figure 5.9 (c)-(d): the leader lights its fine docking LED before the approach
    // starts (5.3.1: "the only LED actively emitting ... is the fine docking LED"), so
    // the set completes once the request has gone on the air.
    x_.act.request(x_.mem.partner, MissionRequest::fine_led, 0);
    after_sent([this] { complete(); });
    return;
  }
  const Leg l = legs_[k_++];
  if (l.turn) {
    x_.act.turn(l.amount);
  } else {
    x_.act.drive(l.amount);
  }
}

void NavigateToRear::motion_done() {
  if (backing_ && x_.p.nav_sidestep_m > 0 && aside_ == 0) aside_ = 3;
  if (backing_ && aside_ > 0) {
    // Step aside: a quarter turn, the step, the quarter turn back.
    const double q = (replans_ % 2 == 1 ? 1.0 : -1.0) * std::numbers::pi / 2;
    switch (aside_--) {
      case 3:
        return x_.act.turn(q);
      case 2:
        return x_.act.drive(x_.p.nav_sidestep_m);
      default:
        return x_.act.turn(-q);
    }
  }
  if (backing_) {
    backing_ = false;
    pass_ = 0;  // a fresh plan, with all its passes
    plan();
    return;
  }
  next();
}

void NavigateToRear::contact() {
  x_.act.halt();
  if (backing_ && aside_ > 0) {
    // Touched something while stepping aside: plan from here.
    aside_ = 0;
    backing_ = false;
    pass_ = 0;
    plan();
    return;
  }
  if (!backing_ && replans_ < x_.p.nav_contact_replans) {
    ++replans_;
    backing_ = true;
    aside_ = 0;
    x_.act.drive(-x_.p.contact_back_m);
    return;
  }
  x_.act.request(x_.mem.partner, MissionRequest::abort, 0);
  fail();
}

}  // namespace gremlins::behavior
