#include <optional>
#include <string>

#include "des/progress.hpp"
#include "mission/mission.hpp"
#include "sim/experiments/alliance_world.hpp"
#include "sim/experiments/mission_run.hpp"
#include "sim/experiments/mission_trace.hpp"
#include "sim/run_timer.hpp"

namespace gremlins::sim {

Json fault_event_json(const mission::FaultEvent& e) {
  return {{"time_s", e.time_s},
          {"robot", or_null(e.robot)},
          {"event", mission::fault_event_name(e.event)},
          {"detail", e.detail}};
}

// What ran: the first robot's sets, and `per_robot` too where a robot's values differ
// from the first's (per-robot rows in the alliance group).
Json alliance_as_run_json(const mission::AllianceAsRun& a) {
  const auto sets_json = [](const std::vector<behavior::SetParams>& sets) {
    Json out = Json::array();
    for (const auto& p : sets)
      out.push_back({{"theta", p.theta},
                     {"delta_fast_per_s", p.delta_fast},
                     {"delta_slow_per_s", p.delta_slow},
                     {"phi_s", p.phi_s},
                     {"psi_s", p.psi_s},
                     {"lambda_s", p.lambda_s}});
    return out;
  };
  Json j = {{"frame_scaled", a.frame_scaled},   {"latency_s", a.latency_s},
            {"slow_factor", a.slow_factor},     {"look_s", a.look_s},
            {"accept_wait_s", a.accept_wait_s}, {"acquiesce", a.acquiesce}};
  if (a.sets.empty()) return j;
  j["tau_s"] = a.tau_s.front();
  j["sets"] = sets_json(a.sets.front());
  bool same = true;
  for (std::size_t r = 1; r < a.sets.size() && same; ++r) {
    same = a.tau_s[r] == a.tau_s.front();
    for (std::size_t k = 0; k < a.sets[r].size() && same; ++k) {
      const auto &x = a.sets[r][k], &y = a.sets.front()[k];
      same = x.theta == y.theta && x.delta_fast == y.delta_fast && x.delta_slow == y.delta_slow &&
             x.phi_s == y.phi_s && x.psi_s == y.psi_s && x.lambda_s == y.lambda_s;
    }
  }
  if (!same) {
    Json per = Json::array();
    for (std::size_t r = 0; r < a.sets.size(); ++r)
      per.push_back({{"tau_s", a.tau_s[r]}, {"sets", sets_json(a.sets[r])}});
    j["per_robot"] = per;
  }
  return j;
}

// The docking phase's totals divided by the docks made (null without a dock): what the
// impatience study compares across team sizes.
Json per_dock_json(const mission::MissionResult& r) {
  const auto docks = static_cast<double>(r.docks.size());
  const auto per = [docks](double x) { return docks > 0 ? Json(x / docks) : Json(nullptr); };
  double charge = 0;
  for (const auto& q : r.charge_used_ah) charge += q.docking;
  return {{"docks", r.docks.size()},
          {"failed_class_activations", per(r.failed_class_activations)},
          {"redundant_activations", per(r.redundant_activations)},
          {"takeovers", per(r.takeovers)},
          {"docking_overlap_s", per(r.docking_overlap_s)},
          {"charge_ah", per(charge)}};
}

Json mission_metrics(const mission::MissionResult& r) {
  Json m;
  m["robots"] = r.robots;
  m["result"] = r.result;
  m["election_time_s"] = or_null(r.election_time_s);
  m["mac_leader"] = or_null(r.mac_leader);
  m["mac_leader_final"] = or_null(r.mac_leader_final);
  m["mac_handovers"] = r.mac_handovers;
  m["placement_done_s"] = or_null(r.placement_done_s);
  m["placement_error_m"] = or_null(r.placement_error_m);
  m["placement_heading_error_rad"] = or_null(r.placement_heading_error_rad);
  Json docks = Json::array();
  for (const auto& d : r.docks) {
    docks.push_back({{"start_s", d.start_s},
                     {"duration_s", d.end_s - d.start_s},
                     {"failed_class_activations", d.failed_class_activations},
                     {"redundant_activations", d.redundant_activations},
                     {"takeovers", d.takeovers},
                     {"follower", d.follower},
                     {"leader", d.leader}});
  }
  m["docks"] = docks;
  m["failed_class_activations"] = r.failed_class_activations;
  m["redundant_activations"] = r.redundant_activations;
  m["takeovers"] = r.takeovers;
  m["docks_with_takeover"] = r.docks_with_takeover;
  m["chain_formed"] = r.chain_time_s ? 1 : 0;
  m["chain_time_s"] = or_null(r.chain_time_s);
  m["docking_time_s"] = or_null(r.docking_time_s);
  m["couplings_tried"] = r.couplings_tried;
  m["couplings_missed"] = r.couplings_missed;
  m["requests_unsent"] = r.requests_unsent;
  m["max_in_docking_class"] = r.max_in_docking_class;
  m["max_docking_overlap_s"] = r.max_docking_overlap_s;
  m["docking_overlap_s"] = r.docking_overlap_s;
  m["per_dock"] = per_dock_json(r);
  if (r.climb) {
    m["climb"] = {{"outcome", r.climb->outcome},
                  {"mechanism", r.climb->mechanism},
                  {"time_s", r.climb->time_s},
                  {"stair_reached", r.climb->stair_reached},
                  {"robots", r.climb->robots},
                  {"gait", r.climb->gait_generated ? "generated" : "configured"},
                  {"gait_used", r.climb->gait_name}};
  } else {
    m["climb"] = {{"outcome", "not_started"}, {"time_s", nullptr}};
  }
  m["alliance_as_run"] =
      r.alliance_as_run ? alliance_as_run_json(*r.alliance_as_run) : Json(nullptr);
  // Counted at the end (the trace's alliance_as_run, at the docking phase's start, has it not).
  if (r.alliance_as_run)
    m["alliance_as_run"]["event_driven_robots"] = r.alliance_as_run->event_driven_robots;
  Json charge = Json::array();
  for (const auto& q : r.charge_used_ah) {
    Json c;
    c["election"] = q.election;
    c["placement"] = q.placement;
    c["docking"] = q.docking;
    c["climbing"] = q.climbing;
    charge.push_back(c);
  }
  m["charge_used_ah"] = charge;
  Json fault_events = Json::array();
  for (const auto& e : r.fault_events) fault_events.push_back(fault_event_json(e));
  m["fault_events"] = fault_events;
  m["dead_robots"] = r.dead;
  add_medium_metrics(r.medium, m);
  m["kernel_events"] = r.kernel_events;
  m["simulated_s"] = r.simulated_s;
  return m;
}

Json run_mission(const MissionConfig& cfg, std::uint64_t seed, std::uint64_t run,
                 TraceWriter* trace, Json* timing, bool progress, unsigned threads) {
  std::optional<MissionTrace> observer;
  if (trace) observer.emplace(*trace);
  // A line on stderr while the team docks, only on a terminal (des/progress.hpp).
  std::optional<des::ProgressLine> line;
  mission::ProgressFn show;
  if (progress) line.emplace("mission", true);
  if (line && line->active()) {
    show = [&](double t, std::size_t docks) {
      line->update([&] {
        std::string s = std::to_string(static_cast<long>(t));
        s += " s of ";
        s += std::to_string(static_cast<long>(cfg.limit_s()));
        s += " s simulated, ";
        s += std::to_string(docks);
        s += " docks";
        return s;
      });
    };
  }
  const RunTimer timer;
  const mission::MissionResult r =
      mission::run_mission(cfg, seed, run, observer ? &*observer : nullptr, show, threads);
  const Elapsed elapsed = timer.elapsed();
  line.reset();
  if (timing) {
    report_clock(*timing, elapsed, r.simulated_s);
    (*timing)["climb_thread"] = r.climb_ran_ahead;
  }
  return mission_metrics(r);
}

}  // namespace gremlins::sim
