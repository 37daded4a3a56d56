#include "replay/replay_pack.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "sim/config_error.hpp"
#include "sim/json.hpp"
#include "world/pose_thinning.hpp"

namespace gremlins::replay {

using sim::Json;
using sim::JsonOrigin;
using sim::parse_json_if_valid;

namespace {

struct Stream {
  std::string name;
  std::vector<Json> records;
};

// The quantum of a number column: 1 uAh for charge, 1 um/s and 1 urad/s for a pose's speeds
// (the page extrapolates them over whole stops and straight runs), 1e-3 otherwise.
double quantum(const std::string& stream, const std::string& column) {
  if (column == "charge_ah") return 1e6;
  if (stream == "pose" && (column == "v" || column == "omega")) return 1e6;
  return 1e3;
}

bool integral(double v) {
  return std::abs(v) < 9e15 && std::floor(v) == v;
}

Json encode_column(const std::string& stream, const std::vector<const Json*>& recs,
                   const std::string& col) {
  bool all_num = true, all_bool = true, all_str = true, all_int = true;
  double max_abs = 0;
  for (const Json* r : recs) {
    const auto it = r->find(col);
    if (it == r->end()) {
      all_num = all_bool = all_str = false;
      break;
    }
    if (!it->is_number()) all_num = false;
    if (!it->is_boolean()) all_bool = false;
    if (!it->is_string()) all_str = false;
    if (it->is_number()) {
      const double v = it->get<double>();
      if (!integral(v)) all_int = false;
      max_abs = std::max(max_abs, std::abs(v));
    }
  }
  // integers of the quantum must stay exact in JavaScript (2^53) and in int64
  if (all_num && max_abs * (all_int && col != "t" ? 1.0 : quantum(stream, col)) > 9e15)
    all_num = false;
  Json out = Json::object();
  if (all_num) {
    const double q = all_int && col != "t" ? 1.0 : quantum(stream, col);
    const bool delta = col == "t";
    Json v = Json::array();
    std::int64_t prev = 0;
    for (const Json* r : recs) {
      const auto k = static_cast<std::int64_t>(std::llround(r->at(col).get<double>() * q));
      v.push_back(delta ? k - prev : k);
      prev = k;
    }
    out["q"] = q;
    if (delta) out["d"] = 1;
    out["v"] = std::move(v);
  } else if (all_bool) {
    Json v = Json::array();
    for (const Json* r : recs) v.push_back(r->at(col).get<bool>() ? 1 : 0);
    out["q"] = 1;
    out["bool"] = 1;
    out["v"] = std::move(v);
  } else if (all_str) {
    std::map<std::string, int> index;
    Json s = Json::array(), i = Json::array();
    for (const Json* r : recs) {
      const auto& str = r->at(col).get_ref<const std::string&>();
      auto [it, added] = index.emplace(str, static_cast<int>(index.size()));
      if (added) s.push_back(str);
      i.push_back(it->second);
    }
    out["s"] = std::move(s);
    out["i"] = std::move(i);
  } else {
    Json a = Json::array();
    for (const Json* r : recs) {
      const auto it = r->find(col);
      a.push_back(it == r->end() ? Json(nullptr) : *it);
    }
    out["a"] = std::move(a);
  }
  return out;
}

Json encode_stream(const std::string& stream, const std::vector<const Json*>& recs) {
  std::vector<std::string> cols;
  for (const Json* r : recs)
    for (auto it = r->begin(); it != r->end(); ++it)
      if (it.key() != "ev" && std::find(cols.begin(), cols.end(), it.key()) == cols.end())
        cols.push_back(it.key());
  Json c = Json::object();
  for (const auto& col : cols) c[col] = encode_column(stream, recs, col);
  return Json{{"n", recs.size()}, {"cols", std::move(c)}};
}

double num(const Json& r, const char* key, double dflt = 0) {
  const auto it = r.find(key);
  return it != r.end() && it->is_number() ? it->get<double>() : dflt;
}

world::PoseRecord pose_record(const Json& r) {
  return {num(r, "t"), num(r, "x"), num(r, "y"), num(r, "theta"), num(r, "v"), num(r, "omega")};
}

// A pose record as the page decodes it (the columns' quanta; times to the millisecond).
world::PoseRecord decoded(const world::PoseRecord& p) {
  const auto q = [](double v, double k) { return static_cast<double>(std::llround(v * k)) / k; };
  return {q(p.t, quantum("pose", "t")), q(p.x, quantum("pose", "x")),
          q(p.y, quantum("pose", "y")), q(p.theta, quantum("pose", "theta")),
          q(p.v, quantum("pose", "v")), q(p.omega, quantum("pose", "omega"))};
}

// The pose records to keep: those the arc of the robot's last kept record (as decoded)
// does not predict within pose_tolerance_m at the same (v, omega); then, with
// `thin_m` > 0, those of world::thin_poses at that tolerance.
std::vector<const Json*> select_poses(const Stream& s, const ReplayOptions& opt, double thin_m,
                                      std::size_t* dropped) {
  std::unordered_map<std::int64_t, std::size_t> last;
  for (std::size_t i = 0; i < s.records.size(); ++i)
    last[static_cast<std::int64_t>(num(s.records[i], "robot", -1))] = i;
  std::unordered_map<std::int64_t, world::PoseRecord> kept;
  std::vector<std::int64_t> order;  // robots in order of their first record
  std::unordered_map<std::int64_t, std::vector<std::size_t>> exact;
  for (std::size_t i = 0; i < s.records.size(); ++i) {
    const Json& r = s.records[i];
    const auto robot = static_cast<std::int64_t>(num(r, "robot", -1));
    const world::PoseRecord now = pose_record(r), dec = decoded(now);
    const auto k = kept.find(robot);
    bool keep = k == kept.end() || last[robot] == i;
    if (!keep) {
      const world::PoseRecord& p = k->second;
      keep = true;
      if (dec.v == p.v && dec.omega == p.omega) {
        const world::PoseRecord a = world::arc_pose(p, now.t - p.t);
        keep = std::hypot(a.x - now.x, a.y - now.y) > opt.pose_tolerance_m ||
               std::abs(std::remainder(a.theta - now.theta, 2 * M_PI)) > 1e-3;
      }
    }
    if (!keep) {
      ++*dropped;
      continue;
    }
    if (k == kept.end()) order.push_back(robot);
    kept[robot] = dec;
    exact[robot].push_back(i);
  }
  std::vector<std::size_t> idx;
  for (const auto robot : order) {
    const auto& list = exact[robot];
    if (thin_m <= 0) {
      idx.insert(idx.end(), list.begin(), list.end());
      continue;
    }
    std::vector<world::PoseRecord> recs;
    recs.reserve(list.size());
    for (const auto i : list) recs.push_back(pose_record(s.records[i]));
    const auto keep = world::thin_poses(recs, thin_m, decoded);
    *dropped += list.size() - keep.size();
    for (const auto k : keep) idx.push_back(list[k]);
  }
  std::sort(idx.begin(), idx.end());
  std::vector<const Json*> out;
  out.reserve(idx.size());
  for (const auto i : idx) out.push_back(&s.records[i]);
  return out;
}

// The records of `s` to keep; `min_dt` > 0 thins battery and climb_sample records per
// robot (climb samples: all of them as one).
std::vector<const Json*> select(const Stream& s, const ReplayOptions& opt, double min_dt) {
  const bool battery = s.name == "battery";
  const bool thin = min_dt > 0 && (battery || s.name == "climb_sample");
  if (!battery && !thin) {
    std::vector<const Json*> all;
    all.reserve(s.records.size());
    for (const auto& r : s.records) all.push_back(&r);
    return all;
  }
  // last record index per robot, so that it is always kept
  std::unordered_map<std::int64_t, std::size_t> last;
  for (std::size_t i = 0; i < s.records.size(); ++i)
    last[static_cast<std::int64_t>(num(s.records[i], "robot", -1))] = i;
  std::unordered_map<std::int64_t, const Json*> kept;
  std::vector<const Json*> out;
  for (std::size_t i = 0; i < s.records.size(); ++i) {
    const Json& r = s.records[i];
    const auto robot = static_cast<std::int64_t>(num(r, "robot", -1));
    const auto k = kept.find(robot);
    bool keep = k == kept.end() || last[robot] == i;
    if (!keep) {
      const Json& p = *k->second;
      const double dt = num(r, "t") - num(p, "t");
      const bool predicted =
          battery && std::abs(num(r, "v") - num(p, "v")) <= opt.battery_tolerance_v &&
          std::abs(num(r, "charge_ah") - num(p, "charge_ah")) <= opt.battery_tolerance_ah;
      keep = !predicted && (!thin || dt >= min_dt);
    }
    if (keep) {
      out.push_back(&r);
      kept[robot] = &r;
    }
  }
  return out;
}

}  // namespace

std::string pack_trace(std::istream& in, const std::string& name, const ReplayOptions& opt,
                       ReplayStats* stats) {
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(name + ": empty file, expected a trace");
  // A key given twice in a line is an error (ConfigError) like in any input.
  JsonOrigin where{name};
  Json header = parse_json_if_valid(line, where).value_or(Json::value_t::discarded);
  if (header.is_discarded() || !header.is_object())
    throw std::runtime_error(name + ": line 1: expected the trace header (a JSON object)");
  if (header.value("format", std::string()) != "gremlins-trace")
    throw std::runtime_error(name + ": line 1: key 'format': expected \"gremlins-trace\"");
  const auto ver = header.find("version");
  if (ver == header.end() || !ver->is_number_integer() || (*ver != 1 && *ver != 2))
    throw std::runtime_error(name + ": line 1: key 'version': expected 1 or 2, got " +
                             (ver == header.end() ? std::string("nothing") : ver->dump()) +
                             " (this replay is older than the trace)");
  std::vector<Stream> streams;
  std::unordered_map<std::string, std::size_t> index;
  std::size_t n = 1, events = 0;
  double t_first = 0, t_last = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    where.first_line = n;
    Json e = parse_json_if_valid(line, where).value_or(Json::value_t::discarded);
    const auto t = e.is_object() ? e.find("t") : e.end();
    const auto ev = e.is_object() ? e.find("ev") : e.end();
    if (e.is_discarded() || !e.is_object() || t == e.end() || !t->is_number() || ev == e.end() ||
        !ev->is_string())
      throw std::runtime_error(name + ": line " + std::to_string(n) +
                               ": expected an event object with a number 't' and a string 'ev'");
    const double tv = t->get<double>();
    if (events == 0) t_first = tv;
    t_last = std::max(t_last, tv);
    ++events;
    const std::string evname = ev->get<std::string>();
    auto [it, added] = index.emplace(evname, streams.size());
    if (added) streams.push_back(Stream{evname, {}});
    streams[it->second].records.push_back(std::move(e));
  }
  if (in.bad()) throw std::runtime_error(name + ": read error");
  // Streams that are never thinned are encoded once; pose, battery and climb_sample again
  // per interval.
  const auto thinnable = [](const std::string& n) {
    return n == "pose" || n == "battery" || n == "climb_sample";
  };
  std::vector<std::string> encoded(streams.size());
  std::size_t fixed_records = 0;
  for (std::size_t i = 0; i < streams.size(); ++i) {
    if (thinnable(streams[i].name)) continue;
    const auto recs = select(streams[i], opt, 0);
    fixed_records += recs.size();
    encoded[i] = encode_stream(streams[i].name, recs).dump();
  }
  // Level 0 keeps every record that carries information; level k >= 1 thins poses to
  // thin_tolerance_m * 2^(k-1) and battery records and climb samples to 0.5 s * 2^(k-1).
  double min_dt = 0, thin_m = 0;
  std::string text;
  std::size_t dropped = 0, packed = 0, packed_before = 0;
  for (int level = 0;; ++level) {
    if (level > 0) {
      thin_m = opt.thin_tolerance_m * std::ldexp(1.0, level - 1);
      min_dt = 0.5 * std::ldexp(1.0, level - 1);
    }
    dropped = 0;
    packed = fixed_records;
    for (std::size_t i = 0; i < streams.size(); ++i) {
      if (!thinnable(streams[i].name)) continue;
      const auto recs = streams[i].name == "pose" ? select_poses(streams[i], opt, thin_m, &dropped)
                                                  : select(streams[i], opt, min_dt);
      packed += recs.size();
      encoded[i] = encode_stream(streams[i].name, recs).dump();
    }
    const Json meta = {{"header", header},
                       {"t0", events ? t_first : 0.0},
                       {"t1", t_last},
                       {"pack",
                        {{"events_read", events},
                         {"events_packed", packed},
                         {"poses_dropped", dropped},
                         {"pose_tolerance_m", opt.pose_tolerance_m},
                         {"pose_thin_tolerance_m", thin_m},
                         {"battery_tolerance_v", opt.battery_tolerance_v},
                         {"battery_tolerance_ah", opt.battery_tolerance_ah},
                         {"min_interval_s", min_dt}}}};
    text = meta.dump();
    text.pop_back();  // the closing brace: the streams follow
    text += ",\"streams\":{";
    for (std::size_t i = 0; i < streams.size(); ++i) {
      if (i) text += ',';
      text += Json(streams[i].name).dump();
      text += ':';
      text += encoded[i];
    }
    text += "}}";
    if (static_cast<double>(text.size()) <= opt.budget_bytes) break;
    // nothing left to thin (every robot down to its first and last records): the page
    // is as small as it gets
    if (level > 1 && packed == packed_before) break;
    packed_before = packed;
  }
  if (stats) *stats = ReplayStats{events, packed, dropped, min_dt, thin_m, text.size()};
  return text;
}

}  // namespace gremlins::replay
