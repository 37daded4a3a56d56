#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <memory>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

#include "behavior/gait_table.hpp"
#include "des/cpu_clock.hpp"
#include "des/run_budget.hpp"
#include "mission/mission_impl.hpp"

namespace gremlins::mission::detail {

using behavior::MissionState;

// The climb on a kernel of its own. The trial schedules only its own events and reads
// nothing of the rest of the mission until it ends, and the mission reads nothing of the
// trial while it runs except whether it has finished; the one thing that crosses over is
// a chain member's death, which fails the trial at that instant. So the two kernels are
// run in one merged order, defined here: by time, then priority level, the mission's
// event first where both are equal (the reference, run_climb_merged), or, with a second
// thread, the climb's kernel runs ahead and the mission's waits only where the order
// needs it (run_climb_ahead): before each of its events, until the climb has run every
// event that comes before it. Both give the same events, results and kernel_events.
// Events from the time limit on are not run (the climb then ends "time_limit").
struct Mission::ClimbRun {
  const ClimbParams& cp;
  des::Time limit;
  des::Time start;  // the climb's start on the mission's clock
  const std::vector<int>& chain;
  const std::vector<double>& start_q;
  std::unique_ptr<des::Simulator> sim;  // the climb's kernel
  std::unique_ptr<ClimbTrial> trial;    // on *sim
  std::size_t deaths_seen = 0;          // Mission::dead_.size() at the last look
};

namespace {

// An event's place in the merged order as one integer, for the climb's thread to publish
// (time in ns, below 2^55 there, then the priority level): a smaller key runs first; at
// equal keys the mission's event first.
std::uint64_t order_key(des::Time t, std::uint8_t level) {
  return (static_cast<std::uint64_t>(t.count_ns()) << 8) | level;
}
std::uint64_t order_key(const des::Simulator::NextEvent& e) {
  return order_key(e.time, e.level);
}
constexpr std::uint64_t kNoMore = ~std::uint64_t{0};

// A hint to the core that this is a spin-wait loop.
inline void spin_pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Where the climb's thread starts. A new thread may start on its parent's CPU and wait
// there, runnable, until the load balancer moves it: on the 2-core machine half of the
// default missions lost 6 ms of a 13 ms climb that way. So the starting thread restricts
// the new one to the other CPUs this process may use (if there are any) before letting it
// run, and the new one then takes the whole set back: a placement, not a pinning.
class StartElsewhere {
 public:
  // By the starting thread, once the new thread exists.
  void place([[maybe_unused]] std::thread::native_handle_type thread) {
#if defined(__linux__)
    const int here = sched_getcpu();
    if (here >= 0 && sched_getaffinity(0, sizeof allowed_, &allowed_) == 0) {
      cpu_set_t other = allowed_;
      CPU_CLR(here, &other);
      if (CPU_COUNT(&other) > 0)
        restore_ = pthread_setaffinity_np(thread, sizeof other, &other) == 0;
    }
#endif
    placed_.store(true, std::memory_order_release);
    placed_.notify_one();
  }
  // By the new thread, first.
  void settle() {
    // Asleep, not spinning: started on the parent's CPU, a spinning thread would keep the
    // parent from placing it until the scheduler stepped in.
    while (!placed_.load(std::memory_order_acquire)) placed_.wait(false, std::memory_order_acquire);
#if defined(__linux__)
    if (restore_) pthread_setaffinity_np(pthread_self(), sizeof allowed_, &allowed_);
#endif
  }

 private:
  std::atomic<bool> placed_{false};
#if defined(__linux__)
  bool restore_ = false;
  cpu_set_t allowed_{};
#endif
};

}  // namespace

void Mission::begin_climb(ClimbRun& c, std::unique_ptr<des::Simulator> kernel) {
  c.trial.reset();
  c.sim = kernel ? std::move(kernel) : std::make_unique<des::Simulator>();
  c.sim->advance_clock(c.start);
  c.trial =
      std::make_unique<ClimbTrial>(*c.sim, c.cp, streams_, "climb/", false, &climb_workspace_);
  c.trial->start();
}

int Mission::dead_member(const std::vector<int>& chain) {
  for (const int id : chain)
    if (!robot(id).alive) return id;
  return -1;
}

int Mission::died_in_chain(ClimbRun& c) {
  if (dead_.size() == c.deaths_seen) return -1;  // nobody died since the last look
  c.deaths_seen = dead_.size();
  return dead_member(c.chain);
}

void Mission::fail_climb(ClimbRun& c, int dead) {
  c.sim->advance_clock(sim_.now());
  c.trial->fail(ClimbOutcome::dead_robot, "dead-robot-in-chain",
                "robot " + std::to_string(dead) + " of the chain died during the climb");
}

void Mission::run_climb_merged(ClimbRun& c) {
  des::Simulator& cs = *c.sim;
  const des::Time last = c.limit - des::Time::ns(1);  // events from the limit on do not run
  const auto progress = [&](des::Time at) {
    if (obs_)
      obs_->climb_progress(c.trial->result(), c.start.to_seconds(), at.to_seconds(), c.cp.gait,
                           c.chain, c.start_q);
  };
  while (!c.trial->finished()) {
    const auto k = cs.next_event();
    const bool k_ok = k && k->time < c.limit;
    // The mission's events up to the climb's next one (at its very place: the mission's
    // first), or up to the limit.
    while (sim_.step_through(k_ok ? k->time : last, k_ok ? k->level : 0xFF)) {
      if (const int d = died_in_chain(c); d >= 0) {
        fail_climb(c, d);
        progress(sim_.now());
        return;
      }
      progress(sim_.now());
    }
    if (!k_ok) break;
    cs.step();
    progress(k->time);
  }
}

// The climb's thread, where the climb may run ahead (climb_may_run_ahead), started with
// the mission. While the mission runs up to the climb, it makes what the climb's start
// needs and that does not depend on the mission's state: the climb's kernel, and in the
// mission's workspace the solver for a chain of the whole team (a chain of another size
// gets its own at the climb, as without this thread). Neither is then on the mission's
// path, nor is the thread's start. At the climb (go) it builds and starts the trial and
// runs the climb's kernel ahead (run_climb_ahead). A mission that ends without a climb
// stops it at the end.
class Mission::ClimbAhead {
 public:
  // What the thread publishes once it has the climb: every climb event with a key below
  // `next` has run (kNoMore: it runs no more; then `finished`, `at_start`, `final_key` and
  // `error` are set).
  std::atomic<std::uint64_t> next{0};
  bool finished = false;
  bool at_start = false;  // the trial ended at its start (a brown-out): nothing of it ran
  std::uint64_t final_key = 0;
  std::exception_ptr error;

  explicit ClimbAhead(Mission& m) : m_(m), account_(des::CpuAccount::current()) {
    thread_ = std::jthread([this](std::stop_token stop) { body(stop); });
    start_.place(thread_.native_handle());
  }
  ~ClimbAhead() { stop(); }
  ClimbAhead(const ClimbAhead&) = delete;
  ClimbAhead& operator=(const ClimbAhead&) = delete;

  // Hands the climb over to the thread (once).
  void go(ClimbRun& c) {
    run_ = &c;
    order_.store(kGo, std::memory_order_release);
    order_.notify_one();
  }
  // Waits for the thread to end (after go: once the climb runs no more).
  void join() {
    if (thread_.joinable()) thread_.join();
  }
  // Stops the thread after its current event (or before the climb) and waits for it.
  void stop() {
    if (!thread_.joinable()) return;
    thread_.request_stop();
    std::uint32_t idle = kIdle;
    if (order_.compare_exchange_strong(idle, kQuit, std::memory_order_acq_rel)) order_.notify_one();
    thread_.join();
  }

 private:
  static constexpr std::uint32_t kIdle = 0, kGo = 1, kQuit = 2;

  void body(std::stop_token stop) {
    des::CpuAccount::adopt(account_);
    start_.settle();
    prepare();
    while (order_.load(std::memory_order_acquire) == kIdle)
      order_.wait(kIdle, std::memory_order_acquire);
    if (order_.load(std::memory_order_acquire) == kGo) {
      try {
        climb(stop);
      } catch (...) {
        error = std::current_exception();
      }
      next.store(kNoMore, std::memory_order_release);
      next.notify_one();
    }
    if (account_) account_->add(des::thread_cpu_seconds());
  }

  // Ahead of the climb: nothing it makes changes a result (a kernel with no events, and
  // a solver that each trial re-initialises), so a failure here is left to the climb's
  // own construction, which repeats the work and reports it.
  void prepare() {
    try {
      kernel_ = std::make_unique<des::Simulator>();
      ClimbParams cp = m_.climb_params_for(m_.n_);
      cp.start_dod.assign(static_cast<std::size_t>(cp.robots), 0.0);
      des::Simulator scratch;
      const ClimbTrial shape(scratch, cp, m_.streams_, "climb/", false, &m_.climb_workspace_);
    } catch (...) {
      m_.climb_workspace_.solver.reset();
    }
  }

  void climb(const std::stop_token& stop) {
    ClimbRun& c = *run_;
    m_.begin_climb(c, std::move(kernel_));
    des::Simulator& cs = *c.sim;
    ClimbTrial& trial = *c.trial;
    if (trial.finished()) {
      finished = at_start = true;
      return;
    }
    while (!trial.finished() && !stop.stop_requested()) {
      const auto n = cs.next_event();
      if (!n || n->time >= c.limit) break;
      const std::uint64_t k = order_key(*n);
      next.store(k, std::memory_order_release);
      next.notify_one();
      cs.step();
      if (trial.finished()) {
        finished = true;
        final_key = k;
      }
    }
  }

  Mission& m_;
  des::CpuAccount* account_;
  StartElsewhere start_;
  std::atomic<std::uint32_t> order_{kIdle};
  ClimbRun* run_ = nullptr;
  std::unique_ptr<des::Simulator> kernel_;
  std::jthread thread_;  // last: started once the rest exists
};

void Mission::StopClimbAhead::operator()(ClimbAhead* a) const {
  delete a;
}

void Mission::start_climb_thread() {
  climb_ahead_.reset(new ClimbAhead(*this));
}

bool Mission::climb_may_run_ahead() const {
  const des::RunBudget* budget = des::RunBudget::current();
  return threads_ >= 2 && cfg_.climb && cfg_.climb_thread && !obs_ &&
         !(budget && budget->limited()) &&
         des::Time::from_seconds(cfg_.limit_s()).count_ns() < (std::int64_t{1} << 55);
}

void Mission::run_climb_ahead(ClimbRun& c) {
  ClimbAhead& a = *climb_ahead_;
  // Leaving by an exception (a mission event threw) stops the thread here: it uses c,
  // which does not outlive the caller.
  struct StopOnThrow {
    ClimbAhead& a;
    ~StopOnThrow() { a.stop(); }  // after join() or stop() below, nothing to do
  } const guard{a};
  a.go(c);
  int died = -1;
  std::uint64_t died_key = 0;
  // Waits until the climb has run every event before `key` (or runs no more).
  const auto wait_before = [&](std::uint64_t key) {
    std::uint64_t v = a.next.load(std::memory_order_acquire);
    for (int spin = 0; v < key && spin < 4096; ++spin) {
      spin_pause();
      v = a.next.load(std::memory_order_acquire);
    }
    while (v < key) {
      a.next.wait(v, std::memory_order_acquire);
      v = a.next.load(std::memory_order_acquire);
    }
    return v;
  };
  const des::Time last = c.limit - des::Time::ns(1);
  std::uint64_t v = a.next.load(std::memory_order_acquire);
  for (;;) {
    // The mission's events that come no later than the climb's next unrun event (key v:
    // at its very place the mission's first), or, once the climb runs no more, than its
    // final event or the limit.
    std::uint64_t bound = v;
    if (v == kNoMore) {
      if (a.error || a.at_start) break;
      bound = a.finished ? a.final_key : kNoMore;
    }
    des::Time t = last;
    std::uint8_t level = 0xFF;
    if (bound != kNoMore && des::Time::ns(static_cast<std::int64_t>(bound >> 8)) <= last) {
      t = des::Time::ns(static_cast<std::int64_t>(bound >> 8));
      level = static_cast<std::uint8_t>(bound & 0xFF);
    }
    while (const auto ran = sim_.step_through(t, level)) {
      if (const int d = died_in_chain(c); d >= 0) {
        died = d;
        died_key = order_key(*ran);
        break;
      }
    }
    if (died >= 0) break;
    if (v == kNoMore) break;  // the climb is over and every mission event before it ran
    const auto m = sim_.next_event();
    if (!m || m->time >= c.limit) break;  // the climb runs on alone
    v = wait_before(order_key(*m));
  }
  // Without a death the climb runs on to its end (the mission's kernel may have run out
  // first).
  if (died >= 0) {
    a.stop();
  } else {
    a.join();
  }
  if (a.error) std::rethrow_exception(a.error);
  if (died < 0) return;
  // The climb's thread may have run past the death: replay the trial from its start (the
  // same draws, the same events) up to the death's place in the order, and fail it there.
  begin_climb(c);
  while (!c.trial->finished()) {
    const auto n = c.sim->next_event();
    if (!n || order_key(*n) >= died_key) break;
    c.sim->step();
  }
  fail_climb(c, died);
}

ClimbParams Mission::climb_params_for(int members) const {
  ClimbParams cp = cfg_.climb_params;
  // The configured table is for another chain: the travelling wave for this chain's size
  // (its N = 3 is table 5.1); validate warns, and the result names the gait that ran.
  if (cp.gait.robots != members) cp.gait = behavior::generate_travelling_wave_gait(members);
  cp.robots = cp.gait.robots;  // the robot count follows the gait table
  cp.start_dod.clear();
  return cp;
}

// Climb and decoupling: the docked chain (the docking leader's, every living robot in it)
// climbs (ClimbTrial on a kernel of its own, ClimbRun above, from the charge each robot
// has left) and, on success, decouples at the top, rear robot first, decouple_s each.
// A dead robot cannot move its lift or its wheels: a chain with a dead member does not
// climb (outcome "dead_robot", mechanism "dead-robot-in-chain"), and a member that dies
// during the climb stops it the same way. (A dead robot at the rear has left the chain
// already: the robot in front of it decoupled and became the docking leader.)
// The climb's trial samples its state every 1 / trace_pose_rate_hz whether or not an
// observer listens, so that observing changes no result (without one the samples are
// not kept).
void Mission::climb() {
  mark_phase(PhaseMark::climbing);
  for (auto& r : robots_) {
    if (r->ctl) r->ctl->stop();
    r->enter(MissionState::climbing);
  }
  if (!cfg_.climb) {
    end_reason_ = "done";
    for (auto& r : robots_) r->fsm = behavior::MissionFsm{};
    return;
  }
  const des::Time limit = des::Time::from_seconds(cfg_.limit_s());
  const std::vector<int> chain = world_.chain(world_.root(docking_leader_));
  const int members = static_cast<int>(chain.size());
  if (const int d = dead_member(chain); d >= 0) {
    climb_ = ClimbSummary{"dead_robot", "dead-robot-in-chain", 0, 0, chain, false, ""};
    if (obs_) obs_->climb_end(t(), climb_->outcome, climb_->mechanism);
    for (auto& r : robots_) r->enter(MissionState::failed);
    end_reason_ = "failed: climb dead_robot (robot " + std::to_string(d) + " in the chain is dead)";
    return;
  }
  const bool generated = cfg_.climb_params.gait.robots != members;
  ClimbParams cp = climb_params_for(members);
  for (const int id : chain)
    cp.start_dod.push_back(robot(id).plant->charge_drawn_ah(t()) /
                           cfg_.world.drive.battery.capacity_ah);
  const double climb_start = t();
  cp.trace_dt_s = 1 / cfg_.trace_pose_rate_hz;
  cp.keep_trace = obs_ != nullptr;  // the samples' events run either way
  std::vector<double> start_q;
  for (const int id : chain) start_q.push_back(robot(id).plant->charge_drawn_ah(t()));
  ClimbRun run{cp, limit, sim_.now(), chain, start_q, nullptr, nullptr, dead_.size()};
  const bool ahead = climb_ahead_ != nullptr;
  if (ahead) {
    run_climb_ahead(run);  // the climb's thread builds and starts the trial
  } else {
    begin_climb(run);
    run_climb_merged(run);
  }
  climb_ahead_ran_ = ahead;
  climb_events_ = run.sim->stats().executed;
  // The merged clock: the later of the two kernels' last events.
  if (run.sim->now() > sim_.now()) sim_.advance_clock(run.sim->now());
  const ClimbTrial& trial = *run.trial;
  const ClimbResult& res = trial.result();
  const bool finished = trial.finished();
  if (obs_) {
    obs_->climb_progress(res, climb_start, t(), cp.gait, chain, start_q);
    // The climb's charge (its own battery model) on top of the charge at its start;
    // the bus voltage of the last sample.
    for (std::size_t k = 0; k < chain.size(); ++k) {
      const double used = k < res.charge_used_ah.size() ? res.charge_used_ah[k] : 0;
      const double v = !res.trace.empty() && k < res.trace.back().bus_v.size()
                           ? res.trace.back().bus_v[k]
                           : robot(chain[k]).plant->bus_voltage();
      obs_->battery(t(), chain[k], start_q[k] + used, v);
    }
  }
  climb_ = ClimbSummary{finished ? outcome_name(res.outcome) : "time_limit",
                        finished ? res.mechanism : "time-limit",
                        finished ? res.time_s : t() - climb_start,
                        res.stair_reached,
                        chain,
                        generated,
                        cp.gait.name};
  if (finished) {
    for (std::size_t k = 0; k < chain.size(); ++k)
      robot(chain[k]).climb_q = k < res.charge_used_ah.size() ? res.charge_used_ah[k] : 0;
  }
  if (obs_) obs_->climb_end(t(), climb_->outcome, climb_->mechanism);
  if (!(finished && res.outcome == ClimbOutcome::success)) {
    for (auto& r : robots_) r->enter(MissionState::failed);
    end_reason_ = "failed: climb " + climb_->outcome;
    return;
  }
  for (auto& r : robots_) r->enter(MissionState::decoupling);
  for (std::size_t k = chain.size(); k-- > 1;) {
    sim_.schedule(des::Time::from_seconds(cfg_.decouple_s * static_cast<double>(chain.size() - k)),
                  [this, id = chain[k]] {
                    world_.decouple(id, t());
                    if (obs_) obs_->decouple(t(), id);
                  });
  }
  const des::Time end =
      sim_.now() + des::Time::from_seconds(cfg_.decouple_s * static_cast<double>(chain.size() - 1));
  sim_.run_until(std::min(end, limit));
  for (auto& r : robots_) r->enter(MissionState::done);
  end_reason_ = "done";
}

}  // namespace gremlins::mission::detail
