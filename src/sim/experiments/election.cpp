#include "sim/experiments/election.hpp"

#include <random>

#include "des/progress.hpp"
#include "sim/experiments/mac_series.hpp"
#include "sim/experiments/mac_team_params.hpp"
#include "sim/run_timer.hpp"
#include "sim/statistics.hpp"

namespace gremlins::sim {

namespace {

struct ElectionConfig {
  phy::PhyParams phy;
  mac::MacParams mac;
  std::int64_t robots = 3;
  double snr_db = 30;
  std::string layout = "ring";
  std::int64_t series_max_points = static_cast<std::int64_t>(mac::kSeriesMaxPoints);
  double duration_s = 3600;
  std::string power_up = "sequential";
  double interval_s = 2.0;
  double window_s = 1.0;
};

class ElectionExperiment final : public TypedExperiment<ElectionConfig> {
 public:
  std::string name() const override { return "election"; }
  std::vector<std::string> overridden(const Json& params) const override {
    return mac_overridden(params);
  }
  std::string summary() const override {
    return "MAC: time for N robots powering up to elect one leader and all join";
  }

 protected:
  const Schema<ElectionConfig>& schema() const override {
    static const Schema<ElectionConfig> s = [] {
      Schema<ElectionConfig> s;
      add_team_params(s, 3, 3600.0);
      s.choice("power_up", &ElectionConfig::power_up, "sequential", {"sequential", "window"},
               "robots power up one by one (thesis) or at random instants within window_s");
      s.number("interval_s", &ElectionConfig::interval_s, 2.0, Bounds::between(0, 3600), "s",
               "sequential: time between successive power-ups");
      s.number("window_s", &ElectionConfig::window_s, 1.0, Bounds::between(0, 3600), "s",
               "window: power-up instants uniform in [0, window_s]");
      s.check([](const ElectionConfig& c, const ConfigSource& src, const std::string& base) {
        // A robot powered up after the run's end never joins: the run could not form.
        const bool seq = c.power_up == "sequential";
        const double last = seq ? c.interval_s * static_cast<double>(c.robots - 1) : c.window_s;
        if (last >= c.duration_s) {
          const Json v = seq ? c.interval_s : c.window_s;
          src.fail(join_path(base, seq ? "interval_s" : "window_s"),
                   std::string("power-ups that end before duration_s (") +
                       format_number(c.duration_s) + " s; the last robot powers up at " +
                       format_number(last) + " s)",
                   &v);
        }
      });
      return s;
    }();
    return s;
  }

  RunResult run_typed(const ElectionConfig& cfg, const RunContext& ctx) const override {
    const des::RandomStreams streams(ctx.seed, ctx.run);
    mac::TeamRecorder rec;
    mac::Team team(cfg.phy, cfg.mac, static_cast<int>(cfg.robots), cfg.snr_db, streams, &rec,
                   cfg.layout);
    auto& sim = team.sim();
    des::Engine rng = streams.stream("election/power-up");
    std::uniform_real_distribution<double> u(0, cfg.window_s);
    des::Time last_on;
    for (int i = 0; i < team.size(); ++i) {
      const des::Time t =
          des::Time::from_seconds(cfg.power_up == "sequential" ? cfg.interval_s * i : u(rng));
      last_on = std::max(last_on, t);
      sim.schedule_at(t, [&team, i] { team.mac(i).power_on(); });
    }
    des::Time formed_at = des::Time::max();
    const auto n = static_cast<std::size_t>(cfg.robots);
    rec.on_frame = [&](const mac::TeamRecorder::Frame& f) {
      if (f.members + 1 == n && sim.now() >= last_on && team.formed()) {
        formed_at = sim.now();
        sim.stop();
      }
    };
    const MacRecording recording(name(), rec, team, ctx,
                                 static_cast<std::size_t>(cfg.series_max_points));
    const RunTimer timer;
    {
      des::ProgressLine progress(name(), ctx.progress);
      des::run_until_showing(sim, des::Time::from_seconds(cfg.duration_s), progress,
                             [&] { return formed_at != des::Time::max(); });
    }
    const Elapsed elapsed = timer.elapsed();
    const bool formed = formed_at != des::Time::max();
    RunResult out;
    out.series = recording.finish(sim.now());
    out.metrics["formed"] = formed;
    out.metrics["formation_time_s"] = formed ? Json(formed_at.to_seconds()) : Json(nullptr);
    out.metrics["formation_after_last_s"] =
        formed ? Json((formed_at - last_on).to_seconds()) : Json(nullptr);
    out.metrics["leaders_elected"] = rec.leaders_elected;
    // One election per run: every robot beyond the first that claimed leadership is a
    // conflict (later resolved by a yield); `yields` counts the yields themselves.
    out.metrics["leadership_conflicts"] = rec.leaders_elected > 0 ? rec.leaders_elected - 1 : 0;
    out.metrics["yields"] = rec.yields;
    out.metrics["join_attempts"] = rec.join_times.size();
    out.metrics["join_collisions"] = rec.join_collisions(team.timing().join_reply);
    out.metrics["join_failures"] = rec.join_failures;
    out.metrics["frames"] = rec.frames.size();
    auto periods = rec.frame_periods_s(-1);
    out.metrics["frame_period_s"] = distribution_json(periods);
    out.metrics["final_members"] =
        team.leader() >= 0 ? team.mac(team.leader()).members().size() : 0;
    // Each member of the final team: its power-up to the join that put it there.
    auto delays = team.leader() >= 0 ? rec.join_delays_s(static_cast<mac::RobotId>(team.leader()),
                                                         team.mac(team.leader()).members())
                                     : std::vector<double>{};
    out.metrics["join_delay_s"] = distribution_json(delays);
    out.metrics["kernel_events"] = sim.stats().executed;
    out.metrics["id_bytes"] = team.params().id_bytes;  // as run ("auto" resolved)
    out.metrics["join_scheme_used"] = join_scheme_used(team.params());
    const double simulated = sim.now().to_seconds();
    out.metrics["simulated_s"] = simulated;
    report_clock(out.timing, elapsed, simulated);
    return out;
  }
};

}  // namespace

std::unique_ptr<ExperimentKind> make_election_experiment() {
  return std::make_unique<ElectionExperiment>();
}

}  // namespace gremlins::sim
