#include "sim/experiments/failure_detection.hpp"

#include <random>

#include "des/progress.hpp"
#include "mac/predictions.hpp"
#include "sim/experiments/mac_series.hpp"
#include "sim/experiments/mac_team_params.hpp"
#include "sim/run_timer.hpp"
#include "sim/statistics.hpp"

namespace gremlins::sim {

namespace {

struct FailureConfig {
  phy::PhyParams phy;
  mac::MacParams mac;
  std::int64_t robots = 10;
  double snr_db = 30;
  std::string layout = "ring";
  std::int64_t series_max_points = static_cast<std::int64_t>(mac::kSeriesMaxPoints);
  double duration_s = 3600;
  std::string victim = "follower";
  std::int64_t trials = 20;
};

class Trials final : public mac::TeamRecorder {
 public:
  Trials(const FailureConfig& cfg, const des::RandomStreams& streams)
      : cfg_(cfg),
        rng_(streams.stream("failure-detection/victims")),
        team_(cfg.phy, cfg.mac, static_cast<int>(cfg.robots), cfg.snr_db, streams, this,
              cfg.layout) {
    frame_ = team_.timing().frame_full(cfg.robots - 1);
  }

  mac::Team& team() { return team_; }
  des::Time predicted_frame() const { return frame_; }
  std::vector<double> latencies, reforms;
  std::uint64_t false_removals = 0, false_losses = 0, phantom_removals = 0;
  // leader victims: one election per trial; conflicted = more than one robot claimed
  std::uint64_t elections = 0, conflicted = 0;
  des::Time downtime;

  void start() {
    team_.warm_start(0);
    schedule_kill();
  }

  void member_removed(mac::RobotId l, mac::RobotId r, des::Time t) override {
    mac::TeamRecorder::member_removed(l, r, t);
    if (phase_ == Phase::detecting && !leader_victim() && r == victim_) {
      detected(t);
    } else if (r >= team_.size()) {
      ++phantom_removals;  // a member that never existed: a garbled join reply
    } else if (team_.mac(r).role() != mac::Role::off) {
      ++false_removals;
    }
  }
  void became_leader(mac::RobotId r, des::Time t) override {
    mac::TeamRecorder::became_leader(r, t);
    if (phase_ != Phase::steady && leader_victim()) ++claims_;
  }
  void leader_lost(mac::RobotId r, des::Time t) override {
    mac::TeamRecorder::leader_lost(r, t);
    if (!(phase_ == Phase::detecting && leader_victim())) ++false_losses;
  }
  void frame_started(mac::RobotId l, des::Time t, std::size_t m) override {
    mac::TeamRecorder::frame_started(l, t, m);
    if (phase_ == Phase::detecting && leader_victim() && l != victim_) {
      detected(t);
    } else if (phase_ == Phase::reforming && static_cast<int>(m) + 1 == team_.size() &&
               team_.formed()) {
      if (leader_victim()) {
        reforms.push_back((t - killed_at_).to_seconds());
        ++elections;
        conflicted += claims_ > 1 ? 1 : 0;
      }
      phase_ = Phase::steady;
      if (static_cast<std::int64_t>(latencies.size()) < cfg_.trials) schedule_kill();
    }
  }

 private:
  enum class Phase { steady, detecting, reforming };
  bool leader_victim() const { return cfg_.victim == "leader"; }

  void schedule_kill() {
    std::uniform_int_distribution<std::int64_t> u(0, frame_.count_ns());
    const des::Time at = 2 * frame_ + des::Time::ns(u(rng_));
    team_.sim().schedule(at, [this] { kill(); });
  }

  void kill() {
    const int leader = team_.leader();
    if (leader < 0) return schedule_kill();
    if (leader_victim()) {
      victim_ = static_cast<mac::RobotId>(leader);
    } else {
      std::vector<mac::RobotId> m;
      for (const auto r : team_.mac(leader).members())
        if (r < team_.size()) m.push_back(r);
      if (m.empty()) return schedule_kill();
      std::uniform_int_distribution<std::size_t> u(0, m.size() - 1);
      victim_ = m[u(rng_)];
    }
    killed_at_ = team_.sim().now();
    claims_ = 0;
    phase_ = Phase::detecting;
    team_.mac(victim_).power_off();
  }

  void detected(des::Time t) {
    latencies.push_back((t - killed_at_).to_seconds());
    phase_ = Phase::reforming;
    revived_at_ = t;
    downtime += t - killed_at_;
    team_.mac(victim_).power_on();
  }

  const FailureConfig& cfg_;
  des::Engine rng_;
  mac::Team team_;
  des::Time frame_;
  Phase phase_ = Phase::steady;
  mac::RobotId victim_ = 0;
  std::uint64_t claims_ = 0;
  des::Time killed_at_, revived_at_;
};

class FailureDetectionExperiment final : public TypedExperiment<FailureConfig> {
 public:
  std::string name() const override { return "failure-detection"; }
  std::vector<std::string> overridden(const Json& params) const override {
    return mac_overridden(params);
  }
  std::string summary() const override {
    return "MAC: latency until a dead follower is dropped or a dead leader replaced";
  }

 protected:
  const Schema<FailureConfig>& schema() const override {
    static const Schema<FailureConfig> s = [] {
      Schema<FailureConfig> s;
      add_team_params(s, 10, 3600.0);
      s.choice("victim", &FailureConfig::victim, "follower", {"follower", "leader"},
               "which robot fails in each trial");
      s.integer("trials", &FailureConfig::trials, std::int64_t{20}, std::int64_t{1},
                std::int64_t{1'000'000}, "1", "failures per run (each after the team re-formed)");
      s.check([](const FailureConfig& c, const ConfigSource& src, const std::string& base) {
        if (c.robots < 2) {
          const Json v = c.robots;
          src.fail(join_path(base, "robots"), "at least 2 robots (a victim and a survivor)", &v);
        }
      });
      return s;
    }();
    return s;
  }

  RunResult run_typed(const FailureConfig& cfg, const RunContext& ctx) const override {
    const des::RandomStreams streams(ctx.seed, ctx.run);
    Trials trials(cfg, streams);
    auto& sim = trials.team().sim();
    const MacRecording recording(name(), trials, trials.team(), ctx,
                                 static_cast<std::size_t>(cfg.series_max_points));
    const RunTimer timer;
    trials.start();
    const des::Time end = des::Time::from_seconds(cfg.duration_s);
    const auto trials_done = [&] {
      return static_cast<std::int64_t>(trials.latencies.size()) >= cfg.trials;
    };
    des::ProgressLine progress(name(), ctx.progress);
    while (sim.now() < end && !trials_done()) {
      sim.run_until(std::min(end, sim.now() + des::Time::s(10)));
      progress.update([&] {
        std::string s = std::to_string(trials.latencies.size());
        s += "/";
        s += std::to_string(cfg.trials);
        s += " trials, ";
        s += std::to_string(static_cast<long long>(sim.now().to_seconds()));
        s += " s simulated";
        return s;
      });
    }
    const Elapsed elapsed = timer.elapsed();
    const auto& t = trials.team().timing();
    const auto n = cfg.robots - 1;
    const auto pred = cfg.victim == "leader" ? mac::predict_leader_detection(t, cfg.mac, n)
                                             : mac::predict_follower_detection(t, cfg.mac, n);
    RunResult out;
    out.series = recording.finish(sim.now());
    out.metrics["trials_done"] = trials.latencies.size();
    out.metrics["detection_latency_s"] = distribution_json(trials.latencies);
    std::vector<double> frames_lat;
    for (const double l : trials.latencies)
      frames_lat.push_back(l / trials.predicted_frame().to_seconds());
    out.metrics["detection_latency_frames"] = distribution_json(frames_lat);
    out.metrics["predicted_detection_latency_s"] = {
        {"min", pred.min_s}, {"mean", pred.mean_s}, {"max", pred.max_s}};
    auto periods = trials.frame_periods_s(n);
    out.metrics["frame_period_s"] = distribution_json(periods);
    out.metrics["predicted_frame_period_s"] = trials.predicted_frame().to_seconds();
    out.metrics["reform_time_s"] = distribution_json(trials.reforms);
    const double simulated = sim.now().to_seconds();
    const double healthy_h =
        (static_cast<double>(n) * simulated - trials.downtime.to_seconds()) / 3600.0;
    out.metrics["healthy_robot_hours"] = healthy_h;
    out.metrics["false_removals"] = trials.false_removals;
    out.metrics["false_removals_per_robot_hour"] =
        healthy_h > 0 ? static_cast<double>(trials.false_removals) / healthy_h : 0.0;
    out.metrics["false_leader_losses"] = trials.false_losses;
    out.metrics["phantom_removals"] = trials.phantom_removals;
    // Conflicts per election (leader victims): an election in which two or more robots
    // claimed leadership; `yields` counts every yield of the run, cascades included.
    out.metrics["elections"] = trials.elections;
    out.metrics["leadership_conflicts"] = trials.conflicted;
    out.metrics["conflict_rate"] =
        trials.elections > 0
            ? Json(static_cast<double>(trials.conflicted) / static_cast<double>(trials.elections))
            : Json(nullptr);
    out.metrics["predicted_conflict_rate"] = mac::predict_claim_conflict(cfg.mac, n);
    out.metrics["yields"] = trials.yields;
    out.metrics["simulated_s"] = simulated;
    out.metrics["kernel_events"] = sim.stats().executed;
    out.metrics["id_bytes"] = trials.team().params().id_bytes;  // as run ("auto" resolved)
    out.metrics["join_scheme_used"] = join_scheme_used(trials.team().params());
    report_clock(out.timing, elapsed, simulated);
    return out;
  }
};

}  // namespace

std::unique_ptr<ExperimentKind> make_failure_detection_experiment() {
  return std::make_unique<FailureDetectionExperiment>();
}

}  // namespace gremlins::sim
