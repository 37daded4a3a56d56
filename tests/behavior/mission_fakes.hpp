#pragma once
// Fakes of the mission's sensors and actuators, and a one-set controller to run a
// behaviour set under, for the behaviour-set tests.
#include <memory>
#include <vector>

#include "behavior/controller.hpp"
#include "behavior/mission_set.hpp"

namespace gremlins::behavior::testing {

class NullComms final : public Comms {
 public:
  void post(const Board&) override {}
  void claims(TaskId, des::Time, des::Time, std::vector<PeerClaim>&) override {}
  double broadcast_period_s() const override { return 1; }
  bool send_request(RobotId, std::uint8_t, std::uint8_t) override { return true; }
  void on_request(RequestHandler) override {}
};

class World final : public MissionSensors, public MissionActuators, public Sensors {
 public:
  // Sensors
  std::uint8_t receivers() override { return visible; }
  BumperState bumpers() override { return bump; }
  std::optional<RelativePose> leader_estimate() override { return estimate; }
  RobotId docking_leader() const override { return 0; }
  bool requests_sent() const override { return sent; }
  double odometer_m() override { return odometer; }
  double wheel_track_m() const override { return track; }
  bool applicable(TaskId, SetId) const override { return true; }
  // Actuators: a log of commands.
  struct Cmd {
    char what;  // d drive, t turn, f forward, h halt, r request, p perform dock
    double amount = 0;
    MissionRequest req = MissionRequest::abort;
    int arg = 0;
    RobotId to = 0;  // requests: the addressee
  };
  void drive(double d) override { log.push_back({'d', d}); }
  void turn(double a) override { log.push_back({'t', a}); }
  void forward() override { log.push_back({'f'}); }
  void halt() override { log.push_back({'h'}); }
  void set_leds(std::uint8_t q, bool) override { leds = q; }
  void request(RobotId to, MissionRequest r, int arg) override {
    log.push_back({'r', 0, r, arg, to});
  }
  void perform_dock(RobotId) override { log.push_back({'p'}); }
  std::vector<Cmd> requests() const {
    std::vector<Cmd> out;
    for (const auto& c : log)
      if (c.what == 'r') out.push_back(c);
    return out;
  }

  std::uint8_t visible = 0;
  double odometer = 0;  // MissionSensors::odometer_m
  double track = 0.09;
  bool sent = true;  // every request has gone on the air (MissionSensors::requests_sent)
  BumperState bump{};
  std::optional<RelativePose> estimate;
  std::uint8_t leds = 0;
  std::vector<Cmd> log;
};

// Runs one set (id 1) under a real controller; ended() tells how it ended. With in_class
// the set is the only member of a behaviour class.
struct Harness final : AllianceObserver {
  template <class Set>
  explicit Harness(Set*, bool in_class = false)
      : table(1, in_class ? std::vector<ClassSpec>{{"docking", {1}}} : std::vector<ClassSpec>{},
              {"set"}) {
    AllianceParams p;
    p.sets.resize(1);
    p.sets[0].lambda_s = 1e6;
    ctl = std::make_unique<Controller>(sim, 0, table, p, comms, world, this);
    set = std::make_unique<Set>(MissionContext{sim, world, world, params, mem}, SetId{1});
    ctl->set_action(1, set.get());
  }
  void start() {
    ctl->start(des::Time{});
    ctl->activate_now(1);
  }
  void deactivated(RobotId, SetId, des::Time, EndCause c) override { end = c; }
  des::Simulator sim;
  TaskTable table;
  NullComms comms;
  World world;
  MissionSetParams params;
  MissionMemory mem;
  std::unique_ptr<Controller> ctl;
  std::unique_ptr<MissionSet> set;
  std::optional<EndCause> end;
};

}  // namespace gremlins::behavior::testing
