// The event-driven path of the Controller against the per-update reference: on random
// teams over the ideal medium (rates with rate_spread, phases, periods, tau, phi, psi,
// lambda, loss and latency, stalling and failing stages, world changes, instance
// changes, forced activations and deaths, some at the very instants of updates, every
// reading switch, post_levels on and off), both give byte-identical observer records and
// end states.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "behavior/alliance_team.hpp"
#include "behavior/controller.hpp"
#include "behavior/ideal_medium.hpp"

namespace gremlins::behavior {
namespace {

using des::Time;

// Every observer call as text, doubles in hex: equal text means equal records.
struct Recorder : AllianceObserver {
  void activated(RobotId r, SetId s, Time t, ActivationCause c) override {
    line("act", r, s, t, static_cast<int>(c));
  }
  void deactivated(RobotId r, SetId s, Time t, EndCause c) override {
    line("end", r, s, t, static_cast<int>(c));
  }
  void motivation(RobotId r, SetId s, Time t, double m, double rate, double theta,
                  RateReason why) override {
    char b[160];
    std::snprintf(b, sizeof b, "mot %u %u %lld %a %a %a %d\n", r, s,
                  static_cast<long long>(t.count_ns()), m, rate, theta, static_cast<int>(why));
    log += b;
  }
  void claim_heard(RobotId r, RobotId k, SetId s, Time t) override { line("heard", r, s, t, k); }
  void line(const char* what, RobotId r, SetId s, Time t, int x) {
    char b[96];
    std::snprintf(b, sizeof b, "%s %u %u %lld %d\n", what, r, s,
                  static_cast<long long>(t.count_ns()), x);
    log += b;
  }
  std::string log;
};

struct World : Sensors {
  bool applicable(TaskId t, SetId) const override { return need[t] && !blocked[t]; }
  bool notifies() const override { return true; }
  const std::vector<bool>& need;
  std::vector<bool> blocked;
  explicit World(const std::vector<bool>& n) : need(n), blocked(n.size(), false) {}
};

// Completes after d, fails after d, or stalls.
struct Stage : BehaviorSet {
  enum Kind { completes, fails, stalls };
  Stage(des::Simulator& sim, SetId s, Time d, Kind k) : sim(sim), s(s), d(d), kind(k) {}
  void activate(Controller& c) override {
    if (kind == stalls) return;
    ev = sim.schedule(d, [this, &c] {
      if (kind == completes) {
        c.complete(s);
      } else {
        c.fail(s);
      }
    });
  }
  void deactivate() override { sim.cancel(ev); }
  des::Simulator& sim;
  SetId s;
  Time d;
  Kind kind;
  des::EventId ev;
};

struct Config {
  std::uint64_t seed;
  int robots, sets, class_sets;
  AllianceConfig a;
  IdealMediumParams medium;
  bool shared_phase;
};

Config random_config(std::uint64_t seed, int robots = 0) {
  std::mt19937_64 g(seed);
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); };
  auto pick = [&](int n) { return static_cast<int>(g() % static_cast<std::uint64_t>(n)); };
  Config c;
  c.seed = seed;
  c.robots = robots > 0 ? robots : 2 + pick(6);
  c.class_sets = pick(5);
  c.sets = c.class_sets + 1 + pick(3);
  AllianceConfig& a = c.a;
  a.variant = pick(2) ? "thesis" : "refined";
  a.phi_from = pick(2) ? PhiFrom::task : PhiFrom::set;
  a.reset = pick(2) ? ResetRule::once_per_peer : ResetRule::per_set;
  a.progress_divisor = pick(2) ? ProgressDivisor::max_one_gamma : ProgressDivisor::one_plus_gamma;
  a.claims = pick(2) ? ClaimRule::window : ClaimRule::latest_board;
  a.acquiesce = static_cast<AcquiesceRule>(pick(3));
  a.post_levels = pick(2);
  const double periods[] = {0.05, 0.1, 0.25, 1.0, 0.0371};
  a.update_period_s = periods[pick(5)];
  a.tau_s = u(0.3, 6);
  a.rho_s = u(0.1, 2);
  a.theta = PerSetValue::scalar(u(5, 150));
  a.delta_fast = PerSetValue::scalar(u(0.5, 30));
  a.delta_slow = PerSetValue::scalar(u(0.1, 15));
  a.phi_s = PerSetValue::scalar(u(0.5, 30));
  a.psi_s = PerSetValue::scalar(u(0.5, 20));
  a.lambda_s = PerSetValue::scalar(u(2, 40));
  a.class_weights = {u(0.05, 2)};
  a.rate_spread = pick(3) ? u(0, 3) : 0;
  // Latency 0 makes the medium not notify: those teams run per-update in both runs.
  const int lat = pick(12);
  c.medium.latency_s = lat == 0 ? 0.0 : lat < 4 ? 0.1 : u(0.001, 0.3);
  c.medium.loss = pick(3) ? 0.0 : u(0, 0.5);
  c.shared_phase = pick(8) == 0;
  return c;
}

struct Outcome {
  std::string log;
  int lazy = 0;
};

Outcome run(const Config& cfg, bool event_driven) {
  std::mt19937_64 g(cfg.seed * 7919 + 1);
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); };
  auto pick = [&](std::int64_t n) {
    return static_cast<std::int64_t>(g() % static_cast<std::uint64_t>(n));
  };
  std::vector<SetId> cls;
  for (int s = 1; s <= cfg.class_sets; ++s) cls.push_back(static_cast<SetId>(s));
  std::vector<ClassSpec> classes;
  if (!cls.empty()) classes.push_back({"class", cls});
  const TaskTable table(cfg.sets, classes);
  des::Simulator sim;
  const des::RandomStreams streams(cfg.seed, 0);
  IdealMedium medium(sim, table, cfg.medium, cfg.seed, cfg.a.tau_s + 1);
  std::vector<bool> need(static_cast<std::size_t>(table.task_count()) + 1, true);
  Recorder rec;
  std::vector<std::unique_ptr<World>> worlds;
  std::vector<std::unique_ptr<Controller>> ctl;
  std::vector<std::unique_ptr<Stage>> stages;
  const Time period = Time::from_seconds(cfg.a.update_period_s);
  const auto pns = period.count_ns();
  std::vector<Time> phases;
  for (int r = 0; r < cfg.robots; ++r) {
    AllianceParams p = alliance_params_for(cfg.a, static_cast<std::size_t>(r),
                                           static_cast<std::size_t>(cfg.sets), &streams);
    p.event_driven = event_driven;
    Comms& comms =
        medium.attach(static_cast<RobotId>(r), cfg.a.rho_s, Time::from_seconds(u(0, cfg.a.rho_s)));
    worlds.push_back(std::make_unique<World>(need));
    ctl.push_back(std::make_unique<Controller>(sim, static_cast<RobotId>(r), table, p, comms,
                                               *worlds.back(), &rec));
    for (int s = 1; s <= cfg.sets; ++s) {
      // Durations on the robot's own update grid (ties with its updates) or anywhere.
      const Time d = pick(2) ? period * (1 + pick(60)) : Time::ns(1 + pick(20'000'000'000));
      const auto k = pick(10);
      const auto kind = k < 6 ? Stage::completes : k < 8 ? Stage::fails : Stage::stalls;
      stages.push_back(std::make_unique<Stage>(sim, static_cast<SetId>(s), d, kind));
      ctl.back()->set_action(static_cast<SetId>(s), stages.back().get());
    }
    const bool same = cfg.shared_phase && r > 0 && pick(2);
    phases.push_back(same ? phases[0] : Time::ns(pick(pns)));
  }
  for (int r = 0; r < cfg.robots; ++r) ctl[static_cast<std::size_t>(r)]->start(phases[r]);
  // The script: world changes, instance changes, forced activations and deaths, at
  // random instants or at the very instant of some robot's update.
  const double horizon = 90;
  struct Act {
    int what;
    std::size_t r;
    TaskId t;
    SetId s;
    std::uint16_t inst;
  };
  const int events = 4 + static_cast<int>(pick(20));
  std::vector<Act> acts;
  acts.reserve(static_cast<std::size_t>(events));
  const auto apply = [&](const Act& a) {
    const auto [what, r, t, s, inst] = a;
    if (what < 4) {
      need[t] = !need[t];
      for (auto& c : ctl) c->inputs_changed();
    } else if (what < 6) {
      worlds[r]->blocked[t] = !worlds[r]->blocked[t];
      ctl[r]->inputs_changed();
    } else if (what < 8) {
      for (auto& c : ctl) c->set_instance(t, inst);
    } else if (what < 9) {
      if (ctl[r]->running()) ctl[r]->activate_now(s);
    } else {
      medium.kill(static_cast<RobotId>(r));
      ctl[r]->stop();
    }
  };
  for (int i = 0; i < events; ++i) {
    Time at = Time::from_seconds(u(0, horizon));
    if (pick(2)) {
      const auto r = static_cast<std::size_t>(pick(cfg.robots));
      at = phases[r] + period * (at.count_ns() / pns);
    }
    Act a;
    a.what = static_cast<int>(pick(10));
    a.r = static_cast<std::size_t>(pick(cfg.robots));
    a.t = static_cast<TaskId>(1 + pick(table.task_count()));
    a.s = static_cast<SetId>(1 + pick(cfg.sets));
    a.inst = static_cast<std::uint16_t>(pick(4));
    acts.push_back(a);
    sim.schedule_at(at, [&apply, act = &acts.back()] { apply(*act); });
  }
  Outcome out;
  for (auto& c : ctl) out.lazy += c->event_driven();
  sim.run_until(Time::from_seconds(horizon + 10));
  out.log = rec.log;
  char b[160];
  for (auto& c : ctl) {
    const Board bd = c->board();
    std::snprintf(b, sizeof b, "final %u %d %u %u %u %u %u\n", c->id(), c->running(), c->active(),
                  c->completed(), bd.active_set, bd.impatience, bd.acquiescence);
    out.log += b;
    for (int s = 1; s <= cfg.sets; ++s) {
      std::snprintf(b, sizeof b, " m%d %a", s, c->motivation(static_cast<SetId>(s)));
      out.log += b;
    }
    out.log += "\n";
  }
  std::snprintf(b, sizeof b, "posts %llu\n", static_cast<unsigned long long>(medium.posts()));
  out.log += b;
  return out;
}

TEST(EventDriven, SameRecordsAndOutcomesAsThePerUpdatePathOnRandomTeams) {
  int lazy_runs = 0, records = 0;
  std::uint64_t first = 1, last = 240;
  // EVENT_DRIVEN_SEEDS=n: a longer search (seeds 1..n) than CI runs.
  if (const char* n = std::getenv("EVENT_DRIVEN_SEEDS")) last = std::strtoull(n, nullptr, 10);
  if (const char* one = std::getenv("EVENT_DRIVEN_SEED")) {
    first = last = std::strtoull(one, nullptr, 10);
    const Config cfg = random_config(first);
    std::fprintf(stderr,
                 "robots %d sets %d class %d variant %s phi_from %d reset %d div %d claims %d "
                 "acq %d levels %d period %g tau %g rho %g theta %g fast %g slow %g phi %g psi "
                 "%g lambda %g spread %g latency %g loss %g shared %d\n",
                 cfg.robots, cfg.sets, cfg.class_sets, cfg.a.variant.c_str(),
                 static_cast<int>(cfg.a.phi_from), static_cast<int>(cfg.a.reset),
                 static_cast<int>(cfg.a.progress_divisor), static_cast<int>(cfg.a.claims),
                 static_cast<int>(cfg.a.acquiesce), cfg.a.post_levels, cfg.a.update_period_s,
                 cfg.a.tau_s, cfg.a.rho_s, cfg.a.theta.rows[0][0], cfg.a.delta_fast.rows[0][0],
                 cfg.a.delta_slow.rows[0][0], cfg.a.phi_s.rows[0][0], cfg.a.psi_s.rows[0][0],
                 cfg.a.lambda_s.rows[0][0], cfg.a.rate_spread, cfg.medium.latency_s,
                 cfg.medium.loss, cfg.shared_phase);
    const Outcome ref = run(cfg, false), ev = run(cfg, true);
    std::FILE* f = std::fopen("/tmp/ed-ref.log", "w");
    std::fputs(ref.log.c_str(), f);
    std::fclose(f);
    f = std::fopen("/tmp/ed-ev.log", "w");
    std::fputs(ev.log.c_str(), f);
    std::fclose(f);
  }
  for (std::uint64_t seed = first; seed <= last; ++seed) {
    const Config cfg = random_config(seed);
    const Outcome ref = run(cfg, false);
    const Outcome ev = run(cfg, true);
    EXPECT_EQ(ref.lazy, 0);
    lazy_runs += ev.lazy > 0;
    records += static_cast<int>(std::count(ref.log.begin(), ref.log.end(), '\n'));
    if (ref.log != ev.log) {
      std::size_t i = 0;
      while (i < ref.log.size() && i < ev.log.size() && ref.log[i] == ev.log[i]) ++i;
      const std::size_t from =
          ref.log.rfind('\n', i) == std::string::npos ? 0 : ref.log.rfind('\n', i) + 1;
      ADD_FAILURE() << "seed " << seed
                    << ": first difference\nreference: " << ref.log.substr(from, 200)
                    << "\nevent-driven: " << ev.log.substr(from, 200);
    }
  }
  // Most teams ran event-driven (the others share an update instant, or their medium
  // has no latency: per-update).
  EXPECT_GT(lazy_runs, 150);
  EXPECT_GT(records, 20000);
}

TEST(EventDriven, SameRecordsWithManyObservers) {
  for (std::uint64_t seed = 1001; seed <= 1006; ++seed) {
    Config cfg = random_config(seed, 40);
    cfg.shared_phase = false;
    if (cfg.medium.latency_s <= 0) cfg.medium.latency_s = 0.05;
    const Outcome ref = run(cfg, false), ev = run(cfg, true);
    EXPECT_EQ(ev.lazy, 40) << "seed " << seed;
    EXPECT_TRUE(ref.log == ev.log) << "seed " << seed;
  }
}

// Steps far below the rounding of m (m may never reach theta, or reaches it by
// rounding only), huge steps, and thresholds far from the rates.
TEST(EventDriven, SameRecordsAtExtremeRatesAndThresholds) {
  const double thetas[] = {1e-3, 1.0, 1e6, 3e15};
  const double rates[] = {1e-14, 1e-6, 7.3, 1e4};
  std::uint64_t seed = 2001;
  for (const double theta : thetas) {
    for (const double rate : rates) {
      Config cfg = random_config(seed++, 3);
      cfg.shared_phase = false;
      if (cfg.medium.latency_s <= 0) cfg.medium.latency_s = 0.05;
      cfg.a.theta = PerSetValue::scalar(theta);
      cfg.a.delta_fast = PerSetValue::scalar(rate);
      cfg.a.delta_slow = PerSetValue::scalar(rate / 3);
      const Outcome ref = run(cfg, false), ev = run(cfg, true);
      EXPECT_EQ(ev.lazy, 3);
      EXPECT_TRUE(ref.log == ev.log) << "theta " << theta << " rate " << rate;
    }
  }
}

// Where the path cannot be exact it is not used: sensors that do not notify, a medium
// without latency, robots that share update instants.
TEST(EventDriven, FallsBackToPerUpdateWhereInputsCannotBeFollowed) {
  const TaskTable table(2, {});
  des::Simulator sim;
  IdealMedium fast(sim, table, {0.01, 0}, 1, 6), instant(sim, table, {0.0, 0}, 1, 6);
  struct Pull : Sensors {
    bool applicable(TaskId, SetId) const override { return true; }
  } pull;
  const std::vector<bool> need(3, true);
  World push(need);
  AllianceParams p;
  p.sets.assign(2, SetParams{});
  Controller a(sim, 0, table, p, fast.attach(0, 1, Time::zero()), pull);
  Controller b(sim, 0, table, p, instant.attach(0, 1, Time::zero()), push);
  Controller c(sim, 1, table, p, fast.attach(1, 1, Time::zero()), push);
  a.start(Time::ms(1));
  b.start(Time::ms(2));
  c.start(Time::ms(3));
  EXPECT_FALSE(a.event_driven());
  EXPECT_FALSE(b.event_driven());
  EXPECT_TRUE(c.event_driven());
  p.event_driven = false;
  Controller e(sim, 2, table, p, fast.attach(2, 1, Time::zero()), push);
  e.start(Time::ms(4));
  EXPECT_FALSE(e.event_driven());
  // f on c's update instants: both per-update from then on.
  IdealMedium third(sim, table, {0.01, 0}, 1, 6);
  AllianceParams q;
  q.sets = p.sets;
  Controller f(sim, 0, table, q, third.attach(0, 1, Time::zero()), push);
  f.start(Time::ms(3));
  EXPECT_FALSE(f.event_driven());
  EXPECT_FALSE(c.event_driven());
}

}  // namespace
}  // namespace gremlins::behavior
