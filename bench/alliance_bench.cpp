// Speed of the behaviour layer over the ideal medium: N robots x 8 behaviour sets updated
// at 10 Hz, everything on one kernel (motivation updates, board posts, lazy delivery).
//   build/bench/alliance_bench [robots=1000] [simulated_s=600] [loss=0] [--per-update]
// --per-update runs the reference path (alliance.event_driven false: every update run),
// to time it beside the default event-driven path; both give the same docks, chores and
// board changes.
// The load is mission-like: a class of five sets (a docking-like task whose instances
// follow one another: whoever completes it leaves the pool and a new instance starts)
// and three standalone chores that reappear 30 s after they are done and take 5 s. The
// team is heterogeneous, as ALLIANCE teams are (the thesis sets the rates per robot):
// for each task the robots' delta_fast rank them 10 s, 12 s, 14 s ... from 0 to theta,
// so one robot takes a free task and the others hear its claim before they would cross
// (identical rates would make hundreds start at once, an O(N^2) regime that
// alliance-takeover --set observers=1000 measures instead). Prints one JSON object with
// the real-time factor and what was done, so a run that did nothing is visible.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <random>
#include <string_view>
#include <vector>

#include "behavior/controller.hpp"
#include "behavior/ideal_medium.hpp"

namespace {

using namespace gremlins;
using behavior::SetId;
using des::Time;

struct World {
  std::vector<bool> docked;
  bool chore_needed[3] = {true, true, true};
  std::uint16_t instance = 1;
};

class Sense final : public behavior::Sensors {
 public:
  Sense(const World& w, std::size_t r) : w_(w), r_(r) {}
  bool applicable(behavior::TaskId, SetId e) const override {
    if (e == 1) return !w_.docked[r_];
    return w_.chore_needed[e - 6];
  }
  bool notifies() const override { return true; }  // main() calls inputs_changed()

 private:
  const World& w_;
  std::size_t r_;
};

class Stage final : public behavior::BehaviorSet {
 public:
  Stage(des::Simulator& sim, SetId s, Time d, std::function<void()> done = {})
      : sim_(sim), s_(s), d_(d), done_(std::move(done)) {}
  void activate(behavior::Controller& c) override {
    ev_ = sim_.schedule(d_, [this, &c] {
      c.complete(s_);
      if (done_) done_();
    });
  }
  void deactivate() override { sim_.cancel(ev_); }

 private:
  des::Simulator& sim_;
  SetId s_;
  Time d_;
  std::function<void()> done_;
  des::EventId ev_;
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<const char*> pos;
  bool event_driven = true;
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) == "--per-update") {
      event_driven = false;
    } else {
      pos.push_back(argv[i]);
    }
  }
  const int robots = pos.size() > 0 ? std::atoi(pos[0]) : 1000;
  const double seconds = pos.size() > 1 ? std::atof(pos[1]) : 600;
  const double loss = pos.size() > 2 ? std::atof(pos[2]) : 0;
  des::Simulator sim;
  const behavior::TaskTable table(8, {{"dock", {1, 2, 3, 4, 5}}});
  behavior::IdealMedium medium(sim, table, {0.01, loss}, 7, 6);
  World w;
  w.docked.assign(static_cast<std::size_t>(robots), false);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<std::unique_ptr<Sense>> sensors;
  std::vector<std::unique_ptr<behavior::Controller>> ctl;
  std::vector<std::unique_ptr<Stage>> stages;
  std::uint64_t docks = 0, chores = 0;
  const behavior::TaskId dock = table.task_of(1);
  for (int r = 0; r < robots; ++r) {
    behavior::AllianceParams p;
    p.sets.assign(8, behavior::SetParams{});
    p.update_period_s = 0.1;
    p.event_driven = event_driven;
    for (const SetId e : {1, 6, 7, 8}) {
      const long rank = (static_cast<long>(r) * 7919 + e * 104729) % robots;
      p.sets[e - 1].delta_fast = p.sets[e - 1].theta / (10.0 + 2.0 * static_cast<double>(rank));
    }
    behavior::Comms& comms =
        medium.attach(static_cast<behavior::RobotId>(r), 1.0, Time::from_seconds(u(rng)));
    sensors.push_back(std::make_unique<Sense>(w, static_cast<std::size_t>(r)));
    ctl.push_back(std::make_unique<behavior::Controller>(sim, static_cast<behavior::RobotId>(r),
                                                         table, p, comms, *sensors.back()));
    auto* c = ctl.back().get();
    c->set_instance(dock, w.instance);
    for (SetId s = 1; s <= 5; ++s) {
      std::function<void()> done;
      if (s == 5)
        done = [&, r] {
          w.docked[static_cast<std::size_t>(r)] = true;
          ctl[static_cast<std::size_t>(r)]->inputs_changed();
          ++docks;
          ++w.instance;
          for (auto& x : ctl) x->set_instance(dock, w.instance);
        };
      stages.push_back(std::make_unique<Stage>(sim, s, Time::s(4 + s), done));
      c->set_action(s, stages.back().get());
    }
    for (SetId s = 6; s <= 8; ++s) {
      stages.push_back(std::make_unique<Stage>(sim, s, Time::s(5), [&, s] {
        if (!w.chore_needed[s - 6]) return;
        ++chores;
        w.chore_needed[s - 6] = false;
        for (auto& x : ctl) x->inputs_changed();
        sim.schedule(Time::s(30), [&, s] {
          w.chore_needed[s - 6] = true;
          for (auto& x : ctl) x->inputs_changed();
        });
      }));
      c->set_action(s, stages.back().get());
    }
    c->start(Time::from_seconds(0.1 * u(rng)));
  }
  const auto t0 = std::chrono::steady_clock::now();
  sim.run_until(Time::from_seconds(seconds));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "{\"robots\": %d, \"event_driven\": %s, \"sets\": 8, \"update_hz\": 10, \"loss\": %g, "
      "\"simulated_s\": %g, "
      "\"wall_s\": %.3f, \"real_time_factor\": %.1f, \"kernel_events\": %llu, \"docks\": %llu, "
      "\"chores\": %llu, \"board_changes\": %llu}\n",
      robots, event_driven ? "true" : "false", loss, seconds, wall, seconds / wall,
      static_cast<unsigned long long>(sim.stats().executed), static_cast<unsigned long long>(docks),
      static_cast<unsigned long long>(chores), static_cast<unsigned long long>(medium.posts()));
}
