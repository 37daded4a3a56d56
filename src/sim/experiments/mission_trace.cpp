#include "sim/experiments/mission_trace.hpp"

#include <algorithm>
#include <numbers>

#include "mission/mission_config.hpp"
#include "sim/experiments/mission_run.hpp"

namespace gremlins::sim {

namespace {
Json ev(double t, const char* name) {
  Json j;
  j["t"] = t;
  j["ev"] = name;
  return j;
}
}  // namespace

void MissionTrace::started(const mission::MissionConfig& cfg, const behavior::TaskTable& table,
                           double side) {
  const auto& fp = cfg.world.footprint;
  Json meta = alliance_trace_meta(table);
  meta["robots"] = cfg.robots;
  meta["medium"] = mission::medium_name(cfg.medium);
  meta["arena"] = {{"side_m", side},
                   {"stairs_width_m", cfg.world.arena.stairs_width_m},
                   {"stairs_y0_m", (side - cfg.world.arena.stairs_width_m) / 2}};
  meta["footprint"] = {{"length_m", fp.length_m}, {"width_m", fp.width_m}};
  meta["staircase"] = {{"rise_m", cfg.climb_params.stairs.rise_m},
                       {"tread_m", cfg.climb_params.stairs.tread_m},
                       {"steps", cfg.climb_params.stairs.count},
                       {"first_face_m", cfg.climb_params.stairs.first_face_m},
                       {"pitch_m", cfg.climb_params.pitch_m}};
  meta["pose_rate_hz"] = cfg.trace_pose_rate_hz;
  Json states = Json::array();
  for (int s = 0; s < behavior::kMissionStates; ++s)
    states.push_back(behavior::state_name(static_cast<behavior::MissionState>(s)));
  meta["fsm_states"] = states;
  w_.header("mission", meta);
  atrace_.emplace(w_);
}

void MissionTrace::pose(double t, int robot, const world::Pose& p, double v, double omega) {
  Json j = ev(t, "pose");
  j["robot"] = robot;
  j["x"] = p.p.x;
  j["y"] = p.p.y;
  j["theta"] = p.theta;
  j["v"] = v;
  j["omega"] = omega;
  write(j);
}

void MissionTrace::battery(double t, int robot, double charge_ah, double v) {
  Json j = ev(t, "battery");
  j["robot"] = robot;
  j["charge_ah"] = charge_ah;
  j["v"] = v;
  write(j);
}

void MissionTrace::ir(double t, int robot, std::uint8_t receivers) {
  Json j = ev(t, "ir");
  j["robot"] = robot;
  j["receivers"] = receivers;
  write(j);
}

void MissionTrace::leds(double t, int robot, std::uint8_t quadrants, bool fine) {
  Json j = ev(t, "leds");
  j["robot"] = robot;
  j["quadrants"] = quadrants;
  j["fine"] = fine;
  write(j);
}

void MissionTrace::fsm(double t, int robot, behavior::MissionState s) {
  Json j = ev(t, "fsm");
  j["robot"] = robot;
  j["state"] = behavior::state_name(s);
  write(j);
}

void MissionTrace::bumpers(double t, int robot, const behavior::BumperState& b) {
  Json j = ev(t, "bumper");
  j["robot"] = robot;
  j["front_left"] = b.front_left;
  j["front_right"] = b.front_right;
  j["stair"] = b.stair;
  write(j);
}

void MissionTrace::request(double t, int from, int to, behavior::MissionRequest what, int arg) {
  Json j = ev(t, "request");
  j["from"] = from;
  j["to"] = to;
  j["what"] = behavior::request_name(what);
  j["arg"] = arg;
  write(j);
}

void MissionTrace::dock_attempt(double t, int follower, int leader, bool ok,
                                const world::Alignment& a) {
  Json j = ev(t, "dock_attempt");
  j["follower"] = follower;
  j["leader"] = leader;
  j["ok"] = ok;
  j["offset_m"] = a.lateral_offset_m;
  j["heading_deg"] = a.heading_error_rad * 180 / std::numbers::pi;
  write(j);
}

void MissionTrace::couple(double t, int follower, int leader) {
  Json j = ev(t, "couple");
  j["follower"] = follower;
  j["leader"] = leader;
  write(j);
}

void MissionTrace::role(double t, int robot, mission::Role role, bool on) {
  Json j = ev(t, "role");
  // (The MAC leader's records name the role first: the format's readers take either.)
  if (role == mission::Role::mac_leader) j["role"] = mission::role_name(role);
  j["robot"] = robot;
  j["role"] = mission::role_name(role);
  j["on"] = on;
  write(j);
}

void MissionTrace::power(double t, int robot, bool on) {
  Json j = ev(t, "power");
  j["robot"] = robot;
  j["on"] = on;
  write(j);
}

void MissionTrace::mac_frame(double t, int leader, const std::vector<mac::RobotId>& slots,
                             double period_s) {
  Json j = ev(t, "mac_frame");
  j["leader"] = leader;
  Json s = Json::array();
  for (const auto m : slots) s.push_back(m);
  j["slots"] = s;
  j["period_s"] = period_s;
  write(j);
}

void MissionTrace::climb_progress(const mission::ClimbResult& r, double t0, double now,
                                  const behavior::GaitTable& gait, const std::vector<int>& chain,
                                  const std::vector<double>& start_charge_ah) {
  const std::size_t n = chain.size();
  if (climb_targets_.size() != n) climb_targets_.assign(n, 0);
  std::string b;
  for (; climb_written_ < r.trace.size(); ++climb_written_) {
    const mission::TraceSample& s = r.trace[climb_written_];
    // On the mission's clock; never past now (t0 + s.t can exceed the kernel's time by a
    // rounding error, which would put the sample after a record written at now).
    const std::string at = trace_number(std::min(t0 + s.t, now));
    if (s.state != climb_state_ && s.state >= 0 && s.state < static_cast<int>(gait.states.size())) {
      const auto& next = gait.states[static_cast<std::size_t>(s.state)].lifts;
      b = "{\"t\":" + at + ",\"ev\":\"climb\",\"state\":" + std::to_string(s.state) +
          ",\"lifts\":[";
      for (std::size_t i = 0; i < n; ++i) {
        const int target = i < next.size() && next[i] ? 1 : 0;
        if (i) b += ',';
        b += climb_state_ < 0 || target != climb_targets_[i] ? (target ? "1" : "-1") : "0";
        climb_targets_[i] = target;
      }
      b += "],\"x_m\":" + trace_number(s.x) + ",\"chain\":[";
      for (std::size_t i = 0; i < n; ++i) {
        if (i) b += ',';
        b += std::to_string(chain[i]);
      }
      b += "]}";
      w_.line(b);
      climb_state_ = s.state;
    }
    const auto numbers = [&b](const char* key, const std::vector<double>& v) {
      b += ",\"";
      b += key;
      b += "\":[";
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (i) b += ',';
        append_trace_number(b, v[i]);
      }
      b += ']';
    };
    b = "{\"t\":" + at + ",\"ev\":\"climb_sample\",\"x_m\":" + trace_number(s.x);
    numbers("base_z_m", s.base_z);
    numbers("lift_extension_m", s.lift_ext);
    numbers("lift_current_a", s.lift_current);
    numbers("drive_current_a", s.drive_current);
    numbers("bus_v", s.bus_v);
    b += '}';
    w_.line(b);
    // every chain robot's battery at each sample (the docking phase's samples stop when
    // the chain has formed): charge drawn since the mission's start, the bus voltage
    const double ts = std::min(t0 + s.t, now);
    for (std::size_t k = 0; k < n && k < s.charge_ah.size() && k < s.bus_v.size(); ++k)
      battery(ts, chain[k], (k < start_charge_ah.size() ? start_charge_ah[k] : 0) + s.charge_ah[k],
              s.bus_v[k]);
  }
}

void MissionTrace::climb_end(double t, const std::string& outcome, const std::string& mechanism) {
  Json j = ev(t, "climb_end");
  j["outcome"] = outcome;
  j["mechanism"] = mechanism;
  write(j);
}

void MissionTrace::decouple(double t, int robot) {
  Json j = ev(t, "decouple");
  j["robot"] = robot;
  write(j);
}

void MissionTrace::fault(const mission::FaultEvent& e) {
  Json j = ev(e.time_s, "fault");
  j["robot"] = e.robot ? Json(*e.robot) : Json(nullptr);
  j["event"] = mission::fault_event_name(e.event);
  j["detail"] = e.detail;
  write(j);
}

void MissionTrace::alliance_as_run(double t, const mission::AllianceAsRun& a) {
  Json j = ev(t, "alliance_as_run");
  const Json values = alliance_as_run_json(a);
  for (auto it = values.begin(); it != values.end(); ++it) j[it.key()] = *it;
  write(j);
}

void MissionTrace::ended(double t, const std::string& reason) {
  Json j = ev(t, "end");
  j["reason"] = reason;
  write(j);
}

}  // namespace gremlins::sim
