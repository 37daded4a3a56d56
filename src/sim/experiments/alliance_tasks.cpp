#include "sim/experiments/alliance_tasks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "behavior/controller.hpp"
#include "sim/alliance_trace.hpp"
#include "sim/experiments/alliance_params.hpp"
#include "sim/experiments/alliance_world.hpp"
#include "sim/run_timer.hpp"
#include "sim/trace.hpp"

namespace gremlins::sim {

namespace {

using behavior::SetId;
using Matrix = std::vector<std::vector<std::optional<double>>>;

struct Failure {
  std::int64_t robot = 0;
  double time_s = 0;
};

const Matrix kDefaultDurations = {{30.0, 60.0, std::nullopt, 45.0, 20.0},
                                  {40.0, 30.0, 50.0, std::nullopt, 25.0},
                                  {std::nullopt, 45.0, 35.0, 40.0, 30.0}};

struct TasksConfig : AllianceMedium {
  Matrix durations_s = kDefaultDurations;
  std::vector<Failure> failures;
  double fast_wait_s = 1;
  double slow_factor = 1.5;
  double lambda_factor = 2;
  double duration_s = 3600;
  AllianceConfig alliance;
};

// The documented default rule for the per-(robot, task) parameters left null:
//   delta_fast_ij = theta_ij / (fast_wait_s x d_ij / dmin_j)   the fastest capable robot
//                   becomes impatient after fast_wait_s, a robot k times slower after k x;
//   phi_ij        = slow_factor x dmax_j                       patience with any performer:
//                   a little longer than the slowest capable robot needs;
//   delta_slow_ij = theta_ij / phi_ij                          so a stalled performer is
//                   taken over about phi after it started;
//   psi_ij        = d_ij                                        defend the task for as long
//                   as it should take;
//   lambda_ij     = lambda_factor x d_ij                        give up at twice that.
// (dmin_j, dmax_j: fastest and slowest capable robot on task j.) Robots that cannot do
// a task get the same values (they never use them).
void derive_defaults(const TasksConfig& c, std::size_t robot, std::size_t tasks,
                     behavior::AllianceParams& p) {
  for (std::size_t j = 0; j < tasks; ++j) {
    double dmin = std::numeric_limits<double>::infinity(), dmax = 0;
    for (const auto& row : c.durations_s)
      if (row[j]) {
        dmin = std::min(dmin, *row[j]);
        dmax = std::max(dmax, *row[j]);
      }
    const double dij = c.durations_s[robot][j].value_or(dmax);
    auto& s = p.sets[j];
    if (c.alliance.delta_fast.is_default()) s.delta_fast = s.theta / (c.fast_wait_s * dij / dmin);
    if (c.alliance.phi_s.is_default()) s.phi_s = c.slow_factor * dmax;
    if (c.alliance.delta_slow.is_default()) s.delta_slow = s.theta / s.phi_s;
    if (c.alliance.psi_s.is_default()) s.psi_s = dij;
    if (c.alliance.lambda_s.is_default()) s.lambda_s = c.lambda_factor * dij;
  }
}

class Work final : public behavior::BehaviorSet {
 public:
  Work(des::Simulator& sim, SetId s, des::Time d) : sim_(sim), s_(s), d_(d) {}
  void activate(behavior::Controller& c) override {
    ev_ = sim_.schedule(d_, [this, &c] { c.complete(s_); });
  }
  void deactivate() override { sim_.cancel(ev_); }

 private:
  des::Simulator& sim_;
  SetId s_;
  des::Time d_;
  des::EventId ev_;
};

struct World {
  std::vector<bool> done;              // index = set (task) id
  std::vector<std::vector<bool>> can;  // [robot][set]
  std::vector<bool> alive;
};

class RobotSensors final : public behavior::Sensors {
 public:
  RobotSensors(const World& w, std::size_t r) : w_(w), r_(r) {}
  bool applicable(behavior::TaskId, SetId e) const override {
    return w_.alive[r_] && !w_.done[e] && w_.can[r_][e];
  }

 private:
  const World& w_;
  std::size_t r_;
};

class Recorder final : public behavior::AllianceObserver {
 public:
  Recorder(des::Simulator& sim, World& w, std::size_t robots, std::size_t tasks)
      : sim_(sim),
        w_(w),
        started_(robots),
        worked_(robots, std::vector<des::Time>(tasks + 1)),
        touched_(tasks + 1),
        completer_(tasks + 1, -1),
        idle_since_(robots, des::Time::zero()),
        remaining_(tasks) {}
  void activated(behavior::RobotId r, SetId s, des::Time t, behavior::ActivationCause) override {
    ++activations;
    idle_ += t - idle_since_[r];
    started_[r] = t;
    auto& who = touched_[s];
    bool other = false;
    for (const auto x : who) other = other || x != r;
    if (other) ++reallocations;
    if (std::find(who.begin(), who.end(), r) == who.end()) who.push_back(r);
  }
  void deactivated(behavior::RobotId r, SetId s, des::Time t, behavior::EndCause c) override {
    using behavior::EndCause;
    worked_[r][s] += t - started_[r];
    idle_since_[r] = t;
    if (c == EndCause::acquiesced_psi || c == EndCause::acquiesced_lambda) ++acquiescences;
    if (c == EndCause::completed && !w_.done[s]) {
      w_.done[s] = true;
      completer_[s] = r;
      if (--remaining_ == 0) {
        makespan = t;
        sim_.stop();
      }
    }
  }
  // A robot dies: its idle time ends there.
  void died(std::size_t r, des::Time t, bool active) {
    if (!active) idle_ += t - idle_since_[r];
    dead_.push_back(r);
  }
  double idle_s(des::Time end, const std::vector<behavior::SetId>& active) const {
    des::Time idle = idle_;
    for (std::size_t r = 0; r < idle_since_.size(); ++r) {
      if (std::find(dead_.begin(), dead_.end(), r) != dead_.end()) continue;
      if (active[r] == behavior::kIdle) idle += end - idle_since_[r];
    }
    return idle.to_seconds();
  }
  double redundant_s() const {
    des::Time x;
    for (std::size_t r = 0; r < worked_.size(); ++r)
      for (std::size_t s = 1; s < worked_[r].size(); ++s)
        if (completer_[s] >= 0 && static_cast<std::size_t>(completer_[s]) != r) x += worked_[r][s];
    return x.to_seconds();
  }
  int tasks_done() const {
    return static_cast<int>(
        std::count_if(completer_.begin(), completer_.end(), [](int c) { return c >= 0; }));
  }

  std::uint64_t activations = 0, acquiescences = 0, reallocations = 0;
  std::optional<des::Time> makespan;

 private:
  des::Simulator& sim_;
  World& w_;
  std::vector<des::Time> started_;
  std::vector<std::vector<des::Time>> worked_;
  std::vector<std::vector<behavior::RobotId>> touched_;
  std::vector<int> completer_;
  std::vector<des::Time> idle_since_;
  des::Time idle_;
  std::vector<std::size_t> dead_;
  std::size_t remaining_;
};

Matrix parse_matrix(const Json& v, const ConfigSource& src, const std::string& path) {
  if (!v.is_array() || v.empty()) src.fail(path, "a non-empty list of rows (one per robot)", &v);
  Matrix m;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string rp = path + "[" + std::to_string(i) + "]";
    if (!v[i].is_array() || v[i].empty()) src.fail(rp, "a non-empty list (one per task)", &v[i]);
    if (v[i].size() != v[0].size())
      src.fail(rp, "as many tasks as row 0 (" + std::to_string(v[0].size()) + ")", &v[i]);
    std::vector<std::optional<double>> row;
    for (std::size_t j = 0; j < v[i].size(); ++j) {
      const Json& x = v[i][j];
      if (x.is_null()) {
        row.push_back(std::nullopt);
        continue;
      }
      if (!x.is_number() || !time_bounds(Bounds::above(0)).contains(x.get<double>()))
        src.fail(rp + "[" + std::to_string(j) + "]",
                 "a duration " + time_bounds(Bounds::above(0)).describe() + " s or null", &x);
      row.push_back(x.get<double>());
    }
    m.push_back(std::move(row));
  }
  return m;
}

Json matrix_json(const Matrix& m) {
  Json out = Json::array();
  for (const auto& row : m) {
    Json r = Json::array();
    for (const auto& x : row) r.push_back(x ? Json(*x) : Json(nullptr));
    out.push_back(r);
  }
  return out;
}

class AllianceTasksExperiment final : public TypedExperiment<TasksConfig> {
 public:
  std::string name() const override { return "alliance-tasks"; }
  std::string summary() const override {
    return "ALLIANCE: N robots allocate M independent tasks (Parker's setting)";
  }

 protected:
  const Schema<TasksConfig>& schema() const override {
    static const Schema<TasksConfig> s = [] {
      using C = TasksConfig;
      Schema<C> s;
      s.custom("durations_s", &C::durations_s, kDefaultDurations, "[[number | null]]", "s",
               "> 0 or null; one row per robot, one column per task", parse_matrix, matrix_json,
               "time robot i needs for task j (null: it cannot do it)");
      s.custom(
          "failures", &C::failures, std::vector<Failure>{}, "[{robot, time_s}]", "",
          "robot < robots, time_s >= 0",
          [](const Json& v, const ConfigSource& src, const std::string& path) {
            if (!v.is_array()) src.fail(path, "a list of {\"robot\": i, \"time_s\": t}", &v);
            std::vector<Failure> out;
            for (std::size_t k = 0; k < v.size(); ++k) {
              const std::string kp = path + "[" + std::to_string(k) + "]";
              const Json& e = v[k];
              if (!e.is_object() || e.size() != 2 || !e.contains("robot") || !e.contains("time_s"))
                src.fail(kp, "an object {\"robot\": i, \"time_s\": t}", &e);
              if (!e["robot"].is_number_integer() || e["robot"].get<std::int64_t>() < 0)
                src.fail(kp + ".robot", "a robot index >= 0", &e["robot"]);
              if (!e["time_s"].is_number() ||
                  !Bounds::between(0, kMaxTimeS).contains(e["time_s"].get<double>()))
                src.fail(kp + ".time_s",
                         "a time " + Bounds::between(0, kMaxTimeS).describe() + " s", &e["time_s"]);
              out.push_back({e["robot"].get<std::int64_t>(), e["time_s"].get<double>()});
            }
            return out;
          },
          [](const std::vector<Failure>& f) {
            Json out = Json::array();
            for (const auto& x : f) out.push_back({{"robot", x.robot}, {"time_s", x.time_s}});
            return out;
          },
          "robots that die (stop working and broadcasting) at given times");
      s.number("fast_wait_s", &C::fast_wait_s, 1.0, Bounds::above(0), "s",
               "default rule: the fastest capable robot's delay before taking a free task");
      s.number("slow_factor", &C::slow_factor, 1.5, Bounds::above(0), "1",
               "default rule: phi = slow_factor x the slowest capable robot's duration");
      s.number("lambda_factor", &C::lambda_factor, 2.0, Bounds::at_least(1), "1",
               "default rule: lambda = lambda_factor x the robot's own duration");
      s.number("duration_s", &C::duration_s, 3600.0, Bounds::above(0), "s",
               "simulated time (the longest a run may take)");
      add_medium_params(s);
      s.group(
          "alliance", &C::alliance,
          alliance_schema({"delta_fast_per_s", "delta_slow_per_s", "phi_s", "psi_s", "lambda_s"}),
          "ALLIANCE parameters (null per-set keys: derived from the durations)");
      s.check([](const C& c, const ConfigSource& src, const std::string&) {
        const auto& d = c.durations_s;
        for (std::size_t i = 0; i < d.size(); ++i)
          if (std::none_of(d[i].begin(), d[i].end(), [](const auto& x) { return x.has_value(); })) {
            const Json got = matrix_json({d[i]});
            src.fail("durations_s[" + std::to_string(i) + "]",
                     "at least one task the robot can do (a row of nulls is a robot without a "
                     "task)",
                     &got[0]);
          }
        for (std::size_t j = 0; j < d[0].size(); ++j) {
          bool any = false;
          for (const auto& row : d) any = any || row[j].has_value();
          if (!any) {
            const Json got = matrix_json(d);
            src.fail(
                "durations_s",
                "every task doable by some robot (column " + std::to_string(j) + " has only nulls)",
                &got);
          }
        }
        if (d[0].size() > static_cast<std::size_t>(behavior::kMaxSets)) {
          const Json got = d[0].size();
          src.fail("durations_s", "at most " + std::to_string(behavior::kMaxSets) + " tasks", &got);
        }
        for (std::size_t k = 0; k < c.failures.size(); ++k)
          if (static_cast<std::size_t>(c.failures[k].robot) >= d.size()) {
            const Json got = c.failures[k].robot;
            src.fail("failures[" + std::to_string(k) + "].robot",
                     "a robot index below " + std::to_string(d.size()), &got);
          }
        check_alliance(c.alliance, d.size(), d[0].size(), src, "alliance");
        check_medium(c, d.size(), c.duration_s, src);
      });
      return s;
    }();
    return s;
  }

  RunResult run_typed(const TasksConfig& cfg, const RunContext& ctx) const override {
    const std::size_t robots = cfg.durations_s.size();
    const std::size_t tasks = cfg.durations_s[0].size();
    std::vector<std::string> names;
    for (std::size_t j = 0; j < tasks; ++j) names.push_back("task " + std::to_string(j + 1));
    const behavior::TaskTable table(static_cast<int>(tasks), {}, names);
    const des::RandomStreams streams(ctx.seed, ctx.run);
    double tau_max = cfg.alliance.tau_s;
    AllianceWorld world(cfg, table, static_cast<int>(robots), cfg.alliance.rho_s, tau_max, streams);
    des::Simulator& sim = world.sim();

    World w;
    w.done.assign(tasks + 1, false);
    w.alive.assign(robots, true);
    w.can.assign(robots, std::vector<bool>(tasks + 1, false));
    for (std::size_t i = 0; i < robots; ++i)
      for (std::size_t j = 0; j < tasks; ++j) w.can[i][j + 1] = cfg.durations_s[i][j].has_value();

    Recorder rec(sim, w, robots, tasks);
    AllianceTee tee;
    tee.add(&rec);
    std::optional<AllianceTrace> tracer;
    if (ctx.trace) {
      Json meta = alliance_trace_meta(table);
      meta["robots"] = robots;
      meta["medium"] = mission::medium_name(cfg.medium);
      ctx.trace->header(name(), meta);
      tracer.emplace(*ctx.trace);
      tee.add(&*tracer);
    }

    std::vector<std::unique_ptr<RobotSensors>> sensors;
    std::vector<std::unique_ptr<behavior::Controller>> ctl;
    std::vector<std::unique_ptr<Work>> work;
    for (std::size_t i = 0; i < robots; ++i) {
      auto p = alliance_params_for(cfg.alliance, i, tasks);
      derive_defaults(cfg, i, tasks, p);
      sensors.push_back(std::make_unique<RobotSensors>(w, i));
      ctl.push_back(std::make_unique<behavior::Controller>(
          sim, static_cast<behavior::RobotId>(i), table, std::move(p),
          world.comms(static_cast<int>(i)), *sensors.back(), &tee));
      for (std::size_t j = 0; j < tasks; ++j) {
        if (!cfg.durations_s[i][j]) continue;
        work.push_back(std::make_unique<Work>(sim, static_cast<SetId>(j + 1),
                                              des::Time::from_seconds(*cfg.durations_s[i][j])));
        ctl.back()->set_action(static_cast<SetId>(j + 1), work.back().get());
      }
    }
    des::Engine phases = streams.stream("alliance/update-phase");
    const des::Time period = des::Time::from_seconds(cfg.alliance.update_period_s);
    std::uniform_real_distribution<double> u(0, cfg.alliance.update_period_s);
    for (auto& c : ctl) c->start(des::Time::from_seconds(u(phases)) % period);
    for (const auto& f : cfg.failures) {
      const auto r = static_cast<std::size_t>(f.robot);
      sim.schedule_at(des::Time::from_seconds(f.time_s), [&, r] {
        if (!w.alive[r]) return;
        rec.died(r, sim.now(), ctl[r]->active() != behavior::kIdle);
        w.alive[r] = false;
        ctl[r]->stop();
        world.kill(static_cast<int>(r));
      });
    }

    const RunTimer timer;
    sim.run_until(des::Time::from_seconds(cfg.duration_s));
    const Elapsed elapsed = timer.elapsed();

    std::vector<SetId> active;
    for (auto& c : ctl) active.push_back(c->running() ? c->active() : behavior::kIdle);
    RunResult out;
    auto& m = out.metrics;
    const auto opt = optimal_makespan(cfg.durations_s);
    m["makespan_s"] = rec.makespan ? Json(rec.makespan->to_seconds()) : Json(nullptr);
    m["tasks_done"] = rec.tasks_done();
    m["all_done"] = rec.makespan.has_value();
    m["idle_s"] = rec.idle_s(sim.now(), active);
    m["redundant_work_s"] = rec.redundant_s();
    m["reallocations"] = rec.reallocations;
    m["activations"] = rec.activations;
    m["acquiescences"] = rec.acquiescences;
    m["optimal_makespan_s"] = opt ? Json(*opt) : Json(nullptr);
    m["ratio_to_optimal"] =
        opt && rec.makespan ? Json(rec.makespan->to_seconds() / *opt) : Json(nullptr);
    add_medium_metrics(world.stats(), m);
    m["kernel_events"] = sim.stats().executed;
    m["simulated_s"] = sim.now().to_seconds();
    report_clock(out.timing, elapsed, sim.now().to_seconds());
    return out;
  }
};

}  // namespace

std::optional<double> optimal_makespan(const Matrix& d, std::size_t max_robots,
                                       std::size_t max_tasks) {
  const std::size_t n = d.size();
  if (n == 0 || n > max_robots || d[0].size() > max_tasks) return std::nullopt;
  const std::size_t m = d[0].size();
  for (std::size_t j = 0; j < m; ++j) {
    bool any = false;
    for (const auto& row : d) any = any || row[j].has_value();
    if (!any) return std::nullopt;
  }
  std::vector<double> load(n, 0);
  double best = std::numeric_limits<double>::infinity();
  // Depth-first over task assignments, pruned by the best makespan found so far.
  auto go = [&](auto& self, std::size_t j, double cur) -> void {
    if (cur >= best) return;
    if (j == m) {
      best = cur;
      return;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!d[i][j]) continue;
      load[i] += *d[i][j];
      self(self, j + 1, std::max(cur, load[i]));
      load[i] -= *d[i][j];
    }
  };
  go(go, 0, 0.0);
  return best;
}

std::unique_ptr<ExperimentKind> make_alliance_tasks_experiment() {
  return std::make_unique<AllianceTasksExperiment>();
}

}  // namespace gremlins::sim
