#include <algorithm>

#include "mission/team_rules.hpp"
#include "sim/experiments/mission_run.hpp"
#include "sim/experiments/robot_params.hpp"
#include "world/arena.hpp"

namespace gremlins::sim {

namespace {

Schema<behavior::MissionSetParams> sets_schema() {
  using P = behavior::MissionSetParams;
  const P d;
  Schema<P> s;
  s.number("poll_s", &P::poll_s, d.poll_s, Bounds::above(0), "s",
           "receivers read this often while a set watches them (assumption: 20 Hz latch poll)");
  s.number("spin_step_rad", &P::spin_step_rad, d.spin_step_rad, Bounds{0, 3.2, true, false}, "rad",
           "find-leader-methodical: spin step (30 deg keeps the 45 deg cones overlapping)");
  s.number("search_leg_m", &P::search_leg_m, d.search_leg_m, Bounds::above(0), "m",
           "find-leader-methodical: leg between two spins (a fifth of the arena)");
  s.number("wander_leg_m", &P::wander_leg_m, d.wander_leg_m, Bounds::above(0), "m",
           "find-leader-wander: longest straight leg");
  s.number("contact_back_m", &P::contact_back_m, d.contact_back_m, Bounds::at_least(0), "m",
           "both searches: reverse this far after a contact before turning (a turn in place "
           "against another robot only presses harder in the contact model)");
  s.number("look_s", &P::look_s, d.look_s, Bounds::above(0), "s",
           "determine-relative-position: wait per quadrant request (must exceed the request "
           "latency; two 0.5 s frames)");
  s.number("standoff_m", &P::standoff_m, d.standoff_m, Bounds::above(0), "m",
           "navigate-to-rear: approach start behind the leader's centre");
  s.number("side_clearance_m", &P::side_clearance_m, d.side_clearance_m, Bounds::above(0), "m",
           "navigate-to-rear: side offset of the waypoints around the leader");
  s.integer("nav_contact_replans", &P::nav_contact_replans, d.nav_contact_replans, 0, 100, "1",
            "navigate-to-rear: after a contact reverse contact_back_m and plan again this many "
            "times at most, then fail (assumption)");
  s.number("nav_sidestep_m", &P::nav_sidestep_m, d.nav_sidestep_m, Bounds::at_least(0), "m",
           "navigate-to-rear: after reversing off a contact step this far aside before "
           "planning again (0: no step)");
  s.integer("nav_passes", &P::nav_passes, d.nav_passes, 1, 10, "1",
            "navigate-to-rear: planning passes (later ones from the approach point)");
  s.boolean("leader_arbitrates", &P::leader_arbitrates, d.leader_arbitrates,
            "the docking leader serves one partner, answers it \"accept\" and other claimants "
            "\"busy\" (a takeover only after theta / delta_slow; an extension of 5.3.1)");
  s.number("accept_wait_s", &P::accept_wait_s, d.accept_wait_s, Bounds::above(0), "s",
           "with leader_arbitrates, determine-relative-position waits at most this long "
           "after its look for the leader's accept (raised to two frame periods)");
  s.choice("navigate", &P::navigate, d.navigate,
           {{"estimate", behavior::NavigateMethod::estimate},
            {"sweep", behavior::NavigateMethod::sweep}},
           "navigate-to-rear: steps 1-3 of figure 5.9 by their outcome (the leader estimate) "
           "or the counted sweep driven by the receivers and encoders");
  s.number("sweep_max_m", &P::sweep_max_m, d.sweep_max_m, Bounds::above(0), "m",
           "navigate sweep: longest watched leg before the set fails (the arena's side)");
  s.number("sweep_search_m", &P::sweep_search_m, d.sweep_search_m, Bounds::above(0), "m",
           "navigate sweep: the fine beam is looked for this far either way");
  s.number("sweep_close_m", &P::sweep_close_m, d.sweep_close_m, Bounds::above(0), "m",
           "navigate sweep: step towards the leader when a sweep reaches the boundary");
  s.integer("sweep_closes", &P::sweep_closes, d.sweep_closes, 0, 100, "1",
            "navigate sweep: boundary restarts before the set fails");
  s.number("rear_beam_half_angle_deg", &P::rear_beam_half_angle_deg, d.rear_beam_half_angle_deg,
           Bounds{0, 90, false, false}, "deg",
           "navigate sweep: the rear quadrant's half-angle, for the distance from the chord");
  s.number("beam_lost_s", &P::beam_lost_s, d.beam_lost_s, Bounds::above(0), "s",
           "docking-approach: the fine LED may be unseen this long");
  s.number("align_back_m", &P::align_back_m, d.align_back_m, Bounds::above(0), "m",
           "docking-align: reverse distance");
  s.number("align_turn_rad", &P::align_turn_rad, d.align_turn_rad, Bounds::above(0), "rad",
           "docking-align: turn toward the pressed switch (2 deg)");
  s.integer("align_tries", &P::align_tries, d.align_tries, 0, 100, "1",
            "docking-align: re-approaches before the set fails");
  return s;
}

Schema<MissionFaults> faults_schema() {
  using F = MissionFaults;
  const F d;
  Schema<F> s;
  s.integer("kill_robot", &F::kill_robot, d.kill_robot, std::int64_t{-1}, std::int64_t{65534}, "1",
            "robot that dies at kill_at_s (-1: none)");
  s.choice("kill_role", &F::kill_role, d.kill_role,
           {{"none", mission::KillRole::none},
            {"docking_leader", mission::KillRole::docking_leader},
            {"mac_leader", mission::KillRole::mac_leader},
            {"docking", mission::KillRole::docking}},
           "pick the robot that dies by its role at kill_at_s instead of by id");
  s.number("kill_at_s", &F::kill_at_s, d.kill_at_s, Bounds::at_least(0), "s", "time of death");
  s.integer("deaf_robot", &F::deaf_robot, d.deaf_robot, std::int64_t{-1}, std::int64_t{65534}, "1",
            "robot whose radio is off for a while (-1: none)");
  s.number("deaf_from_s", &F::deaf_from_s, d.deaf_from_s, Bounds::at_least(0), "s",
           "start of the deaf window");
  s.number("deaf_for_s", &F::deaf_for_s, d.deaf_for_s, Bounds::at_least(0), "s",
           "length of the deaf window");
  s.integer("brownout_robot", &F::brownout_robot, d.brownout_robot, std::int64_t{-1},
            std::int64_t{65534}, "1", "robot that starts nearly empty (-1: none)");
  s.number("brownout_dod", &F::brownout_dod, d.brownout_dod, Bounds{0, 1, false, true}, "1",
           "its starting depth of discharge");
  s.integer("misaligned_robot", &F::misaligned_robot, d.misaligned_robot, std::int64_t{-1},
            std::int64_t{65534}, "1", "robot whose approach always ends off-centre (-1: none)");
  s.number("misalignment_m", &F::misalignment_m, d.misalignment_m, Bounds::at_least(0), "m",
           "its lateral offset (beyond the taper's 2 cm it cannot dock)");
  s.number("misaligned_until_s", &F::misaligned_until_s, d.misaligned_until_s, Bounds::at_least(0),
           "s", "the misalignment lasts until then");
  return s;
}

// Sets the dotted `path` of `doc` to `v` unless the document already has it (or has a
// non-object on the way, which the schema then reports).
void set_if_absent(Json& doc, std::string path, const Json& v) {
  std::replace(path.begin(), path.end(), '.', '/');
  const Json::json_pointer at("/" + path);
  try {
    if (!doc.contains(at)) doc[at] = v;
  } catch (const Json::exception&) {
  }
}

// search (one mode or one per robot) and search_policy.
void add_search_params(Schema<MissionConfig>& s) {
  using C = MissionConfig;
  const C d;
  s.custom(
      "search", &C::search, d.search, "string | [string per robot]", "",
      "\"methodical\" or \"wander\", or a list of one per robot",
      [](const Json& v, const ConfigSource& src, const std::string& path) {
        const Json list = v.is_array() ? v : Json::array({v});
        if (list.empty()) src.fail(path, "a search mode or a non-empty list of them", &v);
        std::vector<mission::SearchMode> out;
        for (std::size_t k = 0; k < list.size(); ++k) {
          std::string p = path;
          if (v.is_array()) (p += '[') += std::to_string(k) += ']';
          if (list[k] != "methodical" && list[k] != "wander")
            src.fail(p, "one of \"methodical\", \"wander\"", &list[k]);
          out.push_back(list[k] == "wander" ? mission::SearchMode::wander
                                            : mission::SearchMode::methodical);
        }
        return out;
      },
      [](const std::vector<mission::SearchMode>& m) {
        Json a = Json::array();
        for (const auto x : m)
          a.push_back(x == mission::SearchMode::wander ? "wander" : "methodical");
        return m.size() == 1 ? a[0] : a;
      },
      "find-leader set each robot uses (thesis 5.3.1 gives both; 7.2's robot 2 searched "
      "methodically, robot 3 wandered): one for every robot, or a list of one per robot");
  s.choice("search_policy", &C::search_policy, d.search_policy,
           {{"concurrent", mission::SearchPolicy::concurrent},
            {"sequential", mission::SearchPolicy::sequential}},
           "\"concurrent\": every robot that has not found the leader searches (5.3.1 step 4: "
           "\"all of the remaining robots ... select either\" search); \"sequential\": a "
           "robot's search is inhibited while it hears a peer in the docking class (7.2: robot 2 "
           "\"began inhibiting the activation of docking-related behavior sets in Robot 3\"; "
           "5.4.1). The thesis says both (docs/behavior.md, \"Search policy\")");
}

}  // namespace

Json apply_team_rules(const Json& params, const ConfigSource& src) {
  const auto it = params.find("team_rules");
  if (it == params.end() || *it != Json(true)) return params;
  std::int64_t n = 3;
  if (const auto r = params.find("robots"); r != params.end()) {
    if (!r->is_number_integer() || r->get<std::int64_t>() < 2 || r->get<std::int64_t>() > 1000)
      src.fail("robots", "an integer in [2, 1000] (team_rules derive the settings from it)", &*r);
    n = r->get<std::int64_t>();
  }
  const mission::TeamSettings t = mission::team_settings(n);
  Json p = params;
  set_if_absent(p, "duration_per_robot_s", t.duration_per_robot_s);
  if (t.initial_dod) set_if_absent(p, "initial_dod", *t.initial_dod);
  for (const std::string b : {"world.drive.battery.", "climb_params.body.battery."}) {
    set_if_absent(p, b + "capacity_ah", t.capacity_ah);
    set_if_absent(p, b + "exp_rate_per_ah", t.exp_rate_per_ah);
    set_if_absent(p, b + "resistance_ohm", t.resistance_ohm);
  }
  if (t.wait_lane_m) set_if_absent(p, "wait_lane_m", *t.wait_lane_m);
  if (t.gait) set_if_absent(p, "climb_params.gait", *t.gait);
  if (t.climb_max_time_s) set_if_absent(p, "climb_params.executor.max_time_s", *t.climb_max_time_s);
  if (t.prediction_horizon_s)
    set_if_absent(p, "world.prediction.horizon_s", *t.prediction_horizon_s);
  return p;
}

Schema<MissionConfig> mission_schema(bool docking_trials) {
  using C = MissionConfig;
  const C d;
  Schema<C> s;
  s.integer("robots", &C::robots, d.robots, std::int64_t{2}, std::int64_t{1000}, "1",
            "team size (thesis: 3)");
  s.number("power_interval_s", &C::power_interval_s, d.power_interval_s, Bounds::at_least(0), "s",
           "robots are powered up this far apart, in id order (thesis set-up: 2 s)");
  s.number("duration_s", &C::duration_s, d.duration_s, Bounds::above(0), "s",
           "longest mission (then the result is time_limit), unless duration_per_robot_s "
           "makes it longer");
  s.number("duration_per_robot_s", &C::duration_per_robot_s, d.duration_per_robot_s,
           Bounds::at_least(0), "s",
           "the mission may last duration_per_robot_s x robots when that is longer than "
           "duration_s (docks come one after another: about 75 s each at 10 robots, "
           "100-180 s at 30, about 350 s at 100). Default 0, off; the team experiments use "
           "200 and 400 s with full packs: at initial_dod 0.6 the electronics' 120 mA alone "
           "empties a 350 mAh pack in about 70 minutes, so a longer limit only adds "
           "brown-outs");
  add_search_params(s);
  s.number("initial_dod", &C::initial_dod, d.initial_dod, Bounds{0, 1, false, true}, "1",
           "depth of discharge of every pack at power-up (assumption: so that the climb starts "
           "inside the calibrated 0.65-0.93 range after docking)");
  s.number("drive_duty", &C::drive_duty, d.drive_duty, Bounds{0, 1, true, false}, "1",
           "wheel duty of straight legs (assumption: about 8 cm/s)");
  s.number("turn_duty", &C::turn_duty, d.turn_duty, Bounds{0, 1, true, false}, "1",
           "wheel duty of turns in place (assumption)");
  s.number("estimate_position_sd_m", &C::estimate_position_sd_m, d.estimate_position_sd_m,
           Bounds::at_least(0), "m",
           "sd of each coordinate of the leader estimate (the outcome of figure 5.9 steps 1-3; "
           "assumption, sets how often a dock misses the 2 cm taper)");
  s.number("estimate_heading_sd_rad", &C::estimate_heading_sd_rad, d.estimate_heading_sd_rad,
           Bounds::at_least(0), "rad", "sd of the estimate's heading (assumption)");
  s.number("dock_duration_s", &C::dock_duration_s, d.dock_duration_s, Bounds::above(0), "s",
           "perform-dock: lift up, plate down, coupling screw (assumption)");
  s.number("dock_current_a", &C::dock_current_a, d.dock_current_a, Bounds::at_least(0), "A",
           "perform-dock: lift and screw motor current drawn from the pack (assumption)");
  s.number("riser_gap_m", &C::riser_gap_m, d.riser_gap_m, Bounds::above(0), "m",
           "placement: the leader's front stops this far from the riser (climb model's "
           "first_face_m)");
  s.number("decouple_s", &C::decouple_s, d.decouple_s, Bounds::at_least(0), "s",
           "decoupling: time per coupling screw (assumption)");
  s.boolean("mac_follows_docking_leader", &C::mac_follows_docking_leader,
            d.mac_follows_docking_leader,
            "after each dock the MAC leader hands the frames to the new docking leader "
            "(medium mac; default off: the thesis describes no hand-over)");
  s.number("start_spread_s", &C::start_spread_s, d.start_spread_s, Bounds::at_least(0), "s",
           "each follower's controller starts U(0, start_spread_s) after the placement "
           "(assumption: the robots notice the end of the placement at different times; with "
           "0 every follower claims the docking class within one board period of the others)");
  s.number("retreat_back_m", &C::retreat_back_m, d.retreat_back_m, Bounds::at_least(0), "m",
           "after a failed attempt the robot reverses this far (assumption)");
  s.number("retreat_side_m", &C::retreat_side_m, d.retreat_side_m, Bounds::at_least(0), "m",
           "then turns left and drives this far, off the leader's centre line, so that it "
           "does not block the next approach (assumption; the thesis's failed robot waits "
           "behind the leader)");
  s.number("wait_lane_m", &C::wait_lane_m, d.wait_lane_m, Bounds::at_least(0), "m",
           "a robot that found the leader (or retreated from a failed attempt) and waits "
           "drives out of the lane within this of "
           "the docking leader's centre line (assumption, an extension of 5.3.1; 0: it waits "
           "where it saw the leader, as the thesis's robots do)");
  s.number("wait_behind_m", &C::wait_behind_m, d.wait_behind_m, Bounds::at_least(0), "m",
           "the lane starts this far behind the approach point (sets.standoff_m)");
  s.number("look_frames", &C::look_frames, d.look_frames, Bounds::at_least(0), "1",
           "determine-relative-position waits max(sets.look_s, look_frames x the request "
           "latency) per quadrant request; the latency is the MAC frame period measured when "
           "docking starts (0.9 s at 3 robots, 8 s at 30, 20 s at 100), so the leader's "
           "quadrant change arrives before the latch is reset at half the wait (0, off: the "
           "look starts only once the request is on the air, which already covers that)");
  s.number("tau_frames", &C::tau_frames, d.tau_frames, Bounds::at_least(0), "1",
           "alliance.tau_s is raised to tau_frames x the request latency (the MAC frame period "
           "when docking starts): a board is heard once per frame, so with tau below a frame "
           "a robot that is docking looks gone between two of its boards (2: one board may be "
           "lost)");
  s.number("psi_frames", &C::psi_frames, d.psi_frames, Bounds::at_least(0), "1",
           "alliance.psi_s of every set is raised to psi_frames x the same latency (at most "
           "lambda_s): robots that claim the docking class within one frame of each other "
           "hear each other's claims a frame late and must not all yield before that");
  s.number("reference_frame_s", &C::reference_frame_s, d.reference_frame_s, Bounds::above(0), "s",
           "the frame period the docking class's ALLIANCE times are meant for (the 3-robot "
           "frame, 0.9 s); with a longer frame period P measured when docking starts, the "
           "class's delta_slow is divided and its phi and lambda are multiplied by "
           "P / reference_frame_s, because a dock is a chain of requests one frame each: "
           "otherwise at 30 robots (8 s frames) every dock outlasts the takeover time");
  s.boolean("frame_scaled_alliance", &C::frame_scaled_alliance, d.frame_scaled_alliance,
            "the docking class's ALLIANCE times follow the request latency measured when "
            "docking starts (tau_frames, psi_frames, reference_frame_s); false: the alliance "
            "group's values run as given. The result's alliance_as_run reports what ran "
            "either way");
  s.number("trace_pose_rate_hz", &C::trace_pose_rate_hz, d.trace_pose_rate_hz,
           Bounds::between(0.01, 1000), "1/s",
           "with --trace, moving robots' poses and every robot's battery are written this "
           "often; the climb samples its state (and its solver stops) this often, traced or "
           "not, so a trace changes no result; the climb's figures move with the rate within "
           "the solver tolerance (docs/trace.md)");
  s.group("world", &C::world, world_schema(), "docking world and drive plant (docs/world.md)");
  s.group("sets", &C::sets, sets_schema(), "behaviour set parameters (docs/behavior.md)");
  s.group("alliance", &C::alliance, alliance_schema(), "ALLIANCE parameters");
  s.group("faults", &C::faults, faults_schema(), "injected faults");
  add_medium_params(s);
  if (docking_trials) {
    s.integer("trials", &C::trials, d.trials, std::int64_t{1}, std::int64_t{1'000'000}, "1",
              "missions (without the climb)");
    s.integer("threads", &C::threads, d.threads, std::int64_t{0}, std::int64_t{1024}, "1",
              "worker threads (0 = every hardware thread); results do not depend on it");
  } else {
    s.boolean("climb", &C::climb, d.climb, "climb once the chain has formed");
    s.boolean("climb_thread", &C::climb_thread, d.climb_thread,
              "the climb's own kernel runs ahead on a second thread while the radio and the "
              "rest of the mission run on this one, where the run may use two threads (a "
              "single `gremlins run`, or a sweep with at most half as many jobs as hardware "
              "threads) and it neither traces nor has event or wall limits: identical results "
              "(the climb reads nothing of the rest until it ends; a chain member that dies "
              "during it replays the climb up to that instant); false: one thread. "
              "timing.climb_thread says which ran");
    s.boolean("team_rules", &C::team_rules, d.team_rules,
              "fill in what a team of `robots` needs and the file does not set, by documented "
              "rules: duration_per_robot_s 150 + 3 N, full packs of enough cells in parallel "
              "for four times the electronics' draw over the time limit, wait_lane_m 0.5 from 10 "
              "robots, the generated wave gait above 5, a long climb limit, a shorter "
              "prediction horizon from 30 (mission/team_rules.hpp, docs/behavior.md "
              "\"One team experiment for every size\"); the config shows every value that ran");
    s.group("climb_params", &C::climb_params, climb_schema<ClimbParams>(),
            "climbing model (ClimbTrial; robots and start charge come from the mission)");
  }
  return s;
}

void check_mission(const MissionConfig& c, const ConfigSource& src) {
  check_world_config(c.world, src, "world");
  check_alliance(c.alliance, static_cast<std::size_t>(c.robots), 8, src, "alliance");
  // As run: at least one request field in the data message (mission/mission.cpp).
  AllianceMedium as_run = c;
  as_run.mac.request_fields = std::max(as_run.mac.request_fields, 1);
  check_medium(as_run, static_cast<std::size_t>(c.robots), c.limit_s(), src);
  // The climb starts from the charge docking left: one pack, one capacity.
  if (c.climb && c.climb_params.body.battery.capacity_ah != c.world.drive.battery.capacity_ah) {
    const Json got = c.climb_params.body.battery.capacity_ah;
    src.fail("climb_params.body.battery.capacity_ah",
             "the capacity of world.drive.battery.capacity_ah (" +
                 format_number(c.world.drive.battery.capacity_ah) +
                 " Ah): the climb starts from the charge the docking phase left in that pack",
             &got);
  }
  const auto check_id = [&](std::int64_t id, const char* key) {
    if (id >= c.robots) {
      const Json got = id;
      src.fail(std::string("faults.") + key, "-1 or a robot id below robots", &got);
    }
  };
  if (c.search.size() != 1 && c.search.size() != static_cast<std::size_t>(c.robots)) {
    const Json got = c.search.size();
    src.fail("search", "one mode, or a list of one per robot (" + std::to_string(c.robots) + ")",
             &got);
  }
  check_id(c.faults.kill_robot, "kill_robot");
  check_id(c.faults.deaf_robot, "deaf_robot");
  check_id(c.faults.brownout_robot, "brownout_robot");
  check_id(c.faults.misaligned_robot, "misaligned_robot");
  // Power-up: the last robot is switched on before the run ends.
  if (c.power_interval_s * static_cast<double>(c.robots - 1) >= c.limit_s()) {
    const Json got = c.power_interval_s;
    src.fail("power_interval_s",
             "power-ups that end before duration_s (the run's end, " + format_number(c.limit_s()) +
                 " s with duration_per_robot_s): (robots - 1) x power_interval_s < that",
             &got);
  }
  // Placement: the docking leader's goal, riser_gap_m in front of the riser, keeps its
  // footprint inside the arena's boundary margin.
  const double side =
      world::arena_side_m(c.world.arena, static_cast<int>(c.robots), c.world.footprint.pitch_m());
  if (c.riser_gap_m + c.world.footprint.length_m + c.world.arena.boundary_margin_m > side) {
    const Json got = c.riser_gap_m;
    src.fail("riser_gap_m",
             "a gap that leaves the placed leader inside the arena: riser_gap_m + "
             "world.footprint.length_m + world.arena.boundary_margin_m <= the arena's side (" +
                 format_number(side) + " m)",
             &got);
  }
  if (c.sets.look_s <= c.ideal.latency_s && c.medium == mission::MediumKind::ideal) {
    const Json got = c.sets.look_s;
    src.fail("sets.look_s", "longer than ideal.latency_s (a request must arrive first)", &got);
  }
}

}  // namespace gremlins::sim
