#include "behavior/navigate_to_rear.hpp"

#include <cmath>
#include <numbers>

namespace gremlins::behavior {

namespace {

double wrap(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

}  // namespace

void NavigateToRear::start() {
  pass_ = 0;
  replans_ = 0;
  backing_ = false;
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
  // Leader frame L: origin at the leader's centre, x along its heading. The robot's own
  // frame (dead reckoning) starts at the origin with heading 0.
  const double c = std::cos(est->theta), s = std::sin(est->theta);
  auto to_robot = [&](double lx, double ly) {
    return std::pair{est->x + c * lx - s * ly, est->y + s * lx + c * ly};
  };
  // The robot in L.
  const double rx = -(c * est->x + s * est->y), ry = -(-s * est->x + c * est->y);
  const double back = -x_.p.standoff_m, clear = x_.p.side_clearance_m;
  double side = ry >= 0 ? 1.0 : -1.0;
  if (x_.mem.side == kPort) side = 1.0;
  if (x_.mem.side == kStarboard) side = -1.0;
  std::vector<std::pair<double, double>> pts;
  if (rx > back + 0.05) {
    if (std::abs(ry) < clear) pts.push_back(to_robot(std::max(rx, back), side * clear));
    pts.push_back(to_robot(back, side * clear));
  }
  pts.push_back(to_robot(back, 0));
  double px = 0, py = 0, heading = 0;
  for (const auto& [wx, wy] : pts) {
    const double dx = wx - px, dy = wy - py, d = std::hypot(dx, dy);
    if (d < 1e-3) continue;
    const double bearing = std::atan2(dy, dx);
    legs_.push_back({true, wrap(bearing - heading)});
    legs_.push_back({false, d});
    heading = bearing;
    px = wx;
    py = wy;
  }
  legs_.push_back({true, wrap(est->theta - heading)});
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
  if (!backing_ && replans_ < x_.p.nav_contact_replans) {
    ++replans_;
    backing_ = true;
    x_.act.drive(-x_.p.contact_back_m);
    return;
  }
  x_.act.request(x_.mem.partner, MissionRequest::abort, 0);
  fail();
}

}  // namespace gremlins::behavior
