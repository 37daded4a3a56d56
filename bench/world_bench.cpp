// Per-robot cost of the docking world (motion + optics prediction, drive plant, IR latch)
// at 3, 100 and 1000 robots: build/bench/world_bench.
//
// Each benchmark runs a small event loop of its own (no behaviour layer exists yet): every
// robot re-commands its wheels at random intervals of 0.5-2 s (straight, arc or spin in
// place, the motions of the find-leader and docking behaviours), stops on contact and
// backs off, turns at the boundary; every change re-predicts the robots affected_by() it.
// Robot 0 lights all four quadrants (the docking leader); "all_emit" lights every robot's
// front quadrant instead (the worst case for the optics). BM_WorldMission is the mission's
// case: the docking leader at rest with its quadrants and fine LED on, the others spinning
// or driving arcs and listening to one receiver each. The arena grows with N at the thesis
// density (world_params.hpp). Counters: rtf = simulated / wall-clock seconds, rtf_cpu =
// simulated / thread CPU seconds, us_per_robot_s = wall microseconds per simulated
// robot-second, events_per_s = world events per simulated second, and the predictions per
// simulated second with their evaluations per prediction (World::stats()).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>
#include <queue>
#include <random>
#include <vector>

#include "robot/drive_plant.hpp"
#include "robot/ir_latch.hpp"
#include "world/world.hpp"

namespace {

using namespace gremlins;
using world::World;
using world::WorldEventKind;

enum class Kind : std::uint8_t { motion, optics, command };

// Who emits, who listens, how the others move.
enum class Scene : std::uint8_t {
  leader_only,  // robot 0 lights all four quadrants; everyone drives and listens to all four
  all_emit,     // every robot lights its front quadrant (robot 0 all four)
  mission,      // robot 0 is the docking leader at rest (four quadrants and the fine LED);
                // the others spin in place or drive arcs, each listening to one receiver
};

struct Item {
  double t;
  int robot;
  Kind kind;
  std::uint64_t version;
  bool operator>(const Item& o) const {
    if (t != o.t) return t > o.t;
    if (robot != o.robot) return robot > o.robot;
    return kind > o.kind;
  }
};

class Loop {
 public:
  Loop(int n, Scene scene) : w_({}, n), scene_(scene), rng_(42), mv_(n, 0), ov_(n, 0), cv_(n, 0) {
    const des::RandomStreams streams(1, 0);
    std::uniform_real_distribution<double> u(0, 1);
    const double side = w_.arena().side();
    std::vector<world::Vec2> placed;
    for (int i = 0; i < n; ++i) {
      world::Vec2 p;
      for (;;) {
        p = {0.15 + (side - 0.3) * u(rng_), 0.15 + (side - 0.3) * u(rng_)};
        bool ok = true;
        for (const auto& q : placed) ok = ok && world::norm(p - q) > 0.17;
        if (ok) break;
      }
      placed.push_back(p);
      w_.place(i, {p, 2 * std::numbers::pi * u(rng_)}, 0);
      plants_.emplace_back(robot::DriveParams{}, streams.stream("drive/" + std::to_string(i)));
      latches_.emplace_back(robot::IrNoiseParams{}, streams.stream("ir/" + std::to_string(i)));
      if (scene == Scene::all_emit)
        w_.set_leds(i, {world::LedState::bit(world::Quadrant::front), false});
      // A searching robot listens to one receiver (front, rear, port or starboard in turn).
      if (scene == Scene::mission && i > 0)
        w_.set_listening(i, static_cast<std::uint8_t>(1u << (i % 4)));
    }
    w_.set_leds(0, {0x0f, scene == Scene::mission});
    for (int i = 0; i < n; ++i) {
      if (!(scene == Scene::mission && i == 0))
        q_.push({0.5 * u(rng_), i, Kind::command, ++cv_[i]});
      predict(i, 0);
    }
  }

  // Runs the loop to time t_end; returns the number of world events handled.
  std::int64_t run(double t_end) {
    std::int64_t events = 0;
    while (!q_.empty() && q_.top().t <= t_end) {
      const Item it = q_.top();
      q_.pop();
      const int k = it.robot;
      if (it.kind == Kind::command) {
        if (it.version == cv_[k]) command(k, it.t);
        continue;
      }
      if (it.kind == Kind::motion && it.version != mv_[k]) continue;
      if (it.kind == Kind::optics && it.version != ov_[k]) continue;
      ++events;
      if (it.kind == Kind::optics) {
        const std::uint8_t vis = w_.visible(k, it.t);
        for (int r = 0; r < 4; ++r) latches_[k].set_visible(it.t, r, vis & (1u << r));
        push_optics(k, it.t);
        continue;
      }
      const world::WorldEvent e = pending_[k];
      const bool leader_waits = scene_ == Scene::mission && k == 0;  // never drives
      if (leader_waits) {
        if (e.kind == WorldEventKind::contact) w_.stop(k, e.before);
        push_motion(k, it.t);
      } else if (e.kind == WorldEventKind::contact) {
        w_.stop(k, e.before);
        plants_[k].set_stalled(e.before, true);
        changed(k, it.t);
        q_.push({it.t + 0.2, k, Kind::command, ++cv_[k]});  // back off soon
      } else if (e.kind == WorldEventKind::boundary && w_.in_boundary_zone(k, it.t)) {
        const auto m = plants_[k].command(it.t, 1, -1);  // right turn at the boundary
        w_.set_motion(k, it.t, m.v, m.omega);
        changed(k, it.t);
      } else {
        push_motion(k, it.t);
      }
    }
    return events;
  }

  const World& world() const { return w_; }

 private:
  void command(int k, double t) {
    std::uniform_real_distribution<double> u(0, 1);
    const double r = u(rng_);
    double l = 1, rr = 1;
    if (w_.blocked(k)) {
      l = rr = -0.6;
    } else if (scene_ == Scene::mission) {
      // Spin in place either way, or an arc either way.
      const double s = r < 0.25 ? 1 : (r < 0.5 ? -1 : 0);
      if (s != 0) {
        l = -0.5 * s;
        rr = 0.5 * s;
      } else {
        l = r < 0.75 ? 0.6 : 1;
        rr = r < 0.75 ? 1 : 0.6;
      }
    } else if (r < 0.3) {
      l = -0.5;
      rr = 0.5;
    } else if (r < 0.6) {
      l = 0.6;
      rr = 1;
    }
    const auto m = plants_[k].command(t, l, rr);
    w_.set_motion(k, t, m.v, m.omega);
    changed(k, t);
    q_.push({t + 0.5 + 1.5 * u(rng_), k, Kind::command, ++cv_[k]});
  }
  void changed(int k, double t) {
    w_.affected_by(k, t, aff_, aff_optics_);
    for (int j : aff_) push_motion(j, t);
    for (int j : aff_optics_) push_optics(j, t);
  }
  void predict(int k, double t) {
    push_motion(k, t);
    push_optics(k, t);
  }
  void push_motion(int k, double t) {
    pending_.resize(w_.size());
    pending_[k] = w_.next_motion_event(k, t);
    if (pending_[k].kind != WorldEventKind::none)
      q_.push({pending_[k].t, k, Kind::motion, ++mv_[k]});
    else
      ++mv_[k];
  }
  void push_optics(int k, double t) {
    const world::WorldEvent e = w_.next_optical_event(k, t);
    if (e.kind != WorldEventKind::none)
      q_.push({e.t, k, Kind::optics, ++ov_[k]});
    else
      ++ov_[k];
  }

  World w_;
  Scene scene_;
  std::mt19937_64 rng_;
  std::vector<robot::DrivePlant> plants_;
  std::vector<robot::IrLatch> latches_;
  std::vector<std::uint64_t> mv_, ov_, cv_;  // versions: only the latest of each counts
  std::vector<world::WorldEvent> pending_;
  std::vector<int> aff_, aff_optics_;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q_;
};

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void run(benchmark::State& state, Scene scene) {
  const int n = static_cast<int>(state.range(0));
  Loop loop(n, scene);
  double sim = 0, wall = 0, cpu = 0;
  std::int64_t events = 0;
  const double chunk = 1.0;  // simulated seconds per iteration
  for (auto _ : state) {
    const auto a = std::chrono::steady_clock::now();
    const double c = thread_cpu_s();
    events += loop.run(sim + chunk);
    cpu += thread_cpu_s() - c;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
    sim += chunk;
  }
  state.counters["rtf"] = sim / wall;
  state.counters["rtf_cpu"] = sim / cpu;
  state.counters["us_per_robot_s"] = 1e6 * wall / (sim * n);
  state.counters["events_per_s"] = events / sim;
  const world::PredictionStats& st = loop.world().stats();
  state.counters["motion_pred_per_s"] = st.motion_predictions / sim;
  state.counters["motion_eval_per_pred"] =
      static_cast<double>(st.motion_evaluations) / std::max<std::int64_t>(1, st.motion_predictions);
  state.counters["optics_pred_per_s"] = st.optical_predictions / sim;
  state.counters["optics_eval_per_pred"] = static_cast<double>(st.optical_evaluations) /
                                           std::max<std::int64_t>(1, st.optical_predictions);
}

void BM_World(benchmark::State& state) {
  run(state, state.range(1) != 0 ? Scene::all_emit : Scene::leader_only);
}
void BM_WorldMission(benchmark::State& state) {
  run(state, Scene::mission);
}

// One iteration simulates one second; the iteration counts fix the simulated span
// (600 s, 60 s, 10 s), so every configuration takes seconds, not minutes.
BENCHMARK(BM_WorldMission)
    ->Arg(3)
    ->ArgName("robots")
    ->Iterations(600)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WorldMission)
    ->Arg(100)
    ->ArgName("robots")
    ->Iterations(60)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WorldMission)
    ->Arg(1000)
    ->ArgName("robots")
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_World)
    ->Args({3, 0})
    ->Args({3, 1})
    ->ArgNames({"robots", "all_emit"})
    ->Iterations(600)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_World)
    ->Args({100, 0})
    ->Args({100, 1})
    ->ArgNames({"robots", "all_emit"})
    ->Iterations(60)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_World)
    ->Args({1000, 0})
    ->Args({1000, 1})
    ->ArgNames({"robots", "all_emit"})
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
