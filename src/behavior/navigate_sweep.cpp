#include "behavior/navigate_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace gremlins::behavior {

namespace {
constexpr double kQuarter = std::numbers::pi / 2;
constexpr double kDeg = std::numbers::pi / 180;
// A face spins at most this far [rad]: an arc that starts at the first poll can need the
// rest of one turn to leave and a whole arc more to be measured.
constexpr double kFaceSpin = 3 * std::numbers::pi;
}  // namespace

void NavigateSweep::start() {
  watching_ = false;
  done_ = nullptr;
  on_end_ = nullptr;
  side_ = x_.mem.side;
  closes_ = 0;
  sweeping_ = false;
  if (side_ != kFront && side_ != kRear && side_ != kPort && side_ != kStarboard) {
    give_up();
    return;
  }
  // (a)-(b): the quadrant the robot is in, faced and crossed at right angles to the line
  // of sight; (c) back to the chord's midpoint.
  light(MissionRequest::quadrants, side_, [this] {
    face(kFront,
         [this] { move(true, right() * kQuarter, [this] { sweep(1, [this] { locate(); }); }); });
  });
}

void NavigateSweep::stop() {
  x_.act.halt();
}

std::optional<RelativePose> NavigateSweep::solve(double chord, double gamma, std::uint8_t side,
                                                 double beta) {
  // Frame: the chord's midpoint M, x along the chord; its ends at (+-chord/2, 0). The
  // leader L = rho (cos g, sin g) sees the chord under 2 beta; that angle falls with rho.
  const double h = chord / 2;
  auto angle = [&](double rho) {
    const double lx = rho * std::cos(gamma), ly = rho * std::sin(gamma);
    const double a1 = std::atan2(-ly, h - lx), a2 = std::atan2(-ly, -h - lx);
    return std::abs(std::remainder(a1 - a2, 2 * std::numbers::pi));
  };
  double lo = 1e-3, hi = 5.0;
  if (chord <= 0 || angle(lo) < 2 * beta || angle(hi) > 2 * beta) return std::nullopt;
  for (int k = 0; k < 60; ++k) {
    const double mid = (lo + hi) / 2;
    (angle(mid) > 2 * beta ? lo : hi) = mid;
  }
  const double rho = (lo + hi) / 2, lx = rho * std::cos(gamma), ly = rho * std::sin(gamma);
  // The lit quadrant's axis points from L to the chord, midway between L->E1 and L->E2.
  const double a1 = std::atan2(-ly, h - lx), a2 = std::atan2(-ly, -h - lx);
  const double axis = a2 + std::remainder(a1 - a2, 2 * std::numbers::pi) / 2;
  double offset = 0;  // the quadrant's axis from the leader's heading
  if (side == kRear) offset = std::numbers::pi;
  if (side == kPort) offset = kQuarter;
  if (side == kStarboard) offset = -kQuarter;
  // In the robot's frame after the face: it looks along gamma at L.
  RelativePose r;
  r.x = rho;
  r.y = 0;
  r.theta = std::remainder(axis - offset - gamma, 2 * std::numbers::pi);
  return r;
}

void NavigateSweep::locate() {
  const double chord = chord_;
  const double start = x_.sense.odometer_m();
  face(kFront, [this, chord, start] {
    // The face spun counter-clockwise from `start` and came back to the arc's middle.
    const double gamma = (face_mid_ - start) / (x_.sense.wheel_track_m() / 2);
    const auto est = solve(chord, gamma, side_, x_.p.rear_beam_half_angle_deg * kDeg);
    if (!est) {
      give_up();
      return;
    }
    plan(*est);
  });
}

void NavigateSweep::plan(const RelativePose& est) {
  // As navigate_to_rear.cpp: waypoints in the robot's frame around the leader on the side
  // it is on, to standoff_m behind its centre on the centre line, facing it.
  k_ = 0;
  legs_ = rear_route(est, x_.p.standoff_m, x_.p.side_clearance_m, 0);
  next_leg();
}

void NavigateSweep::next_leg() {
  if (k_ == legs_.size()) {
    // (d) the fine LED (the leader darkens its quadrants); its beam is found across the
    // line of sight and swept like the quadrant's.
    light(MissionRequest::fine_led, 0,
          [this] { move(true, right() * kQuarter, [this] { fine_search(); }); });
    return;
  }
  const Leg l = legs_[k_++];
  move(l.turn, l.amount, [this] { next_leg(); });
}

void NavigateSweep::fine_search() {
  auto found_ahead = [this] { sweep(1, [this] { finish(); }); };
  auto found_behind = [this] { sweep(-1, [this] { finish(); }); };
  if (x_.sense.receivers() != 0) {
    found_ahead();
    return;
  }
  go(false, x_.p.sweep_search_m);
  until(kAllQuadrants, true, found_ahead, [this, found_behind] {
    go(false, -2 * x_.p.sweep_search_m);
    until(kAllQuadrants, true, found_behind);
  });
}

void NavigateSweep::finish() {
  move(true, -right() * kQuarter, [this] { face(kFront, [this] { complete(); }); });
}

void NavigateSweep::light(MissionRequest what, std::uint8_t quadrants, Step then) {
  x_.act.request(x_.mem.partner, what, quadrants);
  // The LEDs change when the request arrives: start the wait once it is on the air.
  after_sent([this, then = std::move(then)] { after(x_.p.look_s / 2, then); });
}

void NavigateSweep::face(std::uint8_t receiver, Step then) {
  auto measure = [this, receiver, then] {
    until(receiver, true, [this, receiver, then] {
      o1_ = x_.sense.odometer_m();
      until(receiver, false, [this, then] {
        o2_ = x_.sense.odometer_m();
        x_.act.halt();
        face_mid_ = (o1_ + o2_) / 2;
        const double back = x_.sense.odometer_m() - face_mid_;
        move(true, -back / (x_.sense.wheel_track_m() / 2), then);
      });
    });
  };
  const bool inside = (x_.sense.receivers() & receiver) != 0;
  go(true, kFaceSpin);
  if (inside) {
    // The arc's start is behind: leave it first.
    until(receiver, false, measure);
  } else {
    measure();
  }
}

void NavigateSweep::boundary() {
  // The beam reaches the arena's boundary before it ends: the chord cannot be measured
  // here. Close in on the leader by sweep_close_m and sweep again.
  if (!sweeping_ || !watching_) return;
  sweeping_ = false;
  if (++closes_ > x_.p.sweep_closes) {
    give_up();
    return;
  }
  x_.act.halt();
  // Back off the boundary first, so that the faces spin clear of the wall.
  move(false, -leg_dir_ * x_.p.sweep_close_m, [this] {
    face(kFront, [this] {
      move(false, x_.p.sweep_close_m,
           [this] { move(true, right() * kQuarter, [this] { sweep(1, sweep_then_); }); });
    });
  });
}

void NavigateSweep::sweep(double dir, Step then) {
  sweeping_ = true;
  sweep_then_ = then;
  // (b) on through the beam until it is lost, then back counting the chord.
  go(false, dir * x_.p.sweep_max_m);
  until(kAllQuadrants, false, [this, dir, then] {
    x_.act.halt();
    go(false, -dir * x_.p.sweep_max_m);
    until(kAllQuadrants, true, [this, dir, then] {
      o1_ = x_.sense.odometer_m();
      until(kAllQuadrants, false, [this, dir, then] {
        o2_ = x_.sense.odometer_m();
        chord_ = o2_ - o1_;
        sweeping_ = false;
        x_.act.halt();
        // (c) back to the chord's midpoint.
        move(false, dir * (x_.sense.odometer_m() - (o1_ + o2_) / 2), then);
      });
    });
  });
}

void NavigateSweep::move(bool spin, double amount, Step then) {
  watching_ = false;
  on_end_ = nullptr;
  if (std::abs(amount) < 1e-9) {
    x_.act.halt();
    if (then) then();
    return;
  }
  done_ = std::move(then);
  if (spin) {
    x_.act.turn(amount);
  } else {
    x_.act.drive(amount);
  }
}

void NavigateSweep::go(bool spin, double amount) {
  done_ = nullptr;
  if (!spin) leg_dir_ = amount >= 0 ? 1.0 : -1.0;
  if (spin) {
    x_.act.turn(amount);
  } else {
    x_.act.drive(amount);
  }
}

void NavigateSweep::until(std::uint8_t mask, bool seen, Step then, Step on_end) {
  watching_ = true;
  done_ = nullptr;
  on_end_ = std::move(on_end);
  after(x_.p.poll_s, [this, mask, seen, then = std::move(then)] {
    if (((x_.sense.receivers() & mask) != 0) == seen) {
      watching_ = false;
      on_end_ = nullptr;
      then();
      return;
    }
    Step keep = std::move(on_end_);
    until(mask, seen, then, std::move(keep));
  });
}

void NavigateSweep::motion_done() {
  if (watching_) {
    // The motion ended before the receivers changed: the beam was missed, unless the
    // watch has a fallback.
    watching_ = false;
    if (on_end_) {
      Step f = std::move(on_end_);
      on_end_ = nullptr;
      f();
      return;
    }
    give_up();
    return;
  }
  if (done_) {
    Step f = std::move(done_);
    done_ = nullptr;
    f();
  }
}

void NavigateSweep::contact() {
  give_up();
}

void NavigateSweep::give_up() {
  sweeping_ = false;
  watching_ = false;
  done_ = nullptr;
  on_end_ = nullptr;
  x_.act.halt();
  x_.act.request(x_.mem.partner, MissionRequest::abort, 0);
  fail();
}

}  // namespace gremlins::behavior
