#include "behavior/determine_relative_position.hpp"

#include <array>

namespace gremlins::behavior {

namespace {
constexpr std::array<std::uint8_t, 4> kOrder = {kPort, kStarboard, kFront, kRear};
}

void DetermineRelativePosition::start() {
  x_.mem.partner = x_.sense.docking_leader();
  x_.act.request(x_.mem.partner, MissionRequest::partner_found, 0);
  k_ = 0;
  accepted_ = false;
  seen_ = false;
  ask();
}

void DetermineRelativePosition::ask() {
  x_.act.request(x_.mem.partner, MissionRequest::quadrants, kOrder[static_cast<std::size_t>(k_)]);
  // The look starts when the request has gone on the air (over the MAC it may wait
  // frames for a data slot behind "partner found"), not when it was queued.
  after_sent([this] { look(); });
}

void DetermineRelativePosition::look() {
  after(x_.p.look_s / 2, [this] {
    x_.sense.receivers();
    after(x_.p.look_s / 2, [this] {
      if (x_.sense.receivers() != 0) {
        x_.mem.side = kOrder[static_cast<std::size_t>(k_)];
        x_.act.request(x_.mem.partner, MissionRequest::quadrants, kAllQuadrants);
        seen();
        return;
      }
      if (++k_ == static_cast<int>(kOrder.size())) {
        x_.act.request(x_.mem.partner, MissionRequest::abort, 0);
        fail();
        return;
      }
      ask();
    });
  });
}

void DetermineRelativePosition::seen() {
  seen_ = true;
  if (!x_.p.leader_arbitrates || accepted_) {
    complete();
    return;
  }
  after(x_.p.accept_wait_s, [this] {
    x_.act.request(x_.mem.partner, MissionRequest::abort, 0);
    fail();
  });
}

void DetermineRelativePosition::request(RobotId from, MissionRequest what, int arg) {
  if (what == MissionRequest::accept && from == x_.mem.partner) {
    accepted_ = true;
    if (seen_) complete();
    return;
  }
  MissionSet::request(from, what, arg);
}

}  // namespace gremlins::behavior
