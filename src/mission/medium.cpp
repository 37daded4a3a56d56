#include "mission/medium.hpp"

#include <random>
#include <stdexcept>
#include <string>

#include "mission/mac_comms.hpp"

namespace gremlins::mission {

const char* medium_name(MediumKind k) {
  return k == MediumKind::mac ? "mac" : "ideal";
}

Medium::Medium(const MediumConfig& m, const behavior::TaskTable& table, int robots, double rho_s,
               double retention_s, const des::RandomStreams& streams, bool warm_start)
    : kind_(m.medium), rho_s_(rho_s) {
  if (m.medium == MediumKind::mac) {
    if (table.class_count() > kMaxBoardClasses) {
      std::string msg = "medium mac: the sign-board has ";
      msg += std::to_string(kMaxBoardClasses);
      msg += " class bits, the task table ";
      msg += std::to_string(table.class_count());
      msg += " classes";
      throw std::invalid_argument(msg);
    }
    mac::MacParams mp = m.mac;
    mp.board_progress = true;
    rec_ = std::make_unique<mac::TeamRecorder>();
    team_ = std::make_unique<mac::Team>(m.phy, mp, robots, m.snr_db, streams, rec_.get(), m.layout);
    for (int r = 0; r < robots; ++r) {
      mac_comms_.push_back(std::make_unique<MacComms>(team_->mac(r), table, *rec_));
      endpoints_.push_back(mac_comms_.back().get());
    }
    if (warm_start) team_->warm_start(0);
    return;
  }
  own_sim_ = std::make_unique<des::Simulator>();
  ideal_ = std::make_unique<behavior::IdealMedium>(
      *own_sim_, table, m.ideal, streams.key("alliance/medium/loss"), retention_s + rho_s);
  des::Engine phase = streams.stream("alliance/broadcast-phase");
  std::uniform_real_distribution<double> u(0, rho_s);
  const des::Time rho = des::Time::from_seconds(rho_s);
  for (int r = 0; r < robots; ++r) {
    const des::Time ph = des::Time::from_seconds(u(phase)) % rho;
    endpoints_.push_back(&ideal_->attach(static_cast<behavior::RobotId>(r), rho_s, ph));
  }
}

Medium::~Medium() = default;

des::Simulator& Medium::sim() {
  return team_ ? team_->sim() : *own_sim_;
}

behavior::Comms& Medium::comms(int robot) {
  return *endpoints_.at(static_cast<std::size_t>(robot));
}

void Medium::kill(int robot) {
  if (team_) {
    team_->mac(robot).power_off();
  } else {
    ideal_->kill(static_cast<behavior::RobotId>(robot));
  }
}

void Medium::power_on(int robot) {
  if (team_) team_->mac(robot).power_on();
}

double Medium::broadcast_period_s() const {
  if (!team_) return rho_s_;
  return rec_->mean_frame_period_s().value_or(0);
}

MediumStats Medium::stats() const {
  MediumStats s;
  s.medium = kind_;
  if (!team_) {
    s.board_changes = ideal_->posts();
    return s;
  }
  s.frames = rec_->frames.size();
  s.boards_received = rec_->boards;
  s.frame_period_s = rec_->mean_frame_period_s();
  return s;
}

}  // namespace gremlins::mission
