// Scenario tests of the mission and docking-trials experiments: properties of the science
// over seeds (who leads, whether the chain forms, how ALLIANCE shares the docking class,
// what faults end in), not golden numbers.
#include <gtest/gtest.h>

#include <string>

#include "sim/config_error.hpp"
#include "sim/runner.hpp"

namespace gremlins::sim {
namespace {

const char* const kMission =
    R"({"kind": "mission", "medium": "mac", "alliance": {"delta_slow_per_s": 1.28,
  "phi_s": 120, "lambda_s": [100000, 120, 120, 120, 120, 120, 120, 120]}})";

Json run(std::vector<std::string> sets, std::uint64_t seed = 1) {
  std::vector<Override> o;
  for (const auto& s : sets) o.push_back(parse_override(s));
  ExperimentSpec spec = parse_experiment(kMission, "mission_test.json", o);
  spec.seed = seed;
  return run_experiment(spec, builtin_registry(), nullptr);
}

bool named(const Json& m) {
  const std::string r = m["result"].get<std::string>();
  return r == "done" || r == "time_limit" || r.rfind("failed: ", 0) == 0;
}

// The message of a mission that does not resolve, or "" if it does.
std::string resolve_error(std::vector<std::string> sets) {
  std::vector<Override> o;
  for (const auto& s : sets) o.push_back(parse_override(s));
  try {
    (void)resolve_experiment(parse_experiment(kMission, "mission_test.json", o),
                             builtin_registry());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Mission, CrossFieldConstraintsAreCheckedWhenTheDocumentResolves) {
  // The last power-up must fall within the run (it used to end in time_limit).
  EXPECT_NE(resolve_error({"power_interval_s=1000"})
                .find("key 'power_interval_s': expected power-ups that end before duration_s"),
            std::string::npos);
  EXPECT_EQ(resolve_error({"power_interval_s=899", "duration_s=1800"}), "");
  // The placed leader must stand inside the arena (a 2 m gap put it beyond the -x wall).
  EXPECT_NE(resolve_error({"riser_gap_m=2"})
                .find("key 'riser_gap_m': expected a gap that leaves the placed leader inside"),
            std::string::npos);
  // ... of the arena as scaled with the team (area_per_robot_m2).
  EXPECT_EQ(resolve_error({"riser_gap_m=2", "robots=20"}), "");
  // One pack for docking and climbing.
  EXPECT_NE(resolve_error({"world.drive.battery.capacity_ah=3"})
                .find("key 'climb_params.body.battery.capacity_ah': expected the capacity of "
                      "world.drive.battery.capacity_ah (3 Ah)"),
            std::string::npos);
  EXPECT_EQ(resolve_error({"world.drive.battery.capacity_ah=3", "climb=false"}), "");
  EXPECT_EQ(resolve_error(
                {"world.drive.battery.capacity_ah=3", "climb_params.body.battery.capacity_ah=3"}),
            "");
}

TEST(Mission, FirstRobotPoweredIsMacLeader) {
  // Thesis 7.2: with robots powered 2 s apart the first one powered leads the frames.
  for (std::uint64_t s = 1; s <= 8; ++s) {
    const Json m = run({"climb=false", "duration_s=15"}, s)["metrics"];
    ASSERT_FALSE(m["election_time_s"].is_null()) << "seed " << s;
    EXPECT_EQ(m["mac_leader"], 0) << "seed " << s;
  }
}

TEST(Mission, WithTheOptionTheMacRoleFollowsTheDockingLeader) {
  for (std::uint64_t s = 1; s <= 3; ++s) {
    const Json m = run({"climb=false", "mac_follows_docking_leader=true"}, s)["metrics"];
    ASSERT_FALSE(m["chain_time_s"].is_null()) << "seed " << s;
    EXPECT_EQ(m["mac_leader"], 0) << "seed " << s;
    EXPECT_GE(m["mac_handovers"].get<int>(), 1) << "seed " << s;
    // The run ends at the last dock, so the frames are led by the first dock's follower.
    EXPECT_EQ(m["mac_leader_final"], m["docks"][0]["follower"]) << "seed " << s;
  }
  const Json off = run({"climb=false"})["metrics"];
  EXPECT_EQ(off["mac_handovers"], 0);
  EXPECT_EQ(off["mac_leader_final"], off["mac_leader"]);
}

TEST(Mission, TenRobotsFormTheWholeChain) {
  // As experiments/mission.json: the search sets neither yield to nor wait for peers, and
  // the request waits and ALLIANCE times grow with the 2.9 s frame of ten robots. With the
  // searchers yielding to each other (delta_slow 1.28, psi 10 for every set) seeds 1 and 2
  // made 5 and 7 of the 9 docks in 1800 s; before the frame scaling, 3. Before the
  // searches' jam escape, three robots wedged against each other on seed 1 pressed until
  // they browned out.
  for (std::uint64_t s = 1; s <= 4; ++s) {
    const Json m = run({"climb=false", "robots=10", "world.prediction.horizon_s=0.5",
                        "alliance.delta_slow_per_s=[1.28,12.8,12.8,1.28,1.28,1.28,1.28,1.28]",
                        "alliance.psi_s=[10,120,120,10,10,10,10,10]"},
                       s)["metrics"];
    EXPECT_EQ(m["result"], "done") << "seed " << s;
    EXPECT_EQ(m["docks"].size(), 9u) << "seed " << s;
  }
}

TEST(Mission, ThirtyRobotsFormTheWholeChainWithFullPacksAndAClearLane) {
  // As experiments/team-mission-30.json, on full 350 mAh packs (the file has 700 mAh
  // cells for the climb). At initial_dod 0.6 the electronics' 120 mA
  // empties the packs before the 29th dock; with robots waiting where they saw the
  // leader, the next robot's route round the chain runs into them (wait_lane_m 0: the
  // chain formed on 3 of seeds 1-4, and not on seed 1).
  const Json m = run({"climb=false", "robots=30", "world.prediction.horizon_s=0.5",
                      "alliance.delta_slow_per_s=[1.28,12.8,12.8,1.28,1.28,1.28,1.28,1.28]",
                      "alliance.psi_s=[10,120,120,10,10,10,10,10]", "duration_per_robot_s=200",
                      "initial_dod=0", "wait_lane_m=0.5"},
                     1)["metrics"];
  EXPECT_EQ(m["result"], "done");
  EXPECT_EQ(m["docks"].size(), 29u);
  EXPECT_TRUE(m["fault_events"].empty());
}

TEST(Mission, TheLeaderIsPlacedOnTheStairsCentreLine) {
  // The placement drive curves (the motors differ): at 30 robots the leader drives 2.4 m
  // and used to stop 0.24 m off the centre line, at the edge of the 0.5 m riser.
  for (std::uint64_t s = 1; s <= 3; ++s) {
    const Json m = run({"climb=false", "robots=30", "duration_s=300"}, s)["metrics"];
    ASSERT_FALSE(m["placement_error_m"].is_null()) << "seed " << s;
    EXPECT_LE(m["placement_error_m"].get<double>(), 0.005) << "seed " << s;
    EXPECT_LE(m["placement_heading_error_rad"].get<double>(), 0.002) << "seed " << s;
  }
}

TEST(Mission, TheReceiverModulesNoiseReachesTheSets) {
  // world.ir_noise applies to the latch the sets read: receivers that miss nearly every
  // burst (0.999^50 per 50 ms poll) hardly ever see the leader, and nobody docks.
  const Json deaf =
      run({"climb=false", "duration_s=400", "world.ir_noise.miss_probability=0.999"})["metrics"];
  EXPECT_TRUE(deaf["docks"].empty());
  const Json m = run({"climb=false", "duration_s=400"})["metrics"];
  EXPECT_FALSE(m["docks"].empty());
}

TEST(Mission, ThreeRobotsFormTheChainAndStartTheClimb) {
  const Json m = run({})["metrics"];
  ASSERT_FALSE(m["chain_time_s"].is_null());
  EXPECT_EQ(m["docks"].size(), 2u);
  EXPECT_NE(m["climb"]["outcome"], "not_started");
  EXPECT_TRUE(named(m));
  // The climb starts from what docking left: the docking phase drew charge.
  for (const auto& c : m["charge_used_ah"]) EXPECT_GT(c["docking"].get<double>(), 0);
}

TEST(Mission, TheCountedSweepNavigationFormsTheChainOnMostSeeds) {
  // sets.navigate=sweep: navigate-to-rear from the receivers and encoders alone (figure
  // 5.9's counted sweep, navigate_sweep.hpp), no leader estimate. Attempts fail more often
  // than with the estimate (contacts while sweeping, the fine beam missed), but ALLIANCE
  // retries and the chain still forms on most seeds.
  int formed = 0;
  for (std::uint64_t s = 1; s <= 6; ++s) {
    const Json m = run({"climb=false", "sets.navigate=sweep"}, s)["metrics"];
    EXPECT_TRUE(named(m)) << "seed " << s;
    if (m["chain_time_s"].is_null()) continue;
    ++formed;
    EXPECT_EQ(m["docks"].size(), 2u) << "seed " << s;
  }
  EXPECT_GE(formed, 4);
}

TEST(Mission, ARobotThatCannotAlignIsOvertakenAndTheChainStillForms) {
  // Robot 1's estimate is 2 cm off for 200 s: its attempts fail and, on most seeds, robot
  // 2 docks first. Seeds where robot 1 is itself the (MAC and so docking) leader do not
  // exercise the fault and are skipped. Robot 2 is not always first: when robot 1 has
  // retreated next to the leader, robot 2's navigation can run into it (contact fails
  // navigate-to-rear), and a search can stall at the riser. The chain formed on all eight
  // seeds when last measured (one is allowed to miss: robot 2 used to end pinned at the
  // arena's edge on one).
  int applicable = 0, overtaken = 0, formed = 0;
  for (std::uint64_t s = 1; s <= 8; ++s) {
    const Json m =
        run({"climb=false", "faults.misaligned_robot=1", "faults.misaligned_until_s=200"},
            s)["metrics"];
    if (m["mac_leader"] == 1) continue;
    ++applicable;
    formed += !m["chain_time_s"].is_null();
    EXPECT_GE(m["failed_class_activations"].get<int>(), 1) << "seed " << s;
    ASSERT_FALSE(m["docks"].empty()) << "seed " << s;
    overtaken += m["docks"][0]["follower"] != 1;
  }
  ASSERT_GE(applicable, 5);
  EXPECT_GE(formed, applicable - 1);
  EXPECT_GE(2 * overtaken, applicable);
}

TEST(Mission, TwoInTheDockingClassOnlyBrieflyDuringATakeover) {
  for (std::uint64_t s = 1; s <= 6; ++s) {
    const Json m = run({"climb=false"}, s)["metrics"];
    ASSERT_TRUE(m["frame_period_s"].is_number()) << "seed " << s;
    const double frame = m["frame_period_s"].get<double>();
    EXPECT_LE(m["max_in_docking_class"].get<int>(), 2) << "seed " << s;
    // psi plus one frame, plus one motivation update to act on the board.
    EXPECT_LE(m["max_docking_overlap_s"].get<double>(), 10 + frame + 0.1) << "seed " << s;
  }
}

TEST(Mission, KillingTheDockingLeaderEndsInANewLeaderOrANamedFailure) {
  for (const char* at : {"faults.kill_at_s=45", "faults.kill_at_s=75"}) {
    const Json m = run({"climb=false", "faults.kill_role=docking_leader", at})["metrics"];
    EXPECT_TRUE(named(m)) << at;
    ASSERT_FALSE(m["fault_events"].empty()) << at;
    const std::string r = m["result"].get<std::string>();
    const bool new_leader = m["fault_events"].size() > 1;
    EXPECT_TRUE(new_leader || r.rfind("failed: docking leader", 0) == 0) << at << ": " << r;
  }
}

TEST(Mission, KillingTheMacLeaderEndsWithANamedResult) {
  const Json m =
      run({"climb=false", "faults.kill_role=mac_leader", "faults.kill_at_s=75"})["metrics"];
  EXPECT_TRUE(named(m));
  EXPECT_FALSE(m["fault_events"].empty());
}

TEST(Mission, ADeafRadioOrABrownOutEndsWithANamedResult) {
  EXPECT_TRUE(named(run({"climb=false", "faults.deaf_robot=2", "faults.deaf_from_s=30",
                         "faults.deaf_for_s=30"})["metrics"]));
  const Json b = run({"climb=false", "faults.brownout_robot=1"})["metrics"];
  EXPECT_TRUE(named(b));
}

// Fault outcomes are records a program can read: {time_s, robot, event, detail}; robot
// "any" matches every robot.
bool has_event(const Json& m, const std::string& event, const Json& robot) {
  for (const auto& e : m["fault_events"]) {
    EXPECT_TRUE(e.is_object());
    if (!e.is_object()) return false;
    EXPECT_TRUE(e.contains("time_s") && e.contains("robot") && e.contains("detail"));
    if (e["event"] == event && (robot == "any" || e["robot"] == robot)) return true;
  }
  return false;
}

TEST(Mission, ARobotThatDiedInsideTheChainDoesNotClimb) {
  // Robot 0 (the MAC leader, at the front of the chain) dies at 80 s, after the first
  // dock: the chain holding it must not climb as if it were alive.
  const Json m = run({"faults.kill_role=mac_leader", "faults.kill_at_s=80"})["metrics"];
  EXPECT_TRUE(has_event(m, "died", 0));
  EXPECT_NE(m["climb"]["outcome"], "success");
  EXPECT_EQ(m["result"].get<std::string>().rfind("failed: robot 0 died inside the chain", 0), 0u)
      << m["result"];
  EXPECT_EQ(m["dead_robots"], Json::array({0}));
}

TEST(Mission, ARoleFaultThatFindsNobodyIsRecordedAsNotApplied) {
  // At 20 s nobody is in the docking class yet.
  const Json m = run({"climb=false", "faults.kill_role=docking", "faults.kill_at_s=20"})["metrics"];
  EXPECT_TRUE(has_event(m, "not_applied", nullptr));
  EXPECT_TRUE(m["dead_robots"].empty());
}

TEST(Mission, TheSurvivorsFinishTheChainWithoutADeadDockingRobot) {
  // Robot 1 dies while it docks (45 s): robot 2 docks to robot 0 and the two-robot chain
  // climbs with the gait for two, instead of waiting out the time limit.
  const Json m = run({"faults.kill_role=docking", "faults.kill_at_s=45"})["metrics"];
  EXPECT_TRUE(has_event(m, "died", 1));
  EXPECT_EQ(m["result"], "done");
  EXPECT_EQ(m["climb"]["robots"], Json::array({0, 2}));
  EXPECT_EQ(m["climb"]["gait"], "generated");    // the configured table is for three
  EXPECT_EQ(m["climb"]["gait_used"], "wave-2");  // the travelling wave for the chain's size
  EXPECT_EQ(m["climb"]["outcome"], "success");
  EXPECT_LT(m["simulated_s"].get<double>(), 1800);
}

TEST(Mission, ADeadDockingLeaderHandsOverOrEndsTheMissionByName) {
  const Json m =
      run({"climb=false", "faults.kill_role=docking_leader", "faults.kill_at_s=75"})["metrics"];
  const std::string r = m["result"].get<std::string>();
  EXPECT_TRUE(has_event(m, "new_docking_leader", "any") ||
              r.rfind("failed: docking leader", 0) == 0)
      << r;
}

TEST(Mission, WhenNobodyIsLeftToDockTheMissionEndsByName) {
  const Json m =
      run({"robots=2", "climb=false", "faults.kill_robot=1", "faults.kill_at_s=30"})["metrics"];
  EXPECT_EQ(m["result"].get<std::string>().rfind("failed: no robot left to dock", 0), 0u)
      << m["result"];
  EXPECT_LT(m["simulated_s"].get<double>(), 31);
}

TEST(Mission, RandomPlacementThatCannotKeepRobotsApartEndsByName) {
  const Json m = run({"robots=40", "world.arena.area_per_robot_m2=0",
                      "world.arena.chain_margin_m=-1", "climb=false"})["metrics"];
  EXPECT_EQ(m["result"].get<std::string>().rfind("failed: placement", 0), 0u) << m["result"];
  EXPECT_EQ(m["simulated_s"].get<double>(), 0);
}

TEST(Mission, TheResultSaysWhichAllianceValuesRanAndTheRescalingCanBeSwitchedOff) {
  // At 10 robots the frame (about 3 s) is longer than reference_frame_s: the docking
  // class's delta_slow (1.28/s in kMission) runs slower, and the result says so.
  const Json scaled =
      run({"robots=10", "climb=false", "duration_s=120"})["metrics"]["alliance_as_run"];
  ASSERT_TRUE(scaled.is_object());
  EXPECT_TRUE(scaled["frame_scaled"].get<bool>());
  EXPECT_GT(scaled["slow_factor"].get<double>(), 1.5);
  const double ds = scaled["sets"][3]["delta_slow_per_s"].get<double>();  // determine-rel.-pos.
  EXPECT_NEAR(ds * scaled["slow_factor"].get<double>(), 1.28, 1e-9);
  const Json plain = run({"robots=10", "climb=false", "duration_s=120",
                          "frame_scaled_alliance=false"})["metrics"]["alliance_as_run"];
  EXPECT_FALSE(plain["frame_scaled"].get<bool>());
  EXPECT_EQ(plain["sets"][3]["delta_slow_per_s"].get<double>(), 1.28);
  EXPECT_EQ(plain["tau_s"].get<double>(), 5);
}

// The resolved config of kMission with team_rules on and `sets`.
Json team_config(std::vector<std::string> sets) {
  sets.push_back("team_rules=true");
  std::vector<Override> o;
  for (const auto& s : sets) o.push_back(parse_override(s));
  return resolve_experiment(parse_experiment(kMission, "mission_test.json", o), builtin_registry());
}

TEST(Mission, TeamRulesFillInWhatTheFileLeavesOutAndNothingElse) {
  const Json c = team_config({"robots=50"});
  EXPECT_EQ(c["duration_per_robot_s"].get<double>(), 300);
  EXPECT_EQ(c["initial_dod"].get<double>(), 0);
  EXPECT_EQ(c["wait_lane_m"].get<double>(), 0.5);
  EXPECT_EQ(c["climb_params"]["gait"].get<std::string>(), "wave-50");
  // 4 x 0.12 A x 50 x 300 s = 2 Ah: six 0.377 Ah packs in parallel, in both batteries.
  EXPECT_NEAR(c["world"]["drive"]["battery"]["capacity_ah"].get<double>(), 6 * 0.377, 1e-12);
  EXPECT_NEAR(c["climb_params"]["body"]["battery"]["resistance_ohm"].get<double>(), 0.0854 / 6,
              1e-12);
  EXPECT_EQ(c["world"]["prediction"]["horizon_s"].get<double>(), 0.5);
  // What the file or --set gives wins.
  const Json d = team_config({"robots=50", "duration_per_robot_s=10", "wait_lane_m=0"});
  EXPECT_EQ(d["duration_per_robot_s"].get<double>(), 10);
  EXPECT_EQ(d["wait_lane_m"].get<double>(), 0);
  // A small team keeps the thesis's defaults where the rules say so.
  const Json e = team_config({"robots=3"});
  EXPECT_EQ(e["initial_dod"].get<double>(), 0.6);
  EXPECT_EQ(e["wait_lane_m"].get<double>(), 0);
  EXPECT_NE(resolve_error({"team_rules=true", "robots=2.5"}).find("key 'robots'"),
            std::string::npos);
}

TEST(Mission, ValidateNamesTheKeysTheMissionRescales) {
  const ExperimentKind* k = builtin_registry().find("mission");
  ASSERT_NE(k, nullptr);
  const Json set = Json::parse(R"({"alliance": {"psi_s": 4, "theta": 100}})");
  const auto w = k->overridden(set);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].rfind("alliance.psi_s: raised to psi_frames", 0), 0u) << w[0];
  Json off = set;
  off["frame_scaled_alliance"] = false;
  EXPECT_TRUE(k->overridden(off).empty());
  const Json gait = Json::parse(R"({"robots": 4, "climb_params": {"gait": "wave-6"}})");
  ASSERT_EQ(k->overridden(gait).size(), 1u);
  EXPECT_NE(k->overridden(gait)[0].find("generated travelling wave for the chain's size runs "
                                        "(wave-4 when the whole team docks)"),
            std::string::npos)
      << k->overridden(gait)[0];
}

TEST(Alliance, TheThesisVariantSelectsThePrintedReadingsAndExplicitKeysWin) {
  const auto alliance = [](const char* doc) {
    return resolve_experiment(parse_experiment(doc, "t.json", {}), builtin_registry())["alliance"];
  };
  const Json r = alliance(R"({"kind": "alliance-takeover"})");
  EXPECT_EQ(r["variant"], "refined");
  EXPECT_EQ(r["phi_from"], "set");
  EXPECT_EQ(r["reset"], "per_set");
  EXPECT_EQ(r["progress_divisor"], "one_plus_gamma");
  EXPECT_EQ(r["claims"], "latest_board");
  EXPECT_EQ(r["acquiesce"], "later_claims");
  EXPECT_EQ(r["class_weights"].get<double>(), 0.1);
  const Json t = alliance(R"({"kind": "alliance-takeover", "alliance": {"variant": "thesis"}})");
  EXPECT_EQ(t["phi_from"], "task");
  EXPECT_EQ(t["reset"], "once_per_peer");
  EXPECT_EQ(t["progress_divisor"], "max_one_gamma");
  EXPECT_EQ(t["claims"], "window");
  EXPECT_EQ(t["acquiesce"], "any_claim");
  EXPECT_EQ(t["class_weights"].get<double>(), 1);
  const Json o = alliance(
      R"({"kind": "mission", "alliance": {"variant": "thesis", "reset": "per_set",
          "class_weights": 0.5}})");
  EXPECT_EQ(o["reset"], "per_set");
  EXPECT_EQ(o["class_weights"].get<double>(), 0.5);
  EXPECT_EQ(o["phi_from"], "task");
  try {
    (void)alliance(R"({"kind": "mission", "alliance": {"claims": "windw"}})");
    ADD_FAILURE() << "a misspelt reading resolved";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'alliance.claims'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean \"window\""), std::string::npos) << e.what();
  }
}

TEST(Mission, SameSeedGivesByteIdenticalMetrics) {
  const Json a = run({}, 3)["metrics"];
  const Json b = run({}, 3)["metrics"];
  EXPECT_EQ(a.dump(), b.dump());
}

TEST(Mission, TheClimbRunAheadOnASecondThreadGivesTheOneThreadResults) {
  // The climb's kernel on a second thread against the two kernels' merged order on one:
  // a climb to the top; a chain member killed half-way up (the climb is replayed up to
  // the death); the time limit in the middle of the climb; a brown-out 27 s into it; the
  // ideal medium, whose kernel runs out of events long before the climb ends; a chain of
  // two (robot 2 died while docking: not the shape the climb's thread prepared a solver
  // for); no climb at all (the time limit first: the thread only prepared); a brown-out
  // at the climb's very start (its trial ends before any of its events).
  const std::vector<std::vector<std::string>> cases = {
      {},
      {"faults.kill_robot=1", "faults.kill_at_s=200"},
      {"duration_s=250"},
      {"initial_dod=0.93"},
      {"medium=ideal"},
      {"faults.kill_robot=2", "faults.kill_at_s=30"},
      {"duration_s=60"},
      {"initial_dod=0.935"}};
  for (const auto& sets : cases) {
    std::vector<Override> o;
    for (const auto& x : sets) o.push_back(parse_override(x));
    const ExperimentSpec spec = parse_experiment(kMission, "mission_test.json", o);
    std::vector<Override> o1 = o;
    o1.push_back(parse_override("climb_thread=false"));
    const ExperimentSpec one = parse_experiment(kMission, "mission_test.json", o1);
    const Json ahead = run_experiment(spec, builtin_registry(), nullptr, RunLimits{0, 0, 2});
    const Json merged = run_experiment(one, builtin_registry(), nullptr, RunLimits{0, 0, 2});
    const Json single = run_experiment(spec, builtin_registry(), nullptr);  // one thread
    const std::string what = sets.empty() ? "default" : sets.front();
    const bool climbed = what != "duration_s=60";
    EXPECT_EQ(ahead["timing"]["climb_thread"].get<bool>(), climbed) << what;
    EXPECT_FALSE(merged["timing"]["climb_thread"].get<bool>()) << what;
    EXPECT_FALSE(single["timing"]["climb_thread"].get<bool>()) << what;
    EXPECT_EQ(ahead["metrics"].dump(), merged["metrics"].dump()) << what;
    EXPECT_EQ(single["metrics"].dump(), merged["metrics"].dump()) << what;
    const Json& m = ahead["metrics"];
    if (sets.empty() || sets.front() == "medium=ideal") {
      EXPECT_EQ(m["climb"]["outcome"], "success") << what;
    } else if (sets.front() == "initial_dod=0.93") {
      EXPECT_EQ(m["climb"]["mechanism"], "brown-out") << what;
      EXPECT_GT(m["climb"]["time_s"].get<double>(), 20) << what;
    } else if (sets.front() == "initial_dod=0.935") {
      EXPECT_EQ(m["climb"]["mechanism"], "brown-out") << what;
      EXPECT_EQ(m["climb"]["time_s"].get<double>(), 0) << what;
    } else if (sets.front() == "faults.kill_robot=2") {
      EXPECT_EQ(m["climb"]["outcome"], "success") << what;
      EXPECT_EQ(m["climb"]["robots"].size(), 2u) << what;
    } else if (!climbed) {
      EXPECT_EQ(m["climb"]["outcome"], "not_started") << what;
    } else if (sets.front() == "faults.kill_robot=1") {
      EXPECT_EQ(m["climb"]["outcome"], "dead_robot") << what;
      EXPECT_NEAR(m["climb"]["time_s"].get<double>(), 200 - m["chain_time_s"].get<double>(), 1e-6);
    } else {
      EXPECT_EQ(m["climb"]["outcome"], "time_limit") << what;
    }
  }
}

TEST(DockingTrials, ResultsDoNotDependOnTheThreadCount) {
  const char* doc = R"({"kind": "docking-trials", "trials": 6, "alliance": {"delta_slow_per_s":
    1.28, "phi_s": 120, "lambda_s": [100000, 120, 120, 120, 120, 120, 120, 120]}})";
  auto go = [&](const char* threads) {
    ExperimentSpec spec = parse_experiment(doc, "t.json", {parse_override(threads)});
    return run_experiment(spec, builtin_registry(), nullptr)["metrics"].dump();
  };
  EXPECT_EQ(go("threads=1"), go("threads=2"));
}

}  // namespace
}  // namespace gremlins::sim
