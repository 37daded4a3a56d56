#include "behavior/ideal_medium.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "des/random_streams.hpp"

namespace gremlins::behavior {

IdealMedium::IdealMedium(des::Simulator& sim, const TaskTable& table, IdealMediumParams p,
                         std::uint64_t loss_key, double retention_s)
    : sim_(sim),
      table_(table),
      p_(p),
      latency_(des::Time::from_seconds(p.latency_s)),
      retention_(des::Time::from_seconds(retention_s)),
      key_(loss_key),
      claimers_(static_cast<std::size_t>(table.task_count()) + 1) {
  if (!(p.loss >= 0 && p.loss < 1)) throw std::invalid_argument("loss must be in [0, 1)");
  if (latency_ < des::Time::zero()) throw std::invalid_argument("latency must be >= 0");
  // loss < 1, so loss x 2^64 < 2^64 converts exactly enough and without overflow.
  loss_threshold_ = p.loss <= 0 ? 0 : static_cast<std::uint64_t>(std::ldexp(p.loss, 64));
}

Comms& IdealMedium::attach(RobotId id, double rho_s, des::Time phase) {
  if (id != robots_.size()) throw std::invalid_argument("robots must be attached in id order");
  const des::Time rho = des::Time::from_seconds(rho_s);
  if (rho <= des::Time::zero()) throw std::invalid_argument("rho must be > 0");
  auto r = std::make_unique<Robot>(*this, id);
  r->first = sim_.now() + phase;
  r->rho = rho;
  r->listed.assign(claimers_.size(), false);
  robots_.push_back(std::move(r));
  return robots_.back()->endpoint;
}

double IdealMedium::Endpoint::broadcast_period_s() const {
  return m_.robots_[id_]->rho.to_seconds();
}

void IdealMedium::kill(RobotId id) {
  Robot& r = *robots_.at(id);
  if (r.dead != des::Time::max()) return;
  r.dead = sim_.now();
  if (!r.history.empty())
    notify(id, table_.task_of(r.history.back().board.active_set), next_arrival(r));
}

void IdealMedium::post(RobotId id, const Board& b) {
  Robot& r = *robots_.at(id);
  const des::Time now = sim_.now();
  if (now >= r.dead) return;
  if (!r.history.empty() && !model_fields_differ(r.history.back().board, b)) {
    r.history.back().board.impatience = b.impatience;
    r.history.back().board.acquiescence = b.acquiescence;
    return;
  }
  const TaskId was =
      r.history.empty() ? TaskId{0} : table_.task_of(r.history.back().board.active_set);
  if (!r.history.empty() && r.history.back().at == now) {
    r.history.back().board = b;  // several changes at one instant: the last one is sent
  } else {
    r.history.push_back({now, b});
  }
  ++posts_;
  const TaskId t = table_.task_of(b.active_set);
  if (t != 0 && !r.listed[t]) {
    auto& list = claimers_[t];
    list.insert(std::upper_bound(list.begin(), list.end(), id), id);
    r.listed[t] = true;
  }
  const des::Time at = next_arrival(r);
  notify(id, was, at);
  if (t != was) notify(id, t, at);
}

bool IdealMedium::send_request(RobotId from, RobotId to, std::uint8_t what, std::uint8_t arg) {
  const des::Time now = sim_.now();
  if (now >= robots_.at(from)->dead || to >= robots_.size() || to == from) return false;
  // Request k is numbered -1 - k in the loss hash: broadcasts are numbered from 0.
  const auto k = static_cast<std::int64_t>(requests_sent_++);
  if (lost(from, to, -1 - k)) return true;
  Request q;
  q.from = from;
  q.to = to;
  q.what = what;
  q.arg = arg;
  q.received = now + latency_;
  sim_.schedule(latency_, [this, q] {
    const Robot& r = *robots_[q.to];
    if (sim_.now() >= r.dead) return;
    ++requests_delivered_;
    if (r.endpoint.handler()) r.endpoint.handler()(q);
  });
  return true;
}

bool IdealMedium::lost(RobotId sender, RobotId receiver, std::int64_t n) const {
  if (loss_threshold_ == 0) return false;
  using des::detail::splitmix64;
  const std::uint64_t h = splitmix64(key_ ^ splitmix64((std::uint64_t{sender} << 32 | receiver) ^
                                                       splitmix64(static_cast<std::uint64_t>(n))));
  return h < loss_threshold_;
}

std::ptrdiff_t IdealMedium::entry_at(const Robot& r, des::Time s) {
  // Readers ask about recent broadcasts: search from the back.
  for (auto i = static_cast<std::ptrdiff_t>(r.history.size()) - 1; i >= 0; --i)
    if (r.history[static_cast<std::size_t>(i)].at <= s) return i;
  return -1;
}

void IdealMedium::view(Robot& r, std::int64_t n) {
  if (n == r.view_n && r.history.size() == r.view_history) return;
  r.view_n = n;
  r.view_history = r.history.size();
  r.view_entry = entry_at(r, r.first + r.rho * n);
  r.view_n0 = 0;
  if (r.view_entry < 0) return;
  const des::Time at = r.history[static_cast<std::size_t>(r.view_entry)].at;
  r.view_n0 = at <= r.first ? 0 : (at - r.first + r.rho - des::Time::ns(1)) / r.rho;
}

bool IdealMedium::claim_of(RobotId k, RobotId reader, TaskId task, des::Time now, des::Time since,
                           PeerClaim& c) {
  Robot& r = *robots_[k];
  const bool left = table_.task_of(r.history.back().board.active_set) != task;
  const des::Time gone = left ? r.history.back().at : r.dead;
  if (gone != des::Time::max() && gone + latency_ + retention_ < now) return false;
  // The latest broadcast that has arrived by now and was sent while alive.
  const des::Time heard_by = now - latency_;
  if (heard_by < r.first) return false;
  std::int64_t n = (heard_by - r.first) / r.rho;
  if (r.dead != des::Time::max()) {
    if (r.dead <= r.first) return false;
    n = std::min<std::int64_t>(n, (r.dead - r.first - des::Time::ns(1)) / r.rho);
  }
  // Walk back over lost broadcasts, as long as they could still be within tau.
  while (n >= 0 && lost(k, reader, n)) {
    if (r.first + r.rho * n + latency_ <= since) break;
    --n;
  }
  if (n < 0 || lost(k, reader, n)) return false;
  if (r.first + r.rho * n + latency_ <= since) return false;
  view(r, n);
  if (r.view_entry < 0) return false;
  bool current = true;
  if (table_.task_of(r.history[static_cast<std::size_t>(r.view_entry)].board.active_set) != task) {
    // The latest board shows another task: the last board about this task that the
    // reader heard within the window, if any, is a claim that is no longer current.
    current = false;
    bool found = false;
    while (--n >= 0 && r.first + r.rho * n + latency_ > since) {
      if (lost(k, reader, n)) continue;
      view(r, n);
      if (r.view_entry < 0) break;
      if (table_.task_of(r.history[static_cast<std::size_t>(r.view_entry)].board.active_set) ==
          task) {
        found = true;
        break;
      }
    }
    if (!found) return false;
  }
  const des::Time sent = r.first + r.rho * n;
  const Entry& en = r.history[static_cast<std::size_t>(r.view_entry)];
  // First broadcast of this activation that the reader did not lose.
  std::int64_t n0 = r.view_n0;
  while (n0 < n && lost(k, reader, n0)) ++n0;
  c = PeerClaim{};
  c.peer = k;
  c.set = en.board.active_set;
  c.completed = en.board.completed;
  c.instance = en.board.instance;
  c.received = sent + latency_;
  c.first_heard = r.first + r.rho * n0 + latency_;
  c.current = current;
  return true;
}

void IdealMedium::claims(RobotId reader, TaskId task, des::Time now, des::Time since,
                         std::vector<PeerClaim>& out) {
  auto& list = claimers_.at(task);
  std::size_t keep = 0;
  for (std::size_t li = 0; li < list.size(); ++li) {
    const RobotId k = list[li];
    Robot& r = *robots_[k];
    // Forget a peer whose boards have not shown the task for longer than the retention.
    const bool left = table_.task_of(r.history.back().board.active_set) != task;
    const des::Time gone = left ? r.history.back().at : r.dead;
    if (gone != des::Time::max() && gone + latency_ + retention_ < now) {
      r.listed[task] = false;
      continue;
    }
    list[keep++] = k;
    if (k == reader) continue;
    PeerClaim c;
    if (claim_of(k, reader, task, now, since, c)) out.push_back(c);
  }
  list.resize(keep);
}

namespace {
bool same_claim(const PeerClaim& a, const PeerClaim& b) {
  return a.set == b.set && a.completed == b.completed && a.instance == b.instance &&
         a.first_heard == b.first_heard && a.current == b.current;
}
}  // namespace

des::Time IdealMedium::next_claims_change(RobotId reader, TaskId task, des::Time now,
                                          des::Time tau) {
  des::Time best = des::Time::max();
  for (const RobotId k : claimers_.at(task))
    if (k != reader) best = std::min(best, next_peer_change(k, reader, task, now, tau));
  return best;
}

des::Time IdealMedium::next_peer_change(RobotId k, RobotId reader, TaskId task, des::Time now,
                                        des::Time tau) {
  const Robot& r = *robots_[k];
  const Entry& last = r.history.back();
  const bool left = table_.task_of(last.board.active_set) != task;
  const des::Time gone = left ? last.at : r.dead;
  // From this instant on the index forgets the peer: no claim, whatever the window.
  const des::Time forget =
      gone == des::Time::max() ? gone : gone + latency_ + retention_ + des::Time::ns(1);
  PeerClaim cur;
  if (p_.loss <= 0 && r.dead == des::Time::max() && now - latency_ >= r.first) {
    // Without loss, once the broadcast heard last carries the last board, every later
    // one does too and arrives: a claim on the task stays (broadcasts at most tau apart),
    // and a claim left from before another task ends tau after it was received.
    const des::Time heard = r.first + r.rho * ((now - latency_ - r.first) / r.rho);
    if (last.at <= heard) {
      if (!left && r.rho <= tau) return des::Time::max();
      if (left) {
        if (!claim_of(k, reader, task, now, now - tau, cur)) return des::Time::max();
        return std::min(cur.received + tau, forget);
      }
    }
  }
  bool has = claim_of(k, reader, task, now, now - tau, cur);
  des::Time t = now;
  // The next broadcast whose arrival is after t.
  std::int64_t n = t - latency_ < r.first ? 0 : (t - latency_ - r.first) / r.rho + 1;
  for (int step = 0;; ++step) {
    des::Time next = forget > t ? forget : des::Time::max();
    const des::Time sn = r.first + r.rho * n;
    const bool sends = sn < r.dead;
    if (sends) next = std::min(next, sn + latency_);
    if (has && cur.received + tau > t) next = std::min(next, cur.received + tau);
    if (next == des::Time::max()) return next;
    PeerClaim c;
    const bool h = claim_of(k, reader, task, next, next - tau, c);
    if (h != has || (h && !same_claim(c, cur))) return next;
    if (step >= kScanBroadcasts) return next;
    // Every later broadcast carries the last board and arrives: nothing more changes.
    const bool final_board = sends && sn >= last.at && next == sn + latency_;
    // (A claim on the task stays while broadcasts come at most tau apart; a peer in
    // another task is heard in it no more once its last claim is out of the window.)
    if (final_board && p_.loss <= 0 && r.dead == des::Time::max() &&
        ((h && !left && r.rho <= tau) || (!h && left)))
      return des::Time::max();
    if (sends && next == sn + latency_) ++n;
    t = next;
    has = h;
    cur = c;
  }
}

des::Time IdealMedium::next_arrival(const Robot& r) const {
  const des::Time now = sim_.now();
  const std::int64_t n = now <= r.first ? 0 : (now - r.first + r.rho - des::Time::ns(1)) / r.rho;
  return r.first + r.rho * n + latency_;
}

void IdealMedium::notify(RobotId id, TaskId task, des::Time at) {
  if (task == 0) return;
  for (const auto& r : robots_)
    if (r->endpoint.listener() && r->endpoint.id() != id)
      r->endpoint.listener()->claims_may_change(task, at);
}

}  // namespace gremlins::behavior
