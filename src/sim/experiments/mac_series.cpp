#include "sim/experiments/mac_series.hpp"

#include "sim/trace.hpp"

namespace gremlins::sim {

Json series_json(const std::vector<mac::Series>& series) {
  Json out = Json::object();
  for (const auto& s : series) {
    if (s.t.empty()) continue;
    Json t = Json::array(), v = Json::array();
    for (std::size_t i = 0; i < s.t.size(); ++i) {
      t.push_back(s.t[i].to_seconds());
      if (!s.v[i]) {
        v.push_back(nullptr);
      } else if (s.integral) {
        v.push_back(static_cast<std::int64_t>(*s.v[i]));
      } else {
        v.push_back(*s.v[i]);
      }
    }
    out[s.name] = {{"unit", s.unit}, {"t_s", std::move(t)}, {"values", std::move(v)}};
  }
  return out;
}

// The trace's MAC records. A warm-started leader (no became_leader) gains its role at its
// first frame.
class MacRecording::Trace final : public mac::MacObserver {
 public:
  Trace(TraceWriter& w, const mac::Team& team, const mac::TeamRecorder& rec)
      : w_(w), team_(team), rec_(rec), leading_(static_cast<std::size_t>(team.size()), false) {}

  void powered(mac::RobotId r, bool on, des::Time t) override {
    Json j = ev(t, "power");
    j["robot"] = r;
    j["on"] = on;
    write(j);
  }
  void became_leader(mac::RobotId r, des::Time t) override { role(r, true, t); }
  void stopped_leading(mac::RobotId r, des::Time t) override { role(r, false, t); }
  void member_added(mac::RobotId l, mac::RobotId r, des::Time t) override {
    Json j = ev(t, "mac_join");
    j["leader"] = l;
    j["robot"] = r;
    write(j);
  }
  void member_removed(mac::RobotId l, mac::RobotId r, des::Time t) override {
    remove(l, r, "missed_polls", t);
  }
  void member_left(mac::RobotId l, mac::RobotId r, des::Time t) override {
    remove(l, r, "left", t);
  }
  void frame_started(mac::RobotId l, des::Time t, std::size_t) override {
    if (l < leading_.size() && !leading_[l]) role(l, true, t);
    Json j = ev(t, "mac_frame");
    j["leader"] = l;
    Json s = Json::array();
    if (l < leading_.size())
      for (const auto m : team_.mac(static_cast<int>(l)).members()) s.push_back(m);
    j["slots"] = std::move(s);
    const auto mean = rec_.mean_frame_period_s();
    j["period_s"] = mean ? Json(*mean) : Json(nullptr);
    const bool closed = rec_.frame_period_count() > periods_seen_;
    periods_seen_ = rec_.frame_period_count();
    j["last_period_s"] = closed ? Json(*rec_.latest_frame_period_s()) : Json(nullptr);
    write(j);
  }

 private:
  static Json ev(des::Time t, const char* name) {
    Json j;
    j["t"] = t.to_seconds();
    j["ev"] = name;
    return j;
  }
  void write(const Json& j) { w_.line(j.dump()); }
  void role(mac::RobotId r, bool on, des::Time t) {
    if (r < leading_.size()) {
      if (leading_[r] == on) return;
      leading_[r] = on;
    }
    Json j = ev(t, "role");
    j["robot"] = r;
    j["role"] = "mac_leader";
    j["on"] = on;
    write(j);
  }
  void remove(mac::RobotId l, mac::RobotId r, const char* cause, des::Time t) {
    Json j = ev(t, "mac_remove");
    j["leader"] = l;
    j["robot"] = r;
    j["cause"] = cause;
    write(j);
  }

  TraceWriter& w_;
  const mac::Team& team_;
  const mac::TeamRecorder& rec_;
  std::vector<bool> leading_;
  std::size_t periods_seen_ = 0;
};

MacRecording::MacRecording(const std::string& kind, mac::TeamRecorder& rec, const mac::Team& team,
                           const RunContext& ctx, std::size_t max_points)
    : rec_(rec), series_(rec, max_points) {
  rec.forward.push_back(&series_);
  if (ctx.trace) {
    ctx.trace->header(kind, {{"robots", team.size()}});
    trace_ = std::make_unique<Trace>(*ctx.trace, team, rec);
    rec.forward.push_back(trace_.get());
  }
}

MacRecording::~MacRecording() {
  rec_.forward.clear();
}

Json MacRecording::finish(des::Time end) const {
  return series_json(series_.finish(end));
}

}  // namespace gremlins::sim
