#include "mission/climb/climb_trial.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

namespace gremlins::mission {
using namespace robot;
using namespace behavior;

namespace {

const des::RandomStreams kStreams(7, 0);

// Each trial on its own kernel, as the experiments run them.
ClimbResult run_trial(const ClimbParams& p, const des::RandomStreams& streams,
                      const std::string& prefix = "", bool log = false) {
  des::Simulator sim;
  return run_climb_trial(sim, p, streams, prefix, log);
}

GaitState st(std::vector<bool> lifts, bool fwd, std::vector<GaitCondition> tr, bool done = false) {
  GaitState s;
  s.lifts = std::move(lifts);
  s.forward = fwd;
  s.transitions = std::move(tr);
  s.done = done;
  return s;
}

ClimbParams nominal(GaitTable t) {
  ClimbParams p;
  p.gait = std::move(t);
  p.robots = p.gait.robots;
  p.randomize = false;
  p.variation.initial_dod = Distribution::fixed(0.3);
  return p;
}

const PlantEvent* find(const ClimbResult& r, const std::string& what, int nth = 0) {
  for (const auto& e : r.events)
    if (e.what == what && nth-- == 0) return &e;
  return nullptr;
}

TEST(ClimbTrial, LimitSwitchRootArrivesAsKernelEventAtItsTime) {
  GaitTable t{"raise", 1, {st({true}, false, {}, true)}};
  auto p = nominal(t);
  p.stairs.count = 1;
  const auto r = run_trial(p, kStreams, "", true);
  const auto* e = find(r, "extended limit", 0);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->kernel_ns, std::llround(e->plant_t * 1e9));  // the kernel event is at the root
  // A tight-tolerance run puts the limit switch at the same time.
  p.solver.relative_tolerance = 1e-9;
  p.solver.absolute_tolerance = 1e-12;
  const auto tight = run_trial(p, kStreams, "", true);
  EXPECT_NEAR(e->plant_t, find(tight, "extended limit")->plant_t, 1e-3 * e->plant_t);
  // About 20 s for a full stroke at 1.9 mm lead and ~80 rpm.
  EXPECT_GT(e->plant_t, 12.0);
  EXPECT_LT(e->plant_t, 30.0);
  // The lift done, the done state is settled and the (unclimbed) trial ends there.
  EXPECT_EQ(r.outcome, ClimbOutcome::stalled);
  EXPECT_DOUBLE_EQ(r.time_s, e->kernel_ns * 1e-9);
}

TEST(ClimbTrial, SolverIsReinitialisedAtEverySwitching) {
  GaitCondition free_bumper{1, GaitSensor::front_bumper, false, 1};
  GaitTable t{"up-down", 1, {st({true}, false, {free_bumper}), st({false}, false, {}, true)}};
  auto p = nominal(t);
  const auto r = run_trial(p, kStreams, "", true);
  const auto* up = find(r, "extended limit");
  const auto* down = find(r, "retracted limit");
  ASSERT_NE(up, nullptr);
  ASSERT_NE(down, nullptr);
  EXPECT_LT(up->plant_t, down->plant_t);
  // Lowering the own base is gravity-assisted: faster than raising it.
  EXPECT_LT(down->plant_t - up->plant_t, up->plant_t);
  EXPECT_GE(r.solver.reinitializations, 2);
}

TEST(ClimbTrial, ExecutorRunsAHandMadeTable) {
  // One robot, one stair: drive to the riser, raise until over it, lower and drive on.
  GaitTable t;
  t.name = "hand-made";
  t.robots = 1;
  t.states = {st({false}, true, {{1, GaitSensor::front_bumper, true, 1}}),
              st({true}, false, {{1, GaitSensor::stair_switch, true, 2}}),
              st({false}, true, {{1, GaitSensor::stair_switch, false, 3}}),
              st({false}, false, {}, true)};
  ASSERT_EQ(validate(t), "");
  auto p = nominal(t);
  p.stairs.count = 1;
  const auto r = run_trial(p, kStreams, "", true);
  EXPECT_EQ(r.outcome, ClimbOutcome::success) << r.cause;
  std::vector<std::string> states;
  for (const auto& e : r.events)
    if (e.what.rfind("state ", 0) == 0) states.push_back(e.what);
  EXPECT_EQ(states, (std::vector<std::string>{"state 0", "state 1", "state 2", "state 3"}));
  EXPECT_NE(find(r, "contact riser 1"), nullptr);
  EXPECT_NE(find(r, "landed on level 1"), nullptr);
}

TEST(ClimbTrial, Table51WithoutFaultsClimbsThreeStairs) {
  const auto r = run_trial(nominal(table_5_1()), kStreams, "", true);
  EXPECT_EQ(r.outcome, ClimbOutcome::success) << r.cause;
  EXPECT_EQ(r.stair_reached, 3);
  EXPECT_GT(r.time_s, 180.0);  // the thesis: 4:31 on average
  EXPECT_LT(r.time_s, 330.0);
  for (int k = 1; k <= 3; ++k)
    EXPECT_NE(find(r, "landed on level 3", k - 1), nullptr) << "robot " << k;
}

TEST(ClimbTrial, GeneratedGaitClimbsWithLongerChains) {
  for (int n : {2, 5}) {
    auto p = nominal(generate_single_leg_gait(n));
    const auto r = run_trial(p, kStreams, "", false);
    EXPECT_EQ(r.outcome, ClimbOutcome::success) << n << ": " << r.cause;
  }
}

TEST(ClimbTrial, TravellingWaveClimbsWithAnyChainOfTwoOrMore) {
  for (int n : {2, 3, 5, 6}) {
    auto p = nominal(generate_travelling_wave_gait(n));
    const auto r = run_trial(p, kStreams, "", true);
    EXPECT_EQ(r.outcome, ClimbOutcome::success) << n << ": " << r.cause;
    for (int k = 1; k <= n; ++k)
      EXPECT_NE(find(r, "landed on level 3", k - 1), nullptr) << n << ", robot " << k;
  }
  // One robot has no neighbours to carry it over a riser.
  const auto one = run_trial(nominal(generate_travelling_wave_gait(1)), kStreams, "", false);
  EXPECT_NE(one.outcome, ClimbOutcome::success);
}

TEST(ClimbTrial, TravellingWaveClimbsALongerStaircase) {
  auto p = nominal(generate_travelling_wave_gait(4));
  p.stairs.count = 6;
  const auto r = run_trial(p, kStreams, "", false);
  EXPECT_EQ(r.outcome, ClimbOutcome::success) << r.cause;
  EXPECT_EQ(r.stair_reached, 6);
}

ClimbParams faulty() {
  auto p = nominal(table_5_1());
  p.randomize = true;
  return p;
}

TEST(ClimbTrial, ForcedFaultsGiveTheirOutcomeClass) {
  auto p = faulty();
  p.faults.lift_jam_per_move = 1.0;
  auto r = run_trial(p, kStreams);
  EXPECT_EQ(r.outcome, ClimbOutcome::mechanical);
  EXPECT_NE(r.cause.find("jammed"), std::string::npos) << r.cause;

  p = faulty();
  p.faults.bumper_snag_per_contact = 1.0;
  r = run_trial(p, kStreams);
  EXPECT_EQ(r.outcome, ClimbOutcome::mechanical);
  EXPECT_NE(r.cause.find("bumper"), std::string::npos) << r.cause;
  EXPECT_EQ(r.stair_reached, 1);

  p = faulty();
  p.faults.opto_miss_per_limit = 1.0;
  r = run_trial(p, kStreams);
  EXPECT_EQ(r.outcome, ClimbOutcome::sensor);
  EXPECT_NE(r.cause.find("opto"), std::string::npos) << r.cause;

  p = faulty();
  p.faults.coupling_disengage_per_drive = 1.0;
  r = run_trial(p, kStreams);
  EXPECT_EQ(r.outcome, ClimbOutcome::sensor);
  EXPECT_LT(r.time_s, p.faults.coupling_window_s);

  p = faulty();
  p.variation.initial_dod = Distribution::fixed(0.91);  // a nearly drained pack
  r = run_trial(p, kStreams);
  EXPECT_EQ(r.outcome, ClimbOutcome::power) << r.cause;
  EXPECT_GT(r.time_s, 60.0);  // it runs a while before the bus collapses
}

TEST(ClimbTrial, BrownOutIsDetectedWhenAPackStartsBelowTheThreshold) {
  // CVODE's brown-out root needs a sign change; a pack already below never gives one.
  auto p = faulty();
  p.variation.initial_dod = Distribution::fixed(0.98);
  const auto r = run_trial(p, kStreams, "", true);
  EXPECT_EQ(r.outcome, ClimbOutcome::power);
  EXPECT_EQ(r.mechanism, "brown-out");
  EXPECT_EQ(r.time_s, 0.0);
  EXPECT_NE(r.cause.find("at the start"), std::string::npos) << r.cause;
  // Nothing was integrated: the lowest bus voltage is the initial state's, below the
  // threshold (not a placeholder).
  ASSERT_EQ(r.min_bus_v.size(), 3u);
  for (const double v : r.min_bus_v) EXPECT_LT(v, p.body.brownout_v);
}

TEST(ClimbTrial, LiftStallWithoutFaultIsClassifiedByItsCause) {
  // Too little voltage: a lead so coarse that the lift motor's stall torque at the bus
  // voltage cannot hold the load. The cause is found in the physics, not by elimination.
  auto p = nominal(table_5_1());
  p.body.lift.lead_m = 0.02;
  auto r = run_trial(p, kStreams);
  EXPECT_EQ(r.outcome, ClimbOutcome::power) << r.cause;
  EXPECT_EQ(r.mechanism, "low-voltage-lift") << r.cause;
  // Enough voltage, a lift that is merely slower than an impatient watchdog: no fault is
  // present, so it is not a power failure.
  p = nominal(table_5_1());
  p.executor.lift_timeout_s = 5;
  r = run_trial(p, kStreams);
  EXPECT_EQ(r.outcome, ClimbOutcome::stalled) << r.cause;
  EXPECT_EQ(r.mechanism, "lift-slow");
}

TEST(ClimbTrial, WatchdogsFollowTheMoveTheyGuard) {
  // State 1 of table 5.1 and of wave-5: robot 1 alone extends from the start, the chain
  // stopped. Its lift watchdog is margin x the move at the slowest lift motor the spread
  // allows (4 corners of the R and K supports, lift speed factor at its lowest), carrying
  // its base, at the bus voltage of its charge with the lift at its stall current.
  for (const auto& gait : {table_5_1(), generate_travelling_wave_gait(5)}) {
    double previous = 0;
    for (const auto& spread : {Distribution::fixed(1), Distribution::normal(1, 0.10, 0.7, 1.3),
                               Distribution::uniform(0.5, 1.0)}) {
      auto p = nominal(gait);
      p.variation.lift_speed_factor = spread;
      p.executor.watchdog_margin = 1.7;
      const auto r = run_trial(p, kStreams, "", true);
      ASSERT_GE(r.steps.size(), 2u);
      const auto& s1 = r.steps[1];
      ASSERT_EQ(s1.state, 1);
      const ScissorLift lift(p.body.lift);
      const NimhBattery pack(p.body.battery);
      const double q = 0.3 * p.body.battery.capacity_ah;  // start_dod 0.3, 10 s of electronics
      const auto motors = slowest_lift_motors(p.body.lift_motor, p.variation);
      ASSERT_EQ(motors.size(), 4u);
      const double f = spread.support_lo();
      EXPECT_DOUBLE_EQ(motors[0].resistance_ohm,
                       p.body.lift_motor.resistance_ohm * p.variation.resistance_factor.lo / f);
      const double v0 = pack.terminal_v(q, p.body.electronics_current_a) - p.body.hbridge_drop_v;
      double stall = 0;
      for (const auto& m : motors) stall = std::max(stall, v0 / m.resistance_ohm);
      const double v =
          pack.terminal_v(q, p.body.electronics_current_a + stall) - p.body.hbridge_drop_v;
      double t = 0;
      for (const auto& m : motors)
        t = std::max(t, lift_move_time_s(lift, m, 0.0, +1, p.body.base_mass_kg * 9.81, v));
      EXPECT_NEAR(s1.lift_watchdog_s, 1.7 * t, 0.01 * t) << gait.name << " " << spread.kind;
      EXPECT_GT(s1.state_watchdog_s, s1.lift_watchdog_s);
      // A slower spread gives a longer watchdog (fixed 1 < normal down to 0.7 < U(0.5, 1)).
      EXPECT_GT(s1.lift_watchdog_s, previous) << gait.name << " " << spread.kind;
      previous = s1.lift_watchdog_s;
    }
  }
  auto p = nominal(table_5_1());
  p.executor.lift_timeout_s = 33;
  p.executor.state_timeout_s = 44;
  const auto r = run_trial(p, kStreams, "", true);
  EXPECT_DOUBLE_EQ(r.steps[1].lift_watchdog_s, 33);
  EXPECT_DOUBLE_EQ(r.steps[1].state_watchdog_s, 44);
}

TEST(ClimbTrial, FaultScaleZeroSwitchesEveryHazardOffAndCountsTheExposure) {
  auto p = nominal(table_5_1());
  p.randomize = true;
  p.variation.initial_dod = Distribution::fixed(0.3);
  p.faults = {.scale = 0,
              .bumper_snag_per_contact = 1,
              .lift_jam_per_move = 1,
              .shaft_coupling_per_move = 1,
              .opto_miss_per_limit = 1,
              .stair_switch_stuck_per_event = 1,
              .coupling_disengage_per_drive = 1};
  const auto r = run_trial(p, kStreams);
  EXPECT_EQ(r.outcome, ClimbOutcome::success) << r.cause;
  EXPECT_EQ(r.exposure.lift_moves, 18);  // the nominal climb's opportunities
  EXPECT_EQ(r.exposure.limit_events, 18);
  EXPECT_EQ(r.exposure.riser_contacts, 9);
  EXPECT_EQ(r.exposure.drive_starts, 4);
  EXPECT_GT(r.exposure.switch_events, 20);
  p.faults.scale = 1;
  const auto f = run_trial(p, kStreams);
  EXPECT_NE(f.outcome, ClimbOutcome::success);
  EXPECT_GE(f.failed_robot, 0);
}

TEST(ClimbTrial, PrintedTable51WaitsAtTheStartOnOurSensors) {
  // As printed, state 0 does not drive, so 1F(1) never becomes true: the chain stays at
  // the start until the state watchdog ends the trial. The adapted table climbs.
  const auto r = run_trial(nominal(table_5_1_printed()), kStreams, "", true);
  EXPECT_EQ(r.outcome, ClimbOutcome::stalled);
  EXPECT_EQ(r.mechanism, "no-progress");
  EXPECT_EQ(r.final_state, 0);
  EXPECT_EQ(r.transitions, 1);
  // The state watchdog of a state that moves nothing: margin x the drive to the first riser.
  ASSERT_FALSE(r.steps.empty());
  EXPECT_NEAR(r.time_s, r.steps[0].state_watchdog_s, 1e-6);
  EXPECT_GT(r.time_s, 1.0);
  EXPECT_LT(r.time_s, 5.0);
  EXPECT_EQ(find(r, "contact riser 1"), nullptr);
  // Started at the first riser by hand (state 0 driving), the printed table's state-5
  // condition 3S(0) is where it departs: robot 3 still hangs over tread 1 then, so S_3 = 1
  // and the chain waits in state 5.
  auto t = table_5_1_printed();
  t.states[0].forward = true;
  const auto r5 = run_trial(nominal(t), kStreams, "", true);
  EXPECT_NE(r5.outcome, ClimbOutcome::success);
  EXPECT_EQ(r5.final_state, 5) << r5.cause;
  EXPECT_EQ(run_trial(nominal(table_5_1_adapted()), kStreams).outcome, ClimbOutcome::success);
}

TEST(ClimbTrial, RunsOnASharedKernelAlongsideOtherActivities) {
  // A mission's periodic timer on the same kernel keeps running, the trial's result is
  // the one it has on its own kernel, and the trial leaves no event behind.
  const auto p = faulty();
  const auto alone = run_trial(p, des::RandomStreams(3, 1), "trial/0/");
  des::Simulator sim;
  int ticks = 0;
  std::function<void()> tick = [&] {
    ++ticks;
    sim.schedule(des::Time::s(1), tick);
  };
  sim.schedule(des::Time::ms(500), tick);
  sim.run_until(des::Time::s(7));  // the trial starts part-way through the mission
  const auto shared = run_climb_trial(sim, p, des::RandomStreams(3, 1), "trial/0/");
  EXPECT_EQ(shared.outcome, alone.outcome);
  EXPECT_EQ(shared.time_s, alone.time_s);
  EXPECT_EQ(shared.solver.steps, alone.solver.steps);
  EXPECT_GE(ticks, static_cast<int>(7 + alone.time_s) - 1);
  EXPECT_EQ(sim.pending(), 1u);  // only the mission's next tick
}

TEST(ClimbTrial, SparseKluSolverGivesTheSameClimb) {
  auto p = faulty();
  p.faults = FaultParams{};
  p.variation.initial_dod = Distribution::uniform(0.5, 0.6);
  p.variation.lift_speed_factor = Distribution::normal(1, 0.1, 0.7, 1.3);
  p.coupling_stiffness_n_per_m = 2000;
  p.coupling_slip_force_n = 5;
  const auto dense = run_trial(p, kStreams, "trial/2/");
  p.solver.sparse = true;
  const auto sparse = run_trial(p, kStreams, "trial/2/");
  EXPECT_EQ(sparse.outcome, dense.outcome);
  EXPECT_EQ(sparse.transitions, dense.transitions);
  EXPECT_NEAR(sparse.time_s, dense.time_s, 1e-3 * dense.time_s);
}

TEST(ClimbTrial, SameSeedAndRunGiveIdenticalTrials) {
  ClimbParams p = faulty();
  p.variation.initial_dod = Distribution::uniform(0.6, 0.93);
  p.faults.lift_jam_per_move = 0.02;
  p.faults.opto_miss_per_limit = 0.01;
  const des::RandomStreams a(11, 3), b(11, 3);
  bool any_difference = false;
  for (int t = 0; t < 4; ++t) {
    const std::string prefix = "trial/" + std::to_string(t) + "/";
    const auto r1 = run_trial(p, a, prefix);
    const auto r2 = run_trial(p, b, prefix);
    EXPECT_EQ(r1.outcome, r2.outcome);
    EXPECT_EQ(r1.cause, r2.cause);
    EXPECT_EQ(r1.time_s, r2.time_s);
    EXPECT_EQ(r1.initial_dod, r2.initial_dod);
    EXPECT_EQ(r1.solver.steps, r2.solver.steps);
    const auto other = run_trial(p, des::RandomStreams(12, 3), prefix);
    any_difference = any_difference || other.initial_dod != r1.initial_dod;
  }
  EXPECT_TRUE(any_difference);
}

// Every number a trial reports, for the exact shortcuts' identity checks.
void expect_identical(const ClimbResult& a, const ClimbResult& b) {
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.cause, b.cause);
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.transitions, b.transitions);
  EXPECT_EQ(a.min_bus_v, b.min_bus_v);
  EXPECT_EQ(a.charge_used_ah, b.charge_used_ah);
  EXPECT_EQ(a.solver.steps, b.solver.steps);
  EXPECT_EQ(a.solver.rhs_evaluations, b.solver.rhs_evaluations);
  EXPECT_EQ(a.solver.root_evaluations, b.solver.root_evaluations);
  EXPECT_EQ(a.solver.reinitializations, b.solver.reinitializations);
  EXPECT_EQ(a.kernel_events, b.kernel_events);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].what, b.events[i].what);
    EXPECT_EQ(a.events[i].plant_t, b.events[i].plant_t);  // bit for bit
    EXPECT_EQ(a.events[i].kernel_ns, b.events[i].kernel_ns);
  }
}

ClimbParams varied() {
  ClimbParams p = faulty();
  p.variation.initial_dod = Distribution::uniform(0.6, 0.93);
  p.variation.lift_speed_factor = Distribution::normal(1, 0.1, 0.7, 1.3);
  p.faults.lift_jam_per_move = 0.02;
  return p;
}

TEST(ClimbTrial, OwnSolverOpsGiveTheIdenticalClimb) {
  // solver.own_ops replaces the SUNDIALS library's vector and sparse-matrix loops with
  // the same arithmetic: the trials must agree bit for bit, on both linear solvers.
  for (const bool sparse : {true, false}) {
    ClimbParams p = varied();
    p.solver.sparse = sparse;
    for (int t = 0; t < 3; ++t) {
      const std::string prefix = "trial/" + std::to_string(t) + "/";
      p.solver.own_ops = true;
      const auto own = run_trial(p, kStreams, prefix, true);
      p.solver.own_ops = false;
      const auto library = run_trial(p, kStreams, prefix, true);
      EXPECT_GT(own.solver.steps, 100);
      expect_identical(own, library);
    }
  }
}

TEST(ClimbTrial, AWorkspaceAndKernelCarriedAcrossTrialsGiveFreshTrials) {
  // Trials run one after the other on one kernel with one solver memory give what each
  // gives on its own kernel with a new solver; a change of solver options in between
  // makes the workspace take a new solver.
  ClimbParams p = varied();
  des::Simulator sim;
  ClimbWorkspace workspace;
  const OdeSolver* first = nullptr;
  for (int t = 0; t < 5; ++t) {
    p.solver.sparse = t != 3;
    const std::string prefix = "trial/" + std::to_string(t) + "/";
    const auto carried = run_climb_trial(sim, p, kStreams, prefix, true, &workspace);
    const auto fresh = run_trial(p, kStreams, prefix, true);
    expect_identical(carried, fresh);
    if (t == 0) first = workspace.solver.get();
    if (t == 1) {
      EXPECT_EQ(workspace.solver.get(), first);  // reused, not re-made
    }
  }
  EXPECT_EQ(sim.pending(), 0u);
}

TEST(OdeSolverRebind, RefusesASystemOfAnotherShape) {
  ClimbParams p = nominal(table_5_1());
  auto bodies = [](int n) {
    std::vector<RobotBody> out;
    for (int k = 0; k < n; ++k)
      out.push_back({MotorParams{}, MotorParams{}, ScissorLift(LiftParams{}),
                     NimhBattery(BatteryParams{}), 0.25, 0.35, 0.12, 1.5, 5.5});
    return out;
  };
  ChainPlant three(bodies(3), world::Staircase(p.stairs), 0.1, 0.015, 0.05, 2, 1);
  ChainPlant four(bodies(4), world::Staircase(p.stairs), 0.1, 0.015, 0.05, 2, 1);
  const std::vector<double> y3(three.size(), 0.0), y4(four.size(), 0.0);
  OdeSolver solver(three, 0.0, y3, {.sparse = true});
  EXPECT_THROW(solver.rebind(four, 0.0, y4), SolverError);
  EXPECT_NO_THROW(solver.rebind(three, 0.0, y3));
  EXPECT_EQ(solver.counters().reinitializations, 0);
}

}  // namespace
}  // namespace gremlins::mission
