#include "sim/experiments/alliance_tasks.hpp"
#include "des/progress.hpp"

#include <algorithm>
#include <optional>
#include <utility>

#include "mission/alliance/alliance_tasks.hpp"
#include "sim/alliance_trace.hpp"
#include "sim/experiments/alliance_params.hpp"
#include "sim/experiments/alliance_world.hpp"
#include "sim/run_timer.hpp"
#include "sim/trace.hpp"

namespace gremlins::sim {

namespace {

using Matrix = mission::DurationMatrix;
using Failure = mission::TaskFailure;
using TasksConfig = mission::TasksConfig;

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
      s.custom("durations_s", &C::durations_s, TasksConfig{}.durations_s, "[[number | null]]", "s",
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
    std::optional<ScenarioTrace> tracer;
    if (ctx.trace) {
      Json extra;
      extra["robots"] = cfg.durations_s.size();
      extra["medium"] = mission::medium_name(cfg.medium);
      tracer.emplace(*ctx.trace, name(), std::move(extra));
    }
    const RunTimer timer;
    des::ProgressLine progress(name(), ctx.progress);
    const mission::TasksResult r =
        mission::run_alliance_tasks(cfg, ctx.seed, ctx.run, tracer ? &*tracer : nullptr, &progress);
    const Elapsed elapsed = timer.elapsed();

    RunResult out;
    auto& m = out.metrics;
    m["makespan_s"] = or_null(r.makespan_s);
    m["tasks_done"] = r.tasks_done;
    m["all_done"] = r.makespan_s.has_value();
    m["idle_s"] = r.idle_s;
    m["redundant_work_s"] = r.redundant_work_s;
    m["reallocations"] = r.reallocations;
    m["activations"] = r.activations;
    m["acquiescences"] = r.acquiescences;
    m["optimal_makespan_s"] = or_null(r.optimal_makespan_s);
    m["ratio_to_optimal"] = or_null(r.ratio_to_optimal);
    add_medium_metrics(r.medium, m);
    m["event_driven_robots"] = r.event_driven_robots;
    m["kernel_events"] = r.kernel_events;
    m["simulated_s"] = r.simulated_s;
    report_clock(out.timing, elapsed, r.simulated_s);
    return out;
  }
};

}  // namespace

std::unique_ptr<ExperimentKind> make_alliance_tasks_experiment() {
  return std::make_unique<AllianceTasksExperiment>();
}

}  // namespace gremlins::sim
