#include "behavior/controller.hpp"

#include <algorithm>
#include <stdexcept>

namespace gremlins::behavior {

const char* cause_name(ActivationCause c) {
  switch (c) {
    case ActivationCause::impatience:
      return "impatience";
    case ActivationCause::ordered:
      return "ordered";
    case ActivationCause::forced:
      return "forced";
  }
  return "?";
}

const char* cause_name(EndCause c) {
  switch (c) {
    case EndCause::completed:
      return "completed";
    case EndCause::acquiesced_psi:
      return "acquiesced_psi";
    case EndCause::acquiesced_lambda:
      return "acquiesced_lambda";
    case EndCause::failed:
      return "failed";
    case EndCause::inapplicable:
      return "inapplicable";
    case EndCause::stopped:
      return "stopped";
  }
  return "?";
}

Controller::Controller(des::Simulator& sim, RobotId id, const TaskTable& table,
                       AllianceParams params, Comms& comms, Sensors& sensors,
                       AllianceObserver* observer)
    : sim_(sim),
      id_(id),
      table_(table),
      p_(std::move(params)),
      comms_(comms),
      sensors_(sensors),
      obs_(observer) {
  if (p_.sets.size() != static_cast<std::size_t>(table.set_count()))
    throw std::invalid_argument("ALLIANCE parameters for " + std::to_string(p_.sets.size()) +
                                " sets, table has " + std::to_string(table.set_count()));
  const auto n = static_cast<std::size_t>(table.set_count()) + 1;
  actions_.assign(n, nullptr);
  m_.assign(n, 0.0);
  traced_.assign(n, Traced{});
  tasks_.resize(static_cast<std::size_t>(table.task_count()) + 1);
  lazy_tasks_.resize(tasks_.size());
  period_ = des::Time::from_seconds(p_.update_period_s);
  tau_ = des::Time::from_seconds(p_.tau_s);
  dt_s_ = period_.to_seconds();
  if (period_ <= des::Time::zero()) throw std::invalid_argument("update period must be > 0");
}

void Controller::set_action(SetId s, BehaviorSet* action) {
  actions_.at(s) = action;
}

void Controller::start(des::Time phase) {
  running_ = true;
  for (int t = 1; t <= table_.task_count(); ++t) {
    const SetId e = table_.entry(static_cast<TaskId>(t));
    if (active_ == kIdle) note(e, 0, RateReason::fast, true);
  }
  post();
  origin_ = sim_.now() + phase;
  lazy_ = p_.event_driven && comms_.notifies() && sensors_.notifies();
  if (lazy_) {
    done_ = -1;
    for (auto& l : lazy_tasks_) l = Lazy{};
    lazy_tasks_[0].due = kNever;
    for (std::size_t t = 1; t < lazy_tasks_.size(); ++t) lazy_tasks_[t].due = 0;
    active_due_ = 0;
    comms_.listen(this);
    wake_k_ = 0;
  }
  timer_ = sim_.schedule(phase, des::priority::last, [this] { tick(); });
  if (lazy_) enter_registry();
}

void Controller::stop() {
  if (!running_) return;
  freeze();
  if (active_ != kIdle) end_active(EndCause::stopped);
  running_ = false;
  sim_.cancel(timer_);
  wake_k_ = kNever;
  if (lazy_) comms_.listen(nullptr);
  leave_registry();
}

void Controller::update() {
  timer_ = sim_.schedule(period_, des::priority::last, [this] { tick(); });
  const des::Time now = sim_.now();
  if (active_ != kIdle) {
    update_active(now);
  } else {
    update_idle(now);
  }
  if (p_.post_levels) post();
}

void Controller::read_claims(TaskId t, des::Time now) {
  claims_.clear();
  comms_.claims(t, now, now - tau_, claims_);
  const std::uint16_t inst = tasks_[t].instance;
  const bool latest = p_.readings.claims == ClaimRule::latest_board;
  std::erase_if(claims_, [inst, latest](const PeerClaim& c) {
    return c.instance != inst || (latest && !c.current);
  });
  // Only PhiFrom::task reads it: no map work per claim and update otherwise.
  if (p_.readings.phi_from != PhiFrom::task) return;
  auto& first = tasks_[t].first_heard;
  for (auto& c : claims_)
    c.task_first_heard = first.try_emplace(c.peer, c.first_heard).first->second;
}

std::uint64_t Controller::reset_key(const PeerClaim& c) const {
  const std::uint64_t set = p_.readings.reset == ResetRule::per_set ? c.set : 0;
  return (std::uint64_t{c.peer} << 32) | (set << 16) | c.instance;
}

void Controller::update_idle(des::Time now) {
  candidates_.clear();
  for (int ti = 1; ti <= table_.task_count(); ++ti) {
    const auto t = static_cast<TaskId>(ti);
    if (step_task(t, now)) candidates_.push_back(table_.entry(t));
  }
  const SetId s = choose_activation(m_, p_, candidates_);
  if (s != kIdle) activate(s, ActivationCause::impatience);
}

bool Controller::step_task(TaskId t, des::Time now) {
  const SetId e = table_.entry(t);
  Lazy& lz = lazy_tasks_[t];
  lz.adds = false;
  lz.reset = false;
  lz.applicable = sensors_.applicable(t, e);
  if (!lz.applicable) {
    m_[e] = 0;
    note(e, 0, RateReason::inapplicable);
    return false;
  }
  read_claims(t, now);
  bool reset = false;
  auto& heard = tasks_[t].heard;
  for (const auto& c : claims_) {
    if (heard.insert(c.peer, reset_key(c))) {
      reset = true;
      if (obs_) obs_->claim_heard(id_, c.peer, c.set, now);
    }
  }
  const Impatience imp = impatience(p_, table_, e, claims_, now);
  lz.adds = true;
  lz.rate = imp.rate;
  if (reset) {
    m_[e] = 0;
    lz.reset = true;
    note(e, imp.rate, RateReason::reset, true);
    return false;
  }
  m_[e] = add_step(m_[e], imp.rate, dt_s_);
  note(e, imp.rate, imp.reason);
  return m_[e] >= p_.set(e).theta;
}

void Controller::update_active(des::Time now) {
  const TaskId t = table_.task_of(active_);
  if (!sensors_.applicable(t, table_.entry(t)) && table_.position(active_) == 0) {
    end_active(EndCause::inapplicable);
    return;
  }
  // Unchanged claims (but their receive times) count no new peer, and give the same
  // acquiescence in the same regime; the regime itself only moves forward in time.
  const bool reuse = p_.reuse_claims && !lazy_;
  const AcquiesceRegime regime =
      reuse ? acquiescence_regime(p_.set(active_), p_.acquiesce, activated_at_, now)
            : AcquiesceRegime::lambda;
  if (reuse && regime == last_read_.regime && last_read_.task == t && last_read_.version != 0 &&
      comms_.claims_version(t, now, now - tau_) == last_read_.version)
    return;
  last_read_.version = 0;
  read_claims(t, now);
  auto& heard = tasks_[t].heard;
  for (const auto& c : claims_)
    if (heard.insert(c.peer, reset_key(c)) && obs_) obs_->claim_heard(id_, c.peer, c.set, now);
  const GiveUp g = acquiescence(p_.set(active_), p_.acquiesce, id_, activated_at_, task_entered_,
                                tau_, claims_, now);
  if (g == GiveUp::lambda) end_active(EndCause::acquiesced_lambda);
  if (g == GiveUp::psi) end_active(EndCause::acquiesced_psi);
  if (reuse && g == GiveUp::no && regime != AcquiesceRegime::lambda)
    last_read_ = {t, comms_.claims_version(t, now, now - tau_), regime};
}

void Controller::activate(SetId s, ActivationCause cause) {
  const des::Time now = sim_.now();
  const bool same_task = active_ != kIdle && table_.task_of(active_) == table_.task_of(s);
  if (!same_task) {
    task_entered_ = now;
    completed_ = 0;
  }
  active_ = s;
  activated_at_ = now;
  last_read_.version = 0;
  if (cause == ActivationCause::forced) m_[s] = p_.set(s).theta;
  lazy_tasks_[table_.task_of(s)].adds = false;
  note(s, 0, RateReason::active, true);
  for (int ti = 1; ti <= table_.task_count(); ++ti) {
    const SetId e = table_.entry(static_cast<TaskId>(ti));
    if (e == s) continue;
    m_[e] = 0;
    lazy_tasks_[static_cast<std::size_t>(ti)].adds = false;
    note(e, 0, RateReason::suppressed);
  }
  touch();
  post();
  if (obs_) obs_->activated(id_, s, now, cause);
  if (BehaviorSet* a = actions_[s]) a->activate(*this);
}

void Controller::end_active(EndCause cause) {
  const SetId s = active_;
  const des::Time now = sim_.now();
  if (BehaviorSet* a = actions_[s]) a->deactivate();
  active_ = kIdle;
  last_read_.version = 0;
  completed_ = 0;
  m_[s] = 0;
  lazy_tasks_[table_.task_of(s)].adds = false;
  touch();
  note(s, 0,
       cause == EndCause::acquiesced_psi || cause == EndCause::acquiesced_lambda
           ? RateReason::acquiesced
           : RateReason::inapplicable,
       true);
  if (running_) post();
  if (obs_) obs_->deactivated(id_, s, now, cause);
}

void Controller::activate_now(SetId s) {
  if (active_ != kIdle) end_active(EndCause::inapplicable);
  activate(s, ActivationCause::forced);
}

void Controller::complete(SetId s) {
  if (s != active_ || !running_) return;
  const des::Time now = sim_.now();
  completed_ = static_cast<std::uint8_t>(completed_ | (1u << table_.position(s)));
  if (BehaviorSet* a = actions_[s]) a->deactivate();
  m_[s] = 0;
  if (obs_) obs_->deactivated(id_, s, now, EndCause::completed);
  const SetId next = table_.next_in_class(s);
  if (next != kIdle) {
    m_[next] = p_.set(next).theta;
    note(next, 0, RateReason::ordered, true);
    activate(next, ActivationCause::ordered);
    note(s, 0, RateReason::inapplicable, true);
    return;
  }
  active_ = kIdle;
  last_read_.version = 0;
  completed_ = 0;
  touch();
  note(s, 0, RateReason::inapplicable, true);
  post();
}

void Controller::fail(SetId s) {
  if (s != active_ || !running_) return;
  end_active(EndCause::failed);
}

void Controller::set_instance(TaskId task, std::uint16_t instance) {
  auto& ts = tasks_.at(task);
  if (ts.instance == instance) return;
  ts.instance = instance;
  ts.heard.clear();
  ts.first_heard.clear();
  last_read_.version = 0;
  touch();
  if (active_ != kIdle && table_.task_of(active_) == task) end_active(EndCause::inapplicable);
}

void Controller::note(SetId s, double rate, RateReason reason, bool always) {
  if (!obs_) return;
  Traced& tr = traced_[s];
  if (!always && tr.valid && tr.rate == rate && tr.reason == reason) return;
  tr = {rate, reason, true};
  obs_->motivation(id_, s, sim_.now(), m_[s], rate, p_.set(s).theta, reason);
}

void Controller::post() {
  Board b;
  b.active_set = active_;
  b.completed = completed_;
  b.instance = active_ == kIdle ? std::uint16_t{0} : tasks_[table_.task_of(active_)].instance;
  if (p_.post_levels) {
    const des::Time now = sim_.now();
    double imp = 0;
    if (active_ == kIdle) {
      for (int ti = 1; ti <= table_.task_count(); ++ti) {
        const SetId e = table_.entry(static_cast<TaskId>(ti));
        imp = std::max(imp, m_[e] / p_.set(e).theta);
      }
    }
    b.impatience = level_of(imp);
    b.acquiescence =
        active_ == kIdle ? 0 : level_of((now - activated_at_).to_seconds() / p_.set(active_).psi_s);
  }
  board_ = b;
  posted_at_ = sim_.now();
  comms_.post(b);
}

}  // namespace gremlins::behavior
