#include "sim/experiments/alliance_world.hpp"

#include <algorithm>
#include <random>

#include "sim/experiments/mac_team_params.hpp"

namespace gremlins::sim {

Schema<behavior::IdealMediumParams> ideal_medium_schema() {
  using P = behavior::IdealMediumParams;
  const P d;
  Schema<P> s;
  s.number("latency_s", &P::latency_s, d.latency_s, Bounds::between(0, 3600), "s",
           "from a broadcast to its reception (assumption: 10 ms, one short radio packet)");
  s.number("loss", &P::loss, d.loss, Bounds{0, 1, false, true}, "1",
           "probability that one receiver misses one broadcast (independent)");
  return s;
}

void check_medium(const AllianceMedium& m, std::size_t robots, double duration_s,
                  const ConfigSource& src) {
  if (m.medium != "mac") return;
  if (duration_s >= phy::kMaxSimulatedS) {
    const Json got = duration_s;
    src.fail("duration_s",
             "less than " + format_number(phy::kMaxSimulatedS) +
                 " s with medium \"mac\" (the PHY's picosecond clock covers 106 days)",
             &got);
  }
  const mac::Layout l = mac::layout_of(m.mac);
  if (robots > static_cast<std::size_t>(l.max_id()) + 1) {
    const Json got = robots;
    src.fail("mac.id_bytes",
             "an id width that numbers " + std::to_string(robots) + " robots (1 byte: at most " +
                 std::to_string(static_cast<int>(l.max_id()) + 1) + "; set mac.id_bytes = 2)",
             &got);
  }
  check_team(static_cast<std::int64_t>(robots), m.phy, m.mac, src, "");
}

// A robot's Comms over its MAC: boards go out through SignBoardView::post; received
// boards are indexed by task as they arrive (SignBoardView's receive hook).
class AllianceWorld::MacComms final : public behavior::Comms {
 public:
  MacComms(mac::Mac& view, const behavior::TaskTable& table, const mac::TeamRecorder& rec)
      : view_(view), table_(table), rec_(rec), by_task_(table.task_count() + 1u) {
    view_.set_receive_hook(
        [this](mac::RobotId from, const mac::BoardCopy& c) { receive(from, c); });
    view_.set_request_hook([this](mac::RobotId from, const mac::MacRequest& q, des::Time at) {
      if (!handler_) return;
      behavior::Request r;
      r.from = from;
      r.to = q.to;
      r.what = q.what;
      r.arg = q.arg;
      r.received = at;
      handler_(r);
    });
  }
  void post(const behavior::Board& b) override {
    mac::SignBoard s;
    s.active_set = b.active_set;
    const behavior::TaskId t = table_.task_of(b.active_set);
    const int cls = t ? table_.class_of_task(t) : -1;
    s.inhibited_classes = cls >= 0 && cls < 8 ? static_cast<std::uint8_t>(1u << cls) : 0;
    s.impatience = b.impatience;
    s.acquiescence = b.acquiescence;
    s.completed = b.completed;
    s.instance = b.instance;
    view_.post(s);
  }
  void claims(behavior::TaskId task, des::Time now, des::Time since,
              std::vector<behavior::PeerClaim>& out) override {
    auto& list = by_task_[task];
    std::erase_if(list, [since](const behavior::PeerClaim& c) { return c.received <= since; });
    for (const auto& c : list)
      if (c.received <= now) out.push_back(c);
  }
  double broadcast_period_s() const override { return rec_mean_period(); }
  // Requests ride in the data slots (mac.request_fields, at least 1 where requests are
  // used): their latency is the frame's.
  bool send_request(behavior::RobotId to, std::uint8_t what, std::uint8_t arg) override {
    mac::MacRequest q;
    q.to = to;
    q.what = what;
    q.arg = arg;
    return view_.request(q);
  }
  void on_request(RequestHandler h) override { handler_ = std::move(h); }
  std::size_t requests_pending() const override { return view_.requests_pending(); }

 private:
  double rec_mean_period() const {
    const auto& f = rec_.frames;
    if (f.size() < 2) return 0;
    return (f.back().t - f.front().t).to_seconds() / static_cast<double>(f.size() - 1);
  }
  void receive(mac::RobotId from, const mac::BoardCopy& copy) {
    const auto& b = copy.board;
    const behavior::TaskId t =
        b.active_set <= table_.set_count() ? table_.task_of(b.active_set) : behavior::TaskId{0};
    for (std::size_t k = 1; k < by_task_.size(); ++k) {
      if (k == t) continue;
      std::erase_if(by_task_[k], [from](const behavior::PeerClaim& c) { return c.peer == from; });
    }
    if (t == 0) return;
    auto& list = by_task_[t];
    auto it =
        std::lower_bound(list.begin(), list.end(), from,
                         [](const behavior::PeerClaim& c, mac::RobotId id) { return c.peer < id; });
    if (it == list.end() || it->peer != from) {
      behavior::PeerClaim c;
      c.peer = from;
      it = list.insert(it, c);
      it->set = behavior::kIdle;
    }
    if (it->set != b.active_set || it->instance != b.instance) it->first_heard = copy.received;
    it->set = b.active_set;
    it->instance = b.instance;
    it->completed = b.completed;
    it->received = copy.received;
  }

  mac::Mac& view_;
  RequestHandler handler_;
  const behavior::TaskTable& table_;
  const mac::TeamRecorder& rec_;
  std::vector<std::vector<behavior::PeerClaim>> by_task_;
};

AllianceWorld::AllianceWorld(const AllianceMedium& m, const behavior::TaskTable& table, int robots,
                             double rho_s, double retention_s, const des::RandomStreams& streams,
                             bool warm_start)
    : kind_(m.medium), rho_s_(rho_s) {
  if (m.medium == "mac") {
    mac::MacParams mp = m.mac;
    mp.board_progress = true;
    rec_ = std::make_unique<mac::TeamRecorder>();
    team_ = std::make_unique<mac::Team>(m.phy, mp, robots, m.snr_db, streams, rec_.get(), m.layout);
    for (int r = 0; r < robots; ++r) {
      mac_comms_.push_back(std::make_unique<MacComms>(team_->mac(r), table, *rec_));
      endpoints_.push_back(mac_comms_.back().get());
    }
    if (warm_start) team_->warm_start(0);
    return;
  }
  own_sim_ = std::make_unique<des::Simulator>();
  ideal_ = std::make_unique<behavior::IdealMedium>(
      *own_sim_, table, m.ideal, streams.key("alliance/medium/loss"), retention_s + rho_s);
  des::Engine phase = streams.stream("alliance/broadcast-phase");
  std::uniform_real_distribution<double> u(0, rho_s);
  const des::Time rho = des::Time::from_seconds(rho_s);
  for (int r = 0; r < robots; ++r) {
    const des::Time ph = des::Time::from_seconds(u(phase)) % rho;
    endpoints_.push_back(&ideal_->attach(static_cast<behavior::RobotId>(r), rho_s, ph));
  }
}

AllianceWorld::~AllianceWorld() = default;

des::Simulator& AllianceWorld::sim() {
  return team_ ? team_->sim() : *own_sim_;
}

behavior::Comms& AllianceWorld::comms(int robot) {
  return *endpoints_.at(static_cast<std::size_t>(robot));
}

void AllianceWorld::kill(int robot) {
  if (team_) {
    team_->mac(robot).power_off();
  } else {
    ideal_->kill(static_cast<behavior::RobotId>(robot));
  }
}

void AllianceWorld::power_on(int robot) {
  if (team_) team_->mac(robot).power_on();
}

double AllianceWorld::broadcast_period_s() const {
  if (!team_) return rho_s_;
  return mac_comms_.empty() ? 0 : mac_comms_.front()->broadcast_period_s();
}

void AllianceWorld::add_metrics(Json& m) const {
  m["medium"] = kind_;
  if (!team_) {
    m["board_changes"] = ideal_->posts();
    return;
  }
  m["frames"] = rec_->frames.size();
  m["boards_received"] = rec_->boards;
  const auto periods = rec_->frame_periods_s(-1);
  double mean = 0;
  for (const double p : periods) mean += p;
  m["frame_period_s"] =
      periods.empty() ? Json(nullptr) : Json(mean / static_cast<double>(periods.size()));
}

}  // namespace gremlins::sim
