// The event-driven path of the Controller (controller.hpp, "Event-driven updates").
#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <unordered_map>
#include <vector>

#include "behavior/controller.hpp"

namespace gremlins::behavior {

namespace {

// The update grids of the running event-driven controllers, per kernel: robots whose
// updates share an instant must run per-update (their order at it is their start order).
struct Grids {
  // period -> offset (origin mod period) -> controllers
  std::map<std::int64_t, std::unordered_map<std::int64_t, std::vector<Controller*>>> by_period;
};
std::mutex grids_mutex;
std::unordered_map<const des::Simulator*, Grids> grids;

std::int64_t offset_of(des::Time origin, std::int64_t period) {
  const std::int64_t o = origin.count_ns() % period;
  return o < 0 ? o + period : o;
}

}  // namespace

des::Time Controller::at_index(std::int64_t k) const {
  if (k == kNever) return des::Time::max();
  const std::int64_t p = period_.count_ns();
  if (k > (des::Time::max().count_ns() - origin_.count_ns()) / p) return des::Time::max();
  return origin_ + period_ * k;
}

std::int64_t Controller::index_at_or_after(des::Time t) const {
  if (t == des::Time::max()) return kNever;
  if (t <= origin_) return 0;
  return (t - origin_ + period_ - des::Time::ns(1)) / period_;
}

// The first update that has not run: updates before now ran (or were skipped as pure
// additions); the one at now runs after this event (priority::last) unless it has run.
std::int64_t Controller::first_unrun() const {
  return std::max(done_ + 1, index_at_or_after(sim_.now()));
}

Controller::~Controller() {
  leave_registry();
  if (lazy_ && running_) comms_.listen(nullptr);
}

void Controller::enter_registry() {
  const std::int64_t p = period_.count_ns();
  const std::int64_t o = offset_of(origin_, p);
  std::vector<Controller*> shared;
  {
    std::lock_guard<std::mutex> lock(grids_mutex);
    Grids& g = grids[&sim_];
    for (auto& [q, offsets] : g.by_period) {
      if (q == p) {
        const auto it = offsets.find(o);
        if (it != offsets.end()) shared.insert(shared.end(), it->second.begin(), it->second.end());
        continue;
      }
      const std::int64_t d = std::gcd(p, q);
      for (auto& [oq, list] : offsets)
        if ((o - oq) % d == 0) shared.insert(shared.end(), list.begin(), list.end());
    }
    // Per-update robots stay listed, so that a later one on their instants joins them.
    g.by_period[p][o].push_back(this);
    registered_ = true;
  }
  if (shared.empty()) return;
  for (Controller* c : shared) c->to_per_update();
  to_per_update();
}

void Controller::leave_registry() {
  if (!registered_) return;
  std::lock_guard<std::mutex> lock(grids_mutex);
  registered_ = false;
  const auto gi = grids.find(&sim_);
  if (gi == grids.end()) return;
  const std::int64_t p = period_.count_ns();
  auto& offsets = gi->second.by_period[p];
  auto& list = offsets[offset_of(origin_, p)];
  std::erase(list, this);
  if (list.empty()) offsets.erase(offset_of(origin_, p));
  if (offsets.empty()) gi->second.by_period.erase(p);
  if (gi->second.by_period.empty()) grids.erase(gi);
}

void Controller::to_per_update() {
  if (!lazy_) return;
  comms_.listen(nullptr);
  const std::int64_t k = first_unrun();
  for (int t = 1; t <= table_.task_count(); ++t) catch_up(static_cast<TaskId>(t), k - 1);
  lazy_ = false;
  const bool first_pending = done_ < 0 && wake_k_ == 0;
  wake_k_ = kNever;
  // Its first update, scheduled by start(), runs as the per-update path's first one.
  if (!running_ || first_pending) return;
  sim_.cancel(timer_);
  timer_ = sim_.schedule_at(at_index(k), des::priority::last, [this] { tick(); });
}

void Controller::catch_up(TaskId t, std::int64_t k) {
  Lazy& lz = lazy_tasks_[t];
  if (k <= lz.sync) return;
  if (lz.adds) {
    const SetId e = table_.entry(t);
    double m = m_[e];
    for (std::int64_t j = lz.sync; j < k; ++j) m = add_step(m, lz.rate, dt_s_);
    m_[e] = m;
  }
  lz.sync = k;
}

// From stop(): the state the per-update path leaves, for the accessors.
void Controller::freeze() {
  if (!lazy_) return;
  const std::int64_t k = first_unrun();
  if (p_.post_levels && active_ == kIdle) board_ = board_after(k - 1);
  for (int t = 1; t <= table_.task_count(); ++t) {
    catch_up(static_cast<TaskId>(t), k - 1);
    lazy_tasks_[static_cast<std::size_t>(t)].adds = false;
  }
}

std::int64_t Controller::last_at_or_before_now() const {
  const des::Time now = sim_.now();
  return now < origin_ ? -1 : (now - origin_) / period_;
}

double Controller::m_after(SetId s, std::int64_t k) const {
  if (!lazy_ || s == kIdle) return m_[s];
  const TaskId t = table_.task_of(s);
  const Lazy& lz = lazy_tasks_[t];
  if (table_.entry(t) != s || !lz.adds) return m_[s];
  double m = m_[s];
  for (std::int64_t j = lz.sync; j < k; ++j) m = add_step(m, lz.rate, dt_s_);
  return m;
}

double Controller::motivation(SetId s) const {
  return m_after(s, last_at_or_before_now());
}

Board Controller::board() const {
  if (!lazy_ || !p_.post_levels || !running_) return board_;
  return board_after(last_at_or_before_now());
}

// The per-update path posts at every update: the levels of the later of update k and
// the last post.
Board Controller::board_after(std::int64_t k) const {
  Board b = board_;
  des::Time at = posted_at_;
  if (k >= 0) at = std::max(at, at_index(k));
  double imp = 0;
  if (active_ == kIdle) {
    for (int ti = 1; ti <= table_.task_count(); ++ti) {
      const SetId e = table_.entry(static_cast<TaskId>(ti));
      imp = std::max(imp, m_after(e, k) / p_.set(e).theta);
    }
  }
  b.impatience = level_of(imp);
  b.acquiescence =
      active_ == kIdle ? 0 : level_of((at - activated_at_).to_seconds() / p_.set(active_).psi_s);
  return b;
}

void Controller::tick() {
  if (lazy_) {
    wake();
  } else {
    update();
  }
}

void Controller::schedule_wake(std::int64_t k) {
  if (!lazy_ || !running_ || k == kNever) return;
  // A due index left from before a change of state means the first update not yet run.
  k = std::max(k, first_unrun());
  if (k >= wake_k_) return;
  const des::Time at = at_index(k);
  if (at == des::Time::max()) return;
  sim_.cancel(timer_);
  wake_k_ = k;
  timer_ = sim_.schedule_at(at, des::priority::last, [this] { tick(); });
}

void Controller::touch() {
  if (!lazy_ || !running_) return;
  const std::int64_t k = first_unrun();
  for (std::size_t t = 1; t < lazy_tasks_.size(); ++t)
    lazy_tasks_[t].due = std::min(lazy_tasks_[t].due, k);
  active_due_ = std::min(active_due_, k);
  schedule_wake(k);
}

void Controller::inputs_changed() {
  touch();
}

void Controller::claims_may_change(TaskId task, des::Time at) {
  if (!lazy_ || !running_) return;
  if (active_ != kIdle ? table_.task_of(active_) != task : !lazy_tasks_[task].applicable) return;
  const std::int64_t k = std::max(first_unrun(), index_at_or_after(at));
  if (active_ != kIdle) {
    active_due_ = std::min(active_due_, k);
  } else {
    lazy_tasks_[task].due = std::min(lazy_tasks_[task].due, k);
  }
  schedule_wake(k);
}

void Controller::wake() {
  const std::int64_t k = wake_k_;
  wake_k_ = kNever;
  done_ = k;
  const des::Time now = sim_.now();
  if (active_ != kIdle) {
    active_due_ = kNever;
    update_active(now);
  } else {
    candidates_.clear();
    for (int ti = 1; ti <= table_.task_count(); ++ti) {
      const auto t = static_cast<TaskId>(ti);
      Lazy& lz = lazy_tasks_[t];
      if (lz.due > k) continue;  // nothing changed: its addition at k is left for later
      catch_up(t, k - 1);
      lz.due = kNever;
      const bool reached = step_task(t, now);
      lz.sync = k;
      if (reached) candidates_.push_back(table_.entry(t));
      if (lz.applicable) plan_task(t, k);
    }
    const SetId s = choose_activation(m_, p_, candidates_);
    if (s != kIdle) activate(s, ActivationCause::impatience);
  }
  if (!running_) return;
  // Whatever ran above may have changed state (and scheduled the next update already).
  if (active_ != kIdle) {
    if (active_due_ > k) plan_active(k);
    schedule_wake(active_due_);
  } else {
    std::int64_t next = kNever;
    for (std::size_t t = 1; t < lazy_tasks_.size(); ++t) next = std::min(next, lazy_tasks_[t].due);
    schedule_wake(next);
  }
}

// When task t, just read at update k (claims_ holds what was read), must be read again:
// its claims may change, a claim's phi runs out, or m reaches theta.
void Controller::plan_task(TaskId t, std::int64_t k) {
  Lazy& lz = lazy_tasks_[t];
  const des::Time now = sim_.now();
  std::int64_t due = index_at_or_after(comms_.next_claims_change(t, now, tau_));
  const SetId e = table_.entry(t);
  const SetParams& sp = p_.set(e);
  const des::Time phi = des::Time::from_seconds(sp.phi_s);
  const bool from_task = p_.readings.phi_from == PhiFrom::task;
  for (const auto& c : claims_) {
    const des::Time since = from_task ? c.task_first_heard : c.first_heard;
    if (since > now - phi) due = std::min(due, index_at_or_after(since + phi));
  }
  // The update at which m reaches theta, stepped exactly from at most a few steps before
  // the estimate (each addition rounds by at most half an ulp of theta, so j additions
  // are within j * ulp(theta) of exact: `margin` steps cover that twice over).
  const double step = lz.rate * dt_s_;
  const double m = m_[e];
  if (lz.adds && step > 0 && std::isfinite(step) && m < sp.theta) {
    const double u = std::nextafter(sp.theta, INFINITY) - sp.theta;
    const double steps = std::ceil((sp.theta - m) / step);
    const double margin = steps * u / step + 4;
    constexpr double kExact = 64;
    if (steps - margin > kExact) {
      const double ahead = std::min(steps - margin, 1e15);
      due = std::min(due, k + static_cast<std::int64_t>(ahead));
    } else {
      // A step below the rounding of m (it may never reach theta) is stepped kMaxStep
      // updates at a time: then the task is read again and stepped on.
      constexpr double kMaxStep = 4096;
      double x = m;
      std::int64_t j = 1;
      const auto limit = static_cast<std::int64_t>(std::min(steps + margin + 2, kMaxStep));
      for (; j <= limit; ++j) {
        x = add_step(x, lz.rate, dt_s_);
        if (x >= sp.theta) break;
      }
      due = std::min(due, k + std::min(j, limit));
    }
  }
  if (lz.reset) due = k + 1;
  lz.due = std::max(std::min(lz.due, due), k + 1);
}

// When the active set, just updated at k, must be updated again: its task's claims may
// change, or lambda or psi runs out (sensory feedback: inputs_changed).
void Controller::plan_active(std::int64_t k) {
  const des::Time now = sim_.now();
  const TaskId t = table_.task_of(active_);
  std::int64_t due = index_at_or_after(comms_.next_claims_change(t, now, tau_));
  const SetParams& sp = p_.set(active_);
  // acquiescence(): in_set > lambda (resp. psi), in_set = now - activated.
  const auto after = [&](double s) {
    return index_at_or_after(activated_at_ + des::Time::from_seconds(s) + des::Time::ns(1));
  };
  due = std::min(due, after(sp.lambda_s));
  if (p_.acquiesce != AcquiesceRule::lambda_only) {
    const std::int64_t psi = after(sp.psi_s);
    if (psi > k) due = std::min(due, psi);
  }
  active_due_ = std::max(std::min(active_due_, due), k + 1);
}

}  // namespace gremlins::behavior
