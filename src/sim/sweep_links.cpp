// Sweep keys tied to the base and to each other (docs/sweeps.md): "base_overrides" and
// --set, grid "sets" and broadcasts, "linked", "replications_by" and its run numbering.

#include <algorithm>
#include <optional>
#include <string>

#include "sim/experiment_spec.hpp"
#include "sim/sweep_parse.hpp"
#include "sim/sweep_spec.hpp"

namespace gremlins::sim {

namespace sp = sweep_parse;

namespace {

constexpr std::size_t kMaxVaryingPoints = 1'000'000;  // with replications_by

const std::vector<std::string> kOps{"==", "!=", "<", "<=", ">", ">="};

bool same_value(const Json& a, const Json& b) {
  if (a.is_number() && b.is_number()) return a.get<double>() == b.get<double>();
  return a == b;
}

// The key that conflicts with `key` among `keys`, or nullptr.
const sp::KeyAt* clash(const std::string& key, const std::vector<sp::KeyAt>& keys) {
  for (const auto& k : keys) {
    if (k.key == key || sp::nested(key, k.key) || sp::nested(k.key, key)) return &k;
  }
  return nullptr;
}

// Every key the sweep varies: the grid's, the ranges', each arm's grid and set, linked.
std::vector<sp::KeyAt> varied_keys(const SweepSpec& s) {
  std::vector<sp::KeyAt> out;
  for (const auto& g : s.grid) out.push_back({g.path, "grid." + g.path, g.values});
  for (const auto& r : s.ranges) out.push_back({r.path, "ranges." + r.path, r.choices});
  for (std::size_t i = 0; i < s.arms.size(); ++i) {
    std::string arm = "arms[";
    arm += std::to_string(i);
    arm += "].";
    for (const auto& g : s.arms[i].grid)
      out.push_back({g.path, arm + "grid." + g.path, g.values, i});
    for (auto it = s.arms[i].set.begin(); it != s.arms[i].set.end(); ++it)
      out.push_back({it.key(), arm + "set." + it.key(), {it.value()}, i});
  }
  for (const auto& l : s.linked) out.push_back({l.path, "linked." + l.path, {}});
  return out;
}

// The values `key` takes among `keys`, and whether it is in every point.
std::pair<std::vector<Json>, bool> values_of(const std::string& key,
                                             const std::vector<sp::KeyAt>& keys,
                                             const SweepSpec& s) {
  std::vector<Json> values;
  std::vector<bool> in_arm(s.arms.size(), false);
  bool top = false;
  for (const auto& k : keys) {
    if (k.key != key || k.path.compare(0, 7, "linked.") == 0) continue;
    values.insert(values.end(), k.values.begin(), k.values.end());
    if (k.arm == SIZE_MAX) top = true;
    if (k.arm != SIZE_MAX) in_arm[k.arm] = true;
  }
  const bool all_arms =
      !s.arms.empty() && std::all_of(in_arm.begin(), in_arm.end(), [](bool b) { return b; });
  return {values, top || all_arms};
}

LinkedKey parse_linked_key(const std::string& key, const Json& l, const ConfigSource& src,
                           const SweepSpec& s) {
  const std::string path = "linked." + key;
  if (!l.is_object()) src.fail(path, "an object {\"from\", \"when\", \"else\"}", &l);
  sp::reject_unknown(l, {"from", "when", "else"}, src, path);
  LinkedKey k;
  k.path = key;
  (void)parse_override(key + "=0");  // rejects malformed dotted keys
  if (!l.contains("from") || !l["from"].is_string())
    src.fail(path + ".from", "a key the sweep varies", l.contains("from") ? &l["from"] : nullptr);
  k.from = l["from"].get<std::string>();
  const auto [from_values, everywhere] = values_of(k.from, varied_keys(s), s);
  if (!everywhere)
    src.fail(path + ".from", "a key of the grid or the ranges, or of every arm (grid or set)",
             &l["from"]);
  if (!l.contains("else")) src.fail(path + ".else", "the value where no case holds");
  k.otherwise = l["else"];
  if (!l.contains("when") || !l["when"].is_array() || l["when"].empty())
    src.fail(path + ".when", "a non-empty list of cases [op, value, result]",
             l.contains("when") ? &l["when"] : nullptr);
  for (std::size_t i = 0; i < l["when"].size(); ++i) {
    const Json& c = l["when"][i];
    std::string cp = path + ".when[";
    cp += std::to_string(i);
    cp += "]";
    if (!c.is_array() || c.size() != 3 || !c[0].is_string() ||
        std::find(kOps.begin(), kOps.end(), c[0].get<std::string>()) == kOps.end())
      src.fail(cp,
               "[op, value, result] with op one of \"==\", \"!=\", \"<\", \"<=\", \">\", \">=\"",
               &c);
    const std::string op = c[0].get<std::string>();
    if (op != "==" && op != "!=") {
      if (!c[1].is_number()) src.fail(cp, "a number to compare with by \"" + op + "\"", &c[1]);
      for (const auto& v : from_values) {
        if (!v.is_number())
          src.fail(cp,
                   "an op \"==\" or \"!=\" (\"" + k.from + "\" takes values that are not numbers)",
                   &v);
      }
    }
    k.cases.push_back({op, c[1], c[2]});
  }
  return k;
}

bool holds(const LinkedKey::Case& c, const Json& v) {
  if (c.op == "==" || c.op == "!=") return same_value(v, c.x) == (c.op == "==");
  const double a = v.get<double>(), b = c.x.get<double>();  // numbers: checked when parsed
  return c.op == "<" ? a < b : c.op == "<=" ? a <= b : c.op == ">" ? a > b : a >= b;
}

// The replications of point `pt` by `rb` (the smallest of the entries it matches), if any.
std::optional<std::uint64_t> by_value(const std::vector<ReplicationsBy>& rb, const Json& pt) {
  std::optional<std::uint64_t> n;
  for (const auto& r : rb) {
    if (!pt.contains(r.key)) continue;
    for (const auto& [v, count] : r.counts) {
      if (same_value(pt[r.key], v)) n = n ? std::min(*n, count) : count;
    }
  }
  return n;
}

void number_runs(const ConfigSource& src, SweepSpec& s) {
  if (s.replications_by.empty() && std::all_of(s.arms.begin(), s.arms.end(), [](const auto& a) {
        return a.replications_by.empty();
      }))
    return;
  const std::size_t points = s.points();
  if (points > kMaxVaryingPoints) {
    const Json got = points;
    src.fail("replications_by", "a sweep of at most 1e6 points", &got);
  }
  s.run_offsets.assign(1, 0);
  for (std::size_t p = 0; p < points; ++p) {
    const Json pt = s.point(p);
    const SweepArm* arm = s.arm_of_point(p);
    std::optional<std::uint64_t> n = arm ? by_value(arm->replications_by, pt) : std::nullopt;
    if (!n) n = by_value(s.replications_by, pt);
    const std::uint64_t reps = n ? *n : (arm ? arm->replications : s.replications);
    if (reps > sp::kMaxRuns - s.run_offsets.back()) {
      s.run_offsets.clear();
      src.fail("replications_by", "at most 1e8 runs in all");
    }
    s.run_offsets.push_back(s.run_offsets.back() + reps);
  }
}

// A "replications_by" object at `path` over the grid and arm keys among `keys`.
std::vector<ReplicationsBy> parse_replications_by(const Json& rb, const ConfigSource& src,
                                                  const std::string& path,
                                                  const std::vector<sp::KeyAt>& keys) {
  if (!rb.is_object()) src.fail(path, "an object {key: {value: replications}}", &rb);
  std::vector<ReplicationsBy> out;
  for (auto it = rb.begin(); it != rb.end(); ++it) {
    const std::string kp = join_path(path, it.key());
    std::vector<Json> known;
    for (const auto& k : keys) {
      if (k.key == it.key() && k.path.compare(0, 7, "ranges.") != 0)
        known.insert(known.end(), k.values.begin(), k.values.end());
    }
    if (known.empty()) src.fail(kp, "a key of the grid or of an arm (grid or set)", &*it);
    if (!it->is_object() || it->empty())
      src.fail(kp, "a non-empty object {value: replications}", &*it);
    ReplicationsBy r{it.key(), {}};
    for (auto v = it->begin(); v != it->end(); ++v) {
      const std::string vp = join_path(kp, v.key());
      if (!v->is_number_unsigned() || v->get<std::uint64_t>() < 1)
        src.fail(vp, "an integer >= 1", &*v);
      // The object's keys are text: "100" matches 100, "ring" matches "ring".
      Json value = Json::parse(v.key(), nullptr, false);
      if (value.is_discarded()) value = v.key();
      bool found = false;
      for (const auto& k : known) {
        if (same_value(k, value) || k == Json(v.key())) {
          value = k;
          found = true;
        }
      }
      if (!found) src.fail(vp, "a value that \"" + it.key() + "\" takes in the sweep", &*v);
      r.counts.emplace_back(value, v->get<std::uint64_t>());
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

bool sp::nested(const std::string& inner, const std::string& outer) {
  return inner.size() > outer.size() && inner.compare(0, outer.size(), outer) == 0 &&
         inner[outer.size()] == '.';
}

const Json* sp::find_path(const Json& doc, const std::string& path) {
  const Json* cur = &doc;
  std::size_t pos = 0;
  while (pos <= path.size()) {
    const std::size_t dot = std::min(path.find('.', pos), path.size());
    if (!cur->is_object()) return nullptr;
    const auto it = cur->find(path.substr(pos, dot - pos));
    if (it == cur->end()) return nullptr;
    cur = &*it;
    pos = dot + 1;
  }
  return cur;
}

Json sp::grid_json(const std::vector<GridAxis>& axes) {
  Json out = Json::object();
  for (const auto& a : axes) {
    out[a.path] = a.sets.empty() ? Json(a.values) : Json{{"values", a.values}, {"sets", a.sets}};
  }
  return out;
}

Json sp::replications_by_json(const std::vector<ReplicationsBy>& rb) {
  Json out = Json::object();
  for (const auto& b : rb) {
    for (const auto& [v, n] : b.counts)
      out[b.key][v.is_string() ? v.get<std::string>() : v.dump()] = n;
  }
  return out;
}

std::vector<std::size_t> sp::parse_sets(const Json& ss, const ConfigSource& src,
                                        const std::string& path) {
  if (!ss.is_array() || ss.empty())
    src.fail(path, "a non-empty list of behaviour set numbers (1-based)", &ss);
  std::vector<std::size_t> sets;
  for (const auto& v : ss) {
    if (!v.is_number_integer() || v.get<std::int64_t>() < 1 || v.get<std::int64_t>() > 1024)
      src.fail(path, "set numbers from 1 to 1024", &v);
    const auto k = static_cast<std::size_t>(v.get<std::int64_t>());
    if (std::find(sets.begin(), sets.end(), k) != sets.end())
      src.fail(path, "distinct set numbers", &v);
    sets.push_back(k);
  }
  return sets;
}

const Json* sp::bind_per_set(PerSetTarget& t, const Json* v, const ConfigSource& src,
                             const std::string& path) {
  if (!v) return nullptr;
  const Json* elem = v;
  if (v->is_array() && !v->empty()) {
    t.per_set = v->size();
    elem = &(*v)[0];
    t.base = *v;
  }
  if (t.sets.empty()) return elem;
  if (t.per_set == 0) {
    const Json got = t.sets;
    src.fail(path,
             "a key that holds one value per behaviour set (the base's value there is not a list)",
             &got);
  }
  for (const auto k : t.sets) {
    if (k > t.per_set) {
      const Json got = k;
      src.fail(path,
               "set numbers from 1 to " + std::to_string(t.per_set) + " (the base's list has " +
                   std::to_string(t.per_set) + " values)",
               &got);
    }
  }
  return elem;
}

void sp::parse_base_overrides(const Json& doc, const ConfigSource& src,
                              const std::vector<Override>& cli, SweepSpec& s) {
  std::vector<Override> all;
  if (doc.contains("base_overrides")) {
    const Json& b = doc["base_overrides"];
    if (!b.is_object()) src.fail("base_overrides", "an object of dotted keys and values", &b);
    for (auto it = b.begin(); it != b.end(); ++it) {
      (void)parse_override(it.key() + "=0");  // rejects malformed dotted keys
      all.push_back({it.key(), it.value(), "base_overrides"});
    }
  }
  all.insert(all.end(), cli.begin(), cli.end());
  for (const auto& o : all) {
    if (o.path == "run") {
      throw ConfigError(src.file() + " (" + o.origin +
                        " run): expected no \"run\" override: the sweep sets each run's "
                        "replication");
    }
    // The later of two overrides of one key replaces the earlier, as with `run --set`.
    std::erase_if(s.base_overrides, [&](const Override& e) { return e.path == o.path; });
    s.base_overrides.push_back(o);
  }
}

void sp::parse_links(const Json& doc, const ConfigSource& src, SweepSpec& s) {
  if (doc.contains("linked")) {
    const Json& l = doc["linked"];
    if (!l.is_object()) src.fail("linked", "an object {key: {\"from\", \"when\", \"else\"}}", &l);
    for (auto it = l.begin(); it != l.end(); ++it) {
      const std::vector<KeyAt> keys = varied_keys(s);
      if (const KeyAt* k = clash(it.key(), keys))
        src.fail("linked." + it.key(),
                 "a key the sweep does not also vary (it is '" + k->path + "')", &*it);
      s.linked.push_back(parse_linked_key(it.key(), *it, src, s));
    }
  }
  const std::vector<KeyAt> keys = varied_keys(s);
  for (const auto& o : s.base_overrides) {
    const KeyAt* k = clash(o.path, keys);
    if (!k) continue;
    if (o.origin == "base_overrides")
      src.fail("base_overrides." + o.path, "a key the sweep does not vary ('" + k->path + "' does)",
               &o.value);
    throw ConfigError(src.file() + ": --set " + o.path + ": expected a key the sweep does not " +
                      "vary, but '" + k->path + "' varies it");
  }
  for (std::size_t i = 0; i < s.arms.size(); ++i) {
    const Json& a = doc["arms"][i];
    std::string path = "arms[";
    path += std::to_string(i);
    path += "].replications_by";
    std::vector<KeyAt> own = keys;  // the arm's keys and the top-level grid's
    std::erase_if(own, [i](const KeyAt& k) { return k.arm != SIZE_MAX && k.arm != i; });
    if (a.contains("replications_by"))
      s.arms[i].replications_by = parse_replications_by(a["replications_by"], src, path, own);
  }
  if (doc.contains("replications_by"))
    s.replications_by = parse_replications_by(doc["replications_by"], src, "replications_by", keys);
  number_runs(src, s);
}

void sp::bind_grid(const Json& resolved, const ConfigSource& src, SweepSpec& s) {
  auto bind = [&](std::vector<GridAxis>& axes, const std::string& prefix) {
    for (auto& a : axes) {
      const Json* v = find_path(resolved, a.path);
      const bool per_set = v && v->is_array() && !v->empty();
      const Json sets = a.sets;
      if (!a.sets.empty() && resolved.is_null())
        src.fail(prefix + a.path + ".sets", "a base that resolves (to read its per-set list)",
                 &sets);
      if (!a.sets.empty()) {
        (void)bind_per_set(a, v, src, prefix + a.path + ".sets");
      } else if (per_set && std::any_of(a.values.begin(), a.values.end(),
                                        [](const Json& x) { return !x.is_array(); })) {
        a.broadcast = v->size();
      }
    }
  };
  bind(s.grid, "grid.");
  for (std::size_t i = 0; i < s.arms.size(); ++i) {
    std::string prefix = "arms[";
    prefix += std::to_string(i);
    prefix += "].grid.";
    bind(s.arms[i].grid, prefix);
  }
}

Json LinkedKey::value_for(const Json& from_value) const {
  for (const auto& c : cases) {
    if (holds(c, from_value)) return c.value;
  }
  return otherwise;
}

void SweepSpec::put_extras(Json& out) const {
  if (!base_overrides.empty()) {
    Json o = Json::object();
    for (const auto& b : base_overrides) o[b.path] = b.value;
    out["base_overrides"] = std::move(o);
  }
  if (!linked.empty()) {
    Json l = Json::object();
    for (const auto& k : linked) {
      Json when = Json::array();
      for (const auto& c : k.cases) when.push_back({c.op, c.x, c.value});
      l[k.path] = {{"from", k.from}, {"when", when}, {"else", k.otherwise}};
    }
    out["linked"] = std::move(l);
  }
  if (!replications_by.empty()) out["replications_by"] = sp::replications_by_json(replications_by);
  Json b = Json::object();
  auto note = [&b](const std::vector<GridAxis>& axes, const std::string& prefix) {
    for (const auto& a : axes) {
      if (a.broadcast) b[prefix + a.path] = a.broadcast;
    }
  };
  note(grid, "grid.");
  for (std::size_t i = 0; i < arms.size(); ++i) {
    std::string prefix = "arms[";
    prefix += std::to_string(i);
    note(arms[i].grid, prefix + "].grid.");
  }
  if (!b.empty()) out["broadcasts"] = std::move(b);
}

}  // namespace gremlins::sim
