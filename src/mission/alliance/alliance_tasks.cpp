#include "mission/alliance/alliance_tasks.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <random>
#include <string>

#include "behavior/controller.hpp"
#include "des/progress.hpp"
#include "des/random_streams.hpp"
#include "des/simulator.hpp"

namespace gremlins::mission {

namespace {

using behavior::SetId;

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
  // done changes only in Recorder::deactivated, which tells every controller; alive only
  // when the robot is stopped.
  bool notifies() const override { return true; }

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
      for (auto* x : controllers) x->inputs_changed();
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
  std::vector<behavior::Controller*> controllers;  // told when a task is done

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

}  // namespace

void derive_task_defaults(const TasksConfig& c, std::size_t robot, std::size_t tasks,
                          behavior::AllianceParams& p, double rate_factor) {
  for (std::size_t j = 0; j < tasks; ++j) {
    double dmin = std::numeric_limits<double>::infinity(), dmax = 0;
    for (const auto& row : c.durations_s)
      if (row[j]) {
        dmin = std::min(dmin, *row[j]);
        dmax = std::max(dmax, *row[j]);
      }
    const double dij = c.durations_s[robot][j].value_or(dmax);
    auto& s = p.sets[j];
    if (c.alliance.delta_fast.is_default())
      s.delta_fast = rate_factor * s.theta / (c.fast_wait_s * dij / dmin);
    if (c.alliance.phi_s.is_default()) s.phi_s = c.slow_factor * dmax;
    if (c.alliance.delta_slow.is_default()) s.delta_slow = rate_factor * s.theta / s.phi_s;
    if (c.alliance.psi_s.is_default()) s.psi_s = dij;
    if (c.alliance.lambda_s.is_default()) s.lambda_s = c.lambda_factor * dij;
  }
}

TasksResult run_alliance_tasks(const TasksConfig& cfg, std::uint64_t seed, std::uint64_t run,
                               ScenarioObserver* observer, des::ProgressLine* progress) {
  const std::size_t robots = cfg.durations_s.size();
  const std::size_t tasks = cfg.durations_s[0].size();
  std::vector<std::string> names;
  for (std::size_t j = 0; j < tasks; ++j) names.push_back("task " + std::to_string(j + 1));
  const behavior::TaskTable table(static_cast<int>(tasks), {}, names);
  const des::RandomStreams streams(seed, run);
  double tau_max = cfg.alliance.tau_s;
  Medium world(cfg, table, static_cast<int>(robots), cfg.alliance.rho_s, tau_max, streams);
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
  if (observer) {
    observer->started(table);
    tee.add(observer);
  }

  std::vector<std::unique_ptr<RobotSensors>> sensors;
  std::vector<std::unique_ptr<behavior::Controller>> ctl;
  std::vector<std::unique_ptr<Work>> work;
  for (std::size_t i = 0; i < robots; ++i) {
    auto p = behavior::alliance_params_for(cfg.alliance, i, tasks, &streams);
    derive_task_defaults(cfg, i, tasks, p, behavior::rate_factor_of(cfg.alliance, i, &streams));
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
  for (auto& c : ctl) rec.controllers.push_back(c.get());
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

  des::ProgressLine quiet("", false);
  des::run_until_showing(sim, des::Time::from_seconds(cfg.duration_s),
                         progress ? *progress : quiet);

  std::vector<SetId> active;
  for (auto& c : ctl) active.push_back(c->running() ? c->active() : behavior::kIdle);
  TasksResult out;
  const auto opt = optimal_makespan(cfg.durations_s);
  if (rec.makespan) out.makespan_s = rec.makespan->to_seconds();
  out.tasks_done = rec.tasks_done();
  out.idle_s = rec.idle_s(sim.now(), active);
  out.redundant_work_s = rec.redundant_s();
  out.reallocations = rec.reallocations;
  out.activations = rec.activations;
  out.acquiescences = rec.acquiescences;
  out.optimal_makespan_s = opt;
  if (opt && rec.makespan) out.ratio_to_optimal = rec.makespan->to_seconds() / *opt;
  out.medium = world.stats();
  for (const auto& c : ctl) out.event_driven_robots += c->event_driven();
  out.kernel_events = sim.stats().executed;
  out.simulated_s = sim.now().to_seconds();
  return out;
}

std::optional<double> optimal_makespan(const DurationMatrix& d, std::size_t max_robots,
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

}  // namespace gremlins::mission
