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
  robots_.at(id)->dead = sim_.now();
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
    // The latest broadcast that has arrived by now and was sent while alive.
    const des::Time heard_by = now - latency_;
    if (heard_by < r.first) continue;
    std::int64_t n = (heard_by - r.first) / r.rho;
    if (r.dead != des::Time::max()) {
      if (r.dead <= r.first) continue;
      n = std::min<std::int64_t>(n, (r.dead - r.first - des::Time::ns(1)) / r.rho);
    }
    // Walk back over lost broadcasts, as long as they could still be within tau.
    while (n >= 0 && lost(k, reader, n)) {
      if (r.first + r.rho * n + latency_ <= since) break;
      --n;
    }
    if (n < 0 || lost(k, reader, n)) continue;
    if (r.first + r.rho * n + latency_ <= since) continue;
    view(r, n);
    if (r.view_entry < 0) continue;
    bool current = true;
    if (table_.task_of(r.history[static_cast<std::size_t>(r.view_entry)].board.active_set) !=
        task) {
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
      if (!found) continue;
    }
    const des::Time sent = r.first + r.rho * n;
    const Entry& en = r.history[static_cast<std::size_t>(r.view_entry)];
    // First broadcast of this activation that the reader did not lose.
    std::int64_t n0 = r.view_n0;
    while (n0 < n && lost(k, reader, n0)) ++n0;
    PeerClaim c;
    c.peer = k;
    c.set = en.board.active_set;
    c.completed = en.board.completed;
    c.instance = en.board.instance;
    c.received = sent + latency_;
    c.first_heard = r.first + r.rho * n0 + latency_;
    c.current = current;
    out.push_back(c);
  }
  list.resize(keep);
}

}  // namespace gremlins::behavior
