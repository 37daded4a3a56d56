#include "sim/experiments/frame.hpp"

#include "des/progress.hpp"
#include "sim/experiments/mac_series.hpp"
#include "sim/experiments/mac_team_params.hpp"
#include "sim/run_timer.hpp"
#include "sim/statistics.hpp"

namespace gremlins::sim {

namespace {

struct FrameConfig {
  phy::PhyParams phy;
  mac::MacParams mac;
  std::int64_t robots = 10;
  double snr_db = 30;
  std::string layout = "ring";
  std::int64_t series_max_points = static_cast<std::int64_t>(mac::kSeriesMaxPoints);
  double duration_s = 600;
  std::int64_t warmup_frames = 2;
  bool board_ages = true;
};

class FrameExperiment final : public TypedExperiment<FrameConfig> {
 public:
  std::string name() const override { return "frame"; }
  std::vector<std::string> overridden(const Json& params) const override {
    return mac_overridden(params);
  }
  std::string summary() const override {
    return "MAC: frame period, channel utilisation and sign-board age against N";
  }

 protected:
  const Schema<FrameConfig>& schema() const override {
    static const Schema<FrameConfig> s = [] {
      Schema<FrameConfig> s;
      add_team_params(s, 10, 600.0);
      s.integer("warmup_frames", &FrameConfig::warmup_frames, std::int64_t{2}, std::int64_t{0},
                std::int64_t{1'000'000}, "1", "frames before board ages are sampled");
      s.boolean("board_ages", &FrameConfig::board_ages, true,
                "sample every robot's view of every peer at each frame start (N^2 per frame)");
      return s;
    }();
    return s;
  }

  RunResult run_typed(const FrameConfig& cfg, const RunContext& ctx) const override {
    const des::RandomStreams streams(ctx.seed, ctx.run);
    mac::TeamRecorder rec;
    mac::Team team(cfg.phy, cfg.mac, static_cast<int>(cfg.robots), cfg.snr_db, streams, &rec,
                   cfg.layout);
    auto& sim = team.sim();
    std::vector<double> ages;
    std::uint64_t missing = 0;
    rec.on_frame = [&](const mac::TeamRecorder::Frame&) {
      if (!cfg.board_ages || static_cast<std::int64_t>(rec.frames.size()) <= cfg.warmup_frames)
        return;
      const des::Time now = sim.now();
      for (int r = 0; r < team.size(); ++r) {
        const auto& m = team.mac(r);
        if (m.role() == mac::Role::off) continue;
        for (int p = 0; p < team.size(); ++p) {
          if (p == r || team.mac(p).role() == mac::Role::off) continue;
          const auto c = m.latest(static_cast<mac::RobotId>(p));
          if (c) {
            ages.push_back((now - c->received).to_seconds());
          } else {
            ++missing;
          }
        }
      }
    };
    const MacRecording recording(name(), rec, team, ctx,
                                 static_cast<std::size_t>(cfg.series_max_points));
    const RunTimer timer;
    team.warm_start(0);
    {
      des::ProgressLine progress(name(), ctx.progress);
      des::run_until_showing(sim, des::Time::from_seconds(cfg.duration_s), progress);
    }
    const Elapsed elapsed = timer.elapsed();
    const double wall = elapsed.wall_s;
    std::uint64_t sent = 0, rejected = 0, received = 0;
    for (int i = 0; i < team.size(); ++i) {
      sent += team.mac(i).stats().boards_sent;
      rejected += team.mac(i).stats().packets_rejected;
      received += team.mac(i).stats().packets_received;
    }
    RunResult out;
    out.series = recording.finish(sim.now());
    auto periods = rec.frame_periods_s(cfg.robots - 1);
    out.metrics["frame_period_s"] = distribution_json(periods);
    out.metrics["predicted_frame_period_s"] = team.timing().frame_full(cfg.robots - 1).to_seconds();
    out.metrics["frames"] = rec.frames.size();
    out.metrics["channel_utilisation"] = team.airtime_sent().to_seconds() / cfg.duration_s;
    out.metrics["board_age_s"] = distribution_json(ages);
    out.metrics["boards_missing"] = missing;
    out.metrics["boards_sent"] = sent;
    out.metrics["board_copies_received"] = rec.boards;
    out.metrics["board_delivery_ratio"] =
        sent > 0 && cfg.robots > 1
            ? static_cast<double>(rec.boards) /
                  (static_cast<double>(sent) * static_cast<double>(cfg.robots - 1))
            : 0.0;
    out.metrics["packets_rejected_fraction"] =
        received > 0 ? static_cast<double>(rejected) / static_cast<double>(received) : 0.0;
    out.metrics["false_removals"] = rec.removals.size();
    out.metrics["leader_losses"] = rec.losses.size();
    out.metrics["final_members"] =
        team.leader() >= 0 ? team.mac(team.leader()).members().size() : 0;
    out.metrics["kernel_events"] = sim.stats().executed;
    out.metrics["id_bytes"] = team.params().id_bytes;  // as run ("auto" resolved)
    out.metrics["join_scheme_used"] = join_scheme_used(team.params());
    report_clock(out.timing, elapsed, cfg.duration_s);
    out.timing["events_per_s"] = wall > 0 ? static_cast<double>(sim.stats().executed) / wall : 0.0;
    return out;
  }
};

}  // namespace

std::unique_ptr<ExperimentKind> make_frame_experiment() {
  return std::make_unique<FrameExperiment>();
}

}  // namespace gremlins::sim
