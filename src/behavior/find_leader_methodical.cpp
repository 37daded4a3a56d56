#include "behavior/find_leader_methodical.hpp"

#include <cmath>
#include <numbers>

namespace gremlins::behavior {

void FindLeaderMethodical::start() {
  x_.sense.receivers();  // reset the latch
  in_turn_ = 0;
  jams_ = 0;
  step_ = Step::turning;
  after(x_.p.poll_s, [this] { look(); });
}

void FindLeaderMethodical::look() {
  if (x_.sense.receivers() != 0) {
    x_.act.halt();
    x_.mem.found = true;
    complete();
    return;
  }
  const int steps = static_cast<int>(std::ceil(2 * std::numbers::pi / x_.p.spin_step_rad));
  if (in_turn_ >= steps) {
    ++spins_;
    ++legs_;
    in_turn_ = 0;
    step_ = Step::leg;
    x_.act.drive(x_.p.search_leg_m);
    return;
  }
  ++in_turn_;
  step_ = Step::turning;
  x_.act.turn(x_.p.spin_step_rad);
}

void FindLeaderMethodical::motion_done() {
  if (step_ == Step::back) return escape();
  if (step_ == Step::escape) in_turn_ = 0;
  if (step_ == Step::leg) jams_ = 0;
  after(x_.p.poll_s, [this] { look(); });
}

void FindLeaderMethodical::escape() {
  x_.act.halt();
  step_ = Step::escape;
  // Right at the boundary (5.3.1); after contacts as jam_turn_sign says (right first).
  const double sign = jams_ == 0 ? -1.0 : -jam_turn_sign(jams_);
  x_.act.turn(sign * std::numbers::pi / 2);
}

void FindLeaderMethodical::contact() {
  x_.act.halt();
  if (step_ == Step::back) return escape();  // backed into something: turn from here
  step_ = Step::back;
  x_.act.drive(jam_back_m(++jams_, x_.p.contact_back_m));
}

void FindLeaderMethodical::boundary() {
  if (step_ == Step::leg) {
    jams_ = 0;
    escape();
  }
}

}  // namespace gremlins::behavior
