// The executor against a scripted plant: it sees only the GaitPlant interface.

#include "behavior/gait_executor.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace gremlins::behavior {
namespace {

// A plant whose lifts reach their limits `lift_s` after a command, and whose switches
// are set by the test.
class ScriptedPlant final : public GaitPlant {
 public:
  ScriptedPlant(des::Simulator& sim, int n, double lift_s) : sim_(sim), lift_s_(lift_s) {
    limit_.assign(static_cast<std::size_t>(n), -1);
    f_.assign(static_cast<std::size_t>(n), false);
    s_.assign(static_cast<std::size_t>(n), false);
  }
  GaitExecutor* exec = nullptr;
  std::vector<std::string> commands;
  bool forward = false;
  double x = 0;
  double mark = -1;
  bool blocked = false;

  int robots() const override { return static_cast<int>(limit_.size()); }
  bool read_switch(int r, GaitSensor s) const override {
    return s == GaitSensor::front_bumper ? f_[static_cast<std::size_t>(r - 1)]
                                         : s_[static_cast<std::size_t>(r - 1)];
  }
  int lift_limit(int r) const override { return limit_[static_cast<std::size_t>(r - 1)]; }
  void command_lift(int r, int dir) override {
    auto& l = limit_[static_cast<std::size_t>(r - 1)];
    if (l == dir) return;
    l = 0;
    commands.push_back("lift " + std::to_string(r) + (dir > 0 ? " up" : " down"));
    if (lift_s_ < 0) return;  // never arrives
    sim_.schedule(des::Time::from_seconds(lift_s_), [this, r, dir] {
      limit_[static_cast<std::size_t>(r - 1)] = dir;
      exec->evaluate();
    });
  }
  void command_drive(bool fwd) override { forward = fwd; }
  double odometry_m() const override { return x; }
  bool drive_blocked() const override { return blocked; }
  void mark_odometry(double m) override { mark = m; }
  // The watchdogs' nominal times: the scripted move time, and `drive_s`.
  double nominal_lift_move_s(int) override { return lift_s_ < 0 ? 2.0 : lift_s_; }
  double nominal_drive_s(double extra_m) override { return drive_s + extra_m; }
  double drive_s = 1.0;
  void set_f(int r, bool v) { f_[static_cast<std::size_t>(r - 1)] = v; }
  void set_s(int r, bool v) { s_[static_cast<std::size_t>(r - 1)] = v; }

 private:
  des::Simulator& sim_;
  double lift_s_;
  std::vector<int> limit_;
  std::vector<bool> f_, s_;
};

GaitState st(std::vector<bool> lifts, bool fwd, std::vector<GaitCondition> tr, int else_next = -1,
             bool done = false) {
  GaitState s;
  s.lifts = std::move(lifts);
  s.forward = fwd;
  s.transitions = std::move(tr);
  s.else_next = else_next;
  s.done = done;
  return s;
}

TEST(GaitExecutor, CommandsLiftsAndWaitsForSettlingBeforeTransitions) {
  des::Simulator sim;
  ScriptedPlant plant(sim, 2, 10.0);
  const GaitTable t{"t",
                    2,
                    {st({true, false}, false, {{1, GaitSensor::stair_switch, false, 1}}),
                     st({false, false}, true, {}, -1, true)}};
  std::vector<GaitExecutor::Stop> stops;
  const ExecutorParams p;
  GaitExecutor exec(sim, t, p, plant, [&](GaitExecutor::Stop s) { stops.push_back(s); });
  plant.exec = &exec;
  exec.start();
  // 1S(0) is true at once, but the state has not settled: still state 0.
  EXPECT_EQ(exec.state(), 0);
  EXPECT_EQ(plant.commands, std::vector<std::string>{"lift 1 up"});
  EXPECT_FALSE(plant.forward);
  sim.run();
  ASSERT_EQ(stops.size(), 1u);
  EXPECT_EQ(stops[0], GaitExecutor::Stop::done);
  EXPECT_EQ(exec.transitions(), 2);
  EXPECT_TRUE(plant.forward);
  EXPECT_DOUBLE_EQ(sim.now().to_seconds(), 20.0);  // up at 10 s, down at 20 s
  EXPECT_EQ(sim.pending(), 0u);                    // the watchdogs were cancelled
}

TEST(GaitExecutor, WatchdogsReportWhyTheyStopped) {
  des::Simulator sim;
  ScriptedPlant plant(sim, 1, -1);  // the lift never arrives
  const GaitTable t{"t", 1, {st({true}, false, {}, -1, true)}};
  std::vector<GaitExecutor::Stop> stops;
  const ExecutorParams p{.lift_timeout_s = 5.0, .state_timeout_s = 8.0, .max_time_s = 100.0};
  GaitExecutor exec(sim, t, p, plant, [&](GaitExecutor::Stop s) { stops.push_back(s); });
  plant.exec = &exec;
  exec.start();
  sim.run();
  ASSERT_EQ(stops.size(), 1u);
  EXPECT_EQ(stops[0], GaitExecutor::Stop::lift_timeout);
  EXPECT_DOUBLE_EQ(sim.now().to_seconds(), 5.0);
  EXPECT_TRUE(exec.halted());
}

TEST(GaitExecutor, DerivedWatchdogsFollowTheMovesTheyGuard) {
  // A lift that never arrives, whose nominal move is 2 s: its watchdog fires at margin x 2 s;
  // the state's at margin x (2 s + the drive, 1 s + the else distance).
  for (const double margin : {1.5, 3.0}) {
    des::Simulator sim;
    ScriptedPlant plant(sim, 2, -1);
    const GaitTable t{"t", 2, {st({true, false}, true, {}, -1, true)}};
    std::vector<GaitExecutor::Stop> stops;
    const ExecutorParams p{.watchdog_margin = margin};
    GaitExecutor exec(sim, t, p, plant, [&](GaitExecutor::Stop s) { stops.push_back(s); });
    plant.exec = &exec;
    exec.start();
    EXPECT_DOUBLE_EQ(exec.lift_limit_s(), margin * 2.0);
    EXPECT_DOUBLE_EQ(exec.state_limit_s(), margin * (2.0 + 1.0));
    sim.run();
    ASSERT_EQ(stops.size(), 1u);
    EXPECT_EQ(stops[0], GaitExecutor::Stop::lift_timeout);
    EXPECT_DOUBLE_EQ(sim.now().to_seconds(), margin * 2.0);
  }
  // A state with nothing to move and nothing that can change (not driving, the condition
  // false) is ended by the state watchdog: margin x (0 + the drive with the else distance).
  des::Simulator sim;
  ScriptedPlant plant(sim, 1, 1.0);
  const GaitTable t{"t",
                    1,
                    {st({false}, false, {{1, GaitSensor::front_bumper, true, 1}}),
                     st({false}, false, {}, -1, true)}};
  std::vector<GaitExecutor::Stop> stops;
  const ExecutorParams p{.watchdog_margin = 2.0};
  GaitExecutor exec(sim, t, p, plant, [&](GaitExecutor::Stop s) { stops.push_back(s); });
  plant.exec = &exec;
  exec.start();
  sim.run();
  ASSERT_EQ(stops.size(), 1u);
  EXPECT_EQ(stops[0], GaitExecutor::Stop::state_timeout);
  EXPECT_DOUBLE_EQ(sim.now().to_seconds(), 2.0 * 1.0);
}

TEST(GaitExecutor, ElseBranchUsesOdometryOrABlockedDrive) {
  des::Simulator sim;
  ScriptedPlant plant(sim, 1, 1.0);
  const GaitTable t{"t",
                    1,
                    {st({false}, true, {{1, GaitSensor::front_bumper, true, 1}}, 1),
                     st({false}, false, {}, -1, true)}};
  std::vector<GaitExecutor::Stop> stops;
  const ExecutorParams p;
  GaitExecutor exec(sim, t, p, plant, [&](GaitExecutor::Stop s) { stops.push_back(s); });
  plant.exec = &exec;
  exec.start();
  // Settled at once (the lift is already retracted): the else-branch arms a mark.
  EXPECT_DOUBLE_EQ(plant.mark, 0.25);
  plant.x = 0.1;
  exec.evaluate();
  EXPECT_EQ(exec.state(), 0);
  plant.x = 0.25;
  exec.evaluate();
  EXPECT_EQ(exec.state(), 1);
  EXPECT_DOUBLE_EQ(plant.mark, -1);
  ASSERT_EQ(stops.size(), 1u);
  // A blocked drive takes the else-branch at once.
  des::Simulator sim2;
  ScriptedPlant blocked(sim2, 1, 1.0);
  blocked.blocked = true;
  GaitExecutor e2(sim2, t, p, blocked, [](GaitExecutor::Stop) {});
  blocked.exec = &e2;
  e2.start();
  EXPECT_EQ(e2.state(), 1);
}

TEST(GaitExecutor, TableLoopingWithoutTimePassingIsStopped) {
  des::Simulator sim;
  ScriptedPlant plant(sim, 1, 1.0);
  const GaitTable t{"t",
                    1,
                    {st({false}, false, {{1, GaitSensor::front_bumper, false, 1}}),
                     st({false}, false, {{1, GaitSensor::front_bumper, false, 0}})}};
  std::vector<GaitExecutor::Stop> stops;
  const ExecutorParams p;
  GaitExecutor exec(sim, t, p, plant, [&](GaitExecutor::Stop s) { stops.push_back(s); });
  plant.exec = &exec;
  exec.start();
  ASSERT_EQ(stops.size(), 1u);
  EXPECT_EQ(stops[0], GaitExecutor::Stop::loop);
}

}  // namespace
}  // namespace gremlins::behavior
