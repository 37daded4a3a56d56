#include "sim/sweep_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "sim/registry.hpp"
#include "sim/runner.hpp"
#include "sim/sweep_parse.hpp"

namespace gremlins::sim {

void sweep_parse::reject_unknown(const Json& obj, const std::vector<std::string>& keys,
                                 const ConfigSource& src, const std::string& path) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool known = false;
    for (const auto& k : keys) known = known || k == it.key();
    if (!known) src.unknown_key(join_path(path, it.key()), it.key(), keys);
  }
}

namespace {

using sweep_parse::kMaxRuns;
using sweep_parse::mul_within;
using sweep_parse::reject_unknown;

const std::vector<std::string> kSweepKeys{
    "sweep",      "description", "base",           "grid",   "design",
    "ranges",     "analysis",    "replications",   "seed",   "max_events",
    "max_wall_s", "arms",        "base_overrides", "linked", "replications_by"};

std::vector<Json> expand_range(const Json& r, const ConfigSource& src, const std::string& path) {
  const char* expected = "a list of values or {\"start\", \"stop\", \"step\"} with step > 0";
  for (auto it = r.begin(); it != r.end(); ++it) {
    if (it.key() != "start" && it.key() != "stop" && it.key() != "step") {
      src.unknown_key(join_path(path, it.key()), it.key(), {"start", "stop", "step"});
    }
  }
  for (const char* k : {"start", "stop", "step"}) {
    if (!r.contains(k) || !r[k].is_number())
      src.fail(join_path(path, k), "a number", r.contains(k) ? &r[k] : nullptr);
  }
  const double start = r["start"].get<double>(), stop = r["stop"].get<double>(),
               step = r["step"].get<double>();
  if (!(step > 0) || stop < start) src.fail(path, expected, &r);
  const double span = (stop - start) / step;
  if (span > 1e6) src.fail(path, "a range of at most a million values", &r);
  const auto count = static_cast<std::size_t>(std::floor(span + 1e-9)) + 1;
  const bool integral = r["start"].is_number_integer() && r["step"].is_number_integer();
  if (integral) {
    // Every value must be an int64: the last one is start + (count - 1) * step.
    constexpr double kLimit = 9.2e18;
    const double last = start + static_cast<double>(count - 1) * step;
    if ((r["start"].is_number_unsigned() &&
         r["start"].get<std::uint64_t>() >
             std::uint64_t{std::numeric_limits<std::int64_t>::max()}) ||
        (r["step"].is_number_unsigned() &&
         r["step"].get<std::uint64_t>() >
             std::uint64_t{std::numeric_limits<std::int64_t>::max()}) ||
        std::abs(start) > kLimit || std::abs(last) > kLimit)
      src.fail(path, "an integer range within +-9.2e18", &r);
  } else if (!std::isfinite(start) || !std::isfinite(stop) || !std::isfinite(step)) {
    src.fail(path, expected, &r);
  }
  std::vector<Json> values;
  for (std::size_t i = 0; i < count; ++i) {
    if (integral) {
      values.emplace_back(r["start"].get<std::int64_t>() +
                          static_cast<std::int64_t>(i) * r["step"].get<std::int64_t>());
    } else {
      // Computed by multiplication, not accumulation, and rounded to 12 significant
      // digits so that 0.1 + 2 * 0.2 prints as 0.5.
      const double v = start + static_cast<double>(i) * step;
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.12g", v);
      values.emplace_back(std::strtod(buf, nullptr));
    }
  }
  return values;
}

RangeAxis parse_range(const std::string& key, const Json& r, const ConfigSource& src) {
  const std::string path = "ranges." + key;
  RangeAxis axis;
  axis.path = key;
  if (r.is_array()) {
    if (r.empty()) src.fail(path, "a non-empty list of choices", &r);
    axis.choices.assign(r.begin(), r.end());
    return axis;
  }
  if (!r.is_object()) src.fail(path, "{\"lo\", \"hi\", \"log\"} or a list of choices", &r);
  reject_unknown(r, {"lo", "hi", "log", "sets"}, src, path);
  if (r.contains("sets"))
    axis.sets = sweep_parse::parse_sets(r["sets"], src, join_path(path, "sets"));
  for (const char* k : {"lo", "hi"}) {
    if (!r.contains(k) || !r[k].is_number() || !std::isfinite(r[k].get<double>()) ||
        std::abs(r[k].get<double>()) > 1e300)
      src.fail(join_path(path, k), "a finite number", r.contains(k) ? &r[k] : nullptr);
  }
  axis.lo = r["lo"].get<double>();
  axis.hi = r["hi"].get<double>();
  if (r.contains("log")) {
    if (!r["log"].is_boolean()) src.fail(join_path(path, "log"), "true or false", &r["log"]);
    axis.log = r["log"].get<bool>();
  }
  if (!(axis.lo < axis.hi)) src.fail(path, "lo < hi", &r);
  if (axis.log && !(axis.lo > 0))
    src.fail(join_path(path, "lo"), "a number > 0 (a log range cannot reach zero)", &r["lo"]);
  return axis;
}

DesignSpec parse_design(const Json& d, const ConfigSource& src) {
  if (!d.is_object()) src.fail("design", "an object {\"method\", \"samples\"}", &d);
  reject_unknown(d, {"method", "samples", "scramble", "trajectories", "levels"}, src, "design");
  DesignSpec spec;
  const std::vector<std::string> methods{"sobol", "lhs", "random", "morris"};
  const char* one_of = "one of \"sobol\", \"lhs\", \"random\", \"morris\"";
  if (!d.contains("method") || !d["method"].is_string())
    src.fail("design.method", one_of, d.contains("method") ? &d["method"] : nullptr);
  const std::string m = d["method"].get<std::string>();
  if (m == "sobol") {
    spec.method = DesignMethod::kSobol;
  } else if (m == "lhs") {
    spec.method = DesignMethod::kLhs;
  } else if (m == "random") {
    spec.method = DesignMethod::kRandom;
  } else if (m == "morris") {
    spec.method = DesignMethod::kMorris;
  } else {
    const std::string near = nearest_key(m, methods);
    src.fail(
        "design.method",
        std::string(one_of) + (near.empty() ? std::string() : " (did you mean \"" + near + "\"?)"),
        &d["method"]);
  }
  if (sweep_parse::parse_morris_design(d, src, spec)) return spec;
  if (!d.contains("samples") || !d["samples"].is_number_unsigned() ||
      d["samples"].get<std::uint64_t>() < 1)
    src.fail("design.samples", "an integer >= 1", d.contains("samples") ? &d["samples"] : nullptr);
  if (d["samples"].is_number_unsigned() &&
      d["samples"].get<std::uint64_t>() > kMaxDesignCoordinates)
    src.fail("design.samples", "at most " + std::to_string(kMaxDesignCoordinates) + " samples",
             &d["samples"]);
  spec.samples = d["samples"].get<std::uint64_t>();
  if (d.contains("scramble")) {
    const Json& s = d["scramble"];
    const char* expected = "one of \"none\", \"digital_shift\", \"random_shift\"";
    if (!s.is_string()) src.fail("design.scramble", expected, &s);
    if (s == "none") {
      spec.scramble = Scramble::kNone;
    } else if (s == "digital_shift") {
      spec.scramble = Scramble::kDigitalShift;
    } else if (s == "random_shift") {
      spec.scramble = Scramble::kRandomShift;
    } else {
      src.fail("design.scramble", expected, &s);
    }
    if (spec.scramble != Scramble::kNone && spec.method != DesignMethod::kSobol)
      src.fail("design.scramble", "\"none\" unless design.method is \"sobol\"", &s);
  }
  return spec;
}

// The top level: an object of the known keys.
void check_keys(const Json& doc, const ConfigSource& src) {
  if (!doc.is_object()) src.fail("<top level>", "a JSON object", &doc);
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    bool known = false;
    for (const auto& k : kSweepKeys) known = known || k == it.key();
    if (!known) src.unknown_key(it.key(), it.key(), kSweepKeys);
  }
}

// The "base" experiment: a file (relative to base_dir) or an inline object.
void load_base(const Json& doc, const ConfigSource& src, const std::string& source_name,
               const std::string& base_dir, SweepSpec& s) {
  if (!doc.contains("base")) src.fail("base", "an experiment file name or an inline experiment");
  const Json& base = doc["base"];
  if (base.is_string()) {
    std::filesystem::path p = base.get<std::string>();
    if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
    s.base_source = p.lexically_normal().string();
    std::ifstream in(p, std::ios::binary);
    if (!in) src.fail("base", "a readable experiment file", &base);
    std::stringstream text;
    text << in.rdbuf();
    s.base = parse_json(text.str(), {s.base_source});
  } else if (base.is_object()) {
    s.base_source = source_name + " (base)";
    s.base = base;
  } else {
    src.fail("base", "an experiment file name or an inline experiment", &base);
  }
  if (!s.base.is_object()) throw ConfigError(s.base_source + ": expected a JSON object");
}

void parse_grid(const Json& doc, const ConfigSource& src, SweepSpec& s) {
  if (doc.contains("grid")) s.grid = sweep_parse::parse_grid_axes(doc["grid"], src, "grid");
}

// The replications, the seed (default: the base's) and the run limits.
void parse_counts(const Json& doc, const ConfigSource& src, SweepSpec& s) {
  auto read_count = [&](const char* key, std::uint64_t def, std::uint64_t lo) {
    if (!doc.contains(key)) return def;
    const Json& v = doc[key];
    if (!v.is_number_unsigned() || v.get<std::uint64_t>() < lo)
      src.fail(key, lo ? "an integer >= 1" : "an unsigned integer", &v);
    return v.get<std::uint64_t>();
  };
  s.replications = read_count("replications", 1, 1);
  const std::uint64_t base_seed = s.base.contains("seed") && s.base["seed"].is_number_unsigned()
                                      ? s.base["seed"].get<std::uint64_t>()
                                      : 1;
  s.seed = read_count("seed", base_seed, 0);
  for (const auto& o : s.base_overrides) {  // an override of the seed wins over the file's
    if (o.path == "seed" && !o.value.is_number_unsigned())
      ConfigSource(s.source + " (" + o.origin + " seed)")
          .fail("seed", "an unsigned integer", &o.value);
    if (o.path == "seed") s.seed = o.value.get<std::uint64_t>();
  }
  s.max_events = read_count("max_events", 0, 1);
  if (doc.contains("max_wall_s")) {
    const Json& w = doc["max_wall_s"];
    if (!w.is_number() || !(w.get<double>() > 0) || !(w.get<double>() <= 1e9))
      src.fail("max_wall_s", "a number of seconds in (0, 1e9]", &w);
    s.max_wall_s = w.get<double>();
  }
}

// The number of grid points, checked against the bound on the runs.
std::uint64_t grid_point_count(const SweepSpec& s, const ConfigSource& src) {
  std::uint64_t grid_points = 1;
  double grid_size = 1;  // for the message
  for (const auto& a : s.grid) grid_size *= static_cast<double>(a.values.size());
  for (const auto& a : s.grid) {
    const auto n = mul_within(grid_points, a.values.size(), kMaxRuns);
    const Json got = grid_size;
    if (!n) src.fail("grid", "at most 1e8 points in all", &got);
    grid_points = *n;
  }
  return grid_points;
}

void parse_ranges(const Json& doc, const ConfigSource& src, SweepSpec& s) {
  if (doc.contains("ranges")) {
    const Json& r = doc["ranges"];
    if (!r.is_object()) src.fail("ranges", "an object of dotted keys", &r);
    for (auto it = r.begin(); it != r.end(); ++it) {
      for (const auto& a : s.grid) {
        if (a.path == it.key())
          src.fail("ranges." + it.key(), "a key that is not also in the grid", &*it);
      }
      (void)parse_override(it.key() + "=0");  // rejects malformed dotted keys
      s.ranges.push_back(parse_range(it.key(), *it, src));
    }
  }
}

void parse_analysis(const Json& doc, const ConfigSource& src, SweepSpec& s) {
  if (doc.contains("analysis")) {
    const Json& a = doc["analysis"];
    if (!a.is_object()) src.fail("analysis", "an object {\"sensitivity\": true}", &a);
    reject_unknown(a, {"sensitivity", "screening", "bootstrap"}, src, "analysis");
    bool sensitivity = false;
    if (a.contains("sensitivity")) {
      if (!a["sensitivity"].is_boolean())
        src.fail("analysis.sensitivity", "true or false", &a["sensitivity"]);
      sensitivity = a["sensitivity"].get<bool>();
    }
    if (sensitivity && !s.design)
      src.fail("analysis.sensitivity", "a sweep with a \"design\" and \"ranges\"",
               &a["sensitivity"]);
    if (sensitivity && s.design->method != DesignMethod::kSobol)
      src.fail("analysis.sensitivity",
               "design.method \"sobol\" (the Saltelli scheme needs it), not \"" +
                   std::string(to_string(s.design->method)) + "\"",
               &a["sensitivity"]);
    if (sensitivity && s.design->samples < 2)
      src.fail("design.samples", "at least 2 samples for a sensitivity analysis",
               &doc["design"]["samples"]);
    if (a.contains("bootstrap")) {
      const Json& b = a["bootstrap"];
      if (!b.is_number_integer() || b.get<std::int64_t>() < 0 || b.get<std::int64_t>() > 100'000)
        src.fail("analysis.bootstrap", "an integer in [0, 100000]", &b);
      if (!s.design)
        src.fail("analysis.bootstrap", "a sweep with a sensitivity or screening analysis", &b);
      s.design->bootstrap = b.get<std::uint64_t>();
    }
    if (s.design) s.design->sensitivity = sensitivity;
    sweep_parse::parse_screening(a, src, s);
  }
}

// Checks the size of the design (its Sobol dimensions, coordinates and points) and draws
// its unit points.
void draw_design(const Json& doc, const ConfigSource& src, std::uint64_t grid_points,
                 SweepSpec& s) {
  if (s.design->method == DesignMethod::kMorris)
    return sweep_parse::draw_morris(doc, src, grid_points, s);
  const std::size_t d = s.ranges.size();
  const std::size_t cols = s.design->sensitivity ? 2 * d : d;
  if (s.design->method == DesignMethod::kSobol && cols > kMaxSobolDimensions)
    src.fail("ranges", "at most " + std::to_string(kMaxSobolDimensions) +
                           " Sobol dimensions (2 per key with a sensitivity analysis)");
  if (!mul_within(s.design->samples, cols, kMaxDesignCoordinates))
    src.fail("design.samples",
             "samples x " + std::to_string(cols) + " columns within " +
                 std::to_string(kMaxDesignCoordinates) + " coordinates",
             &doc["design"]["samples"]);
  const auto rows = mul_within(s.design->samples, s.design->sensitivity ? d + 2 : 1, kMaxRuns);
  const auto points = rows ? mul_within(*rows, grid_points, kMaxRuns) : std::nullopt;
  if (!points)
    src.fail("design.samples", "at most 1e8 points in all (grid points x design rows)",
             &doc["design"]["samples"]);
  s.unit = unit_points(s.design->method, s.design->scramble, s.design->samples, cols, s.seed);
}

// Binds the ranged keys to the base experiment's types: integers are rounded, arrays (one
// value per set) receive the value for every set. A base that does not resolve is
// reported by validate_sweep with its own message.
void bind_ranges(const Json& doc, const ConfigSource& src, const Registry* registry, SweepSpec& s) {
  const Registry& reg = registry ? *registry : builtin_registry();
  // The base with its overrides (for the grid's sets), then also grid point 0 (ranges).
  auto resolve = [&](bool with_grid) {
    std::vector<Override> overrides = s.base_overrides;
    const Json g0 = with_grid ? s.grid_point(0) : Json::object();
    for (auto it = g0.begin(); it != g0.end(); ++it)
      overrides.push_back({it.key(), it.value(), "grid"});
    try {
      return resolve_experiment(make_experiment(s.base, s.base_source, overrides), reg);
    } catch (const ConfigError&) {
      return Json();
    }
  };
  sweep_parse::bind_grid(resolve(false), src, s);
  if (s.ranges.empty()) return;
  const Json resolved = resolve(true);
  for (auto& axis : s.ranges) {
    const Json* elem = sweep_parse::bind_per_set(axis, sweep_parse::find_path(resolved, axis.path),
                                                 src, "ranges." + axis.path + ".sets");
    if (!elem) continue;
    axis.integer = elem->is_number_integer();
    if (axis.integer && axis.choices.empty() &&
        (std::abs(axis.lo) > 9.2e18 || std::abs(axis.hi) > 9.2e18))
      src.fail("ranges." + axis.path, "an integer range within +-9.2e18",
               &doc["ranges"][axis.path]);
    if (axis.integer && axis.choices.empty() && std::ceil(axis.lo) > std::floor(axis.hi))
      src.fail("ranges." + axis.path, "a range that holds an integer (the key is an integer)",
               &doc["ranges"][axis.path]);
  }
}

}  // namespace

std::vector<GridAxis> sweep_parse::parse_grid_axes(const Json& g, const ConfigSource& src,
                                                   const std::string& path) {
  if (!g.is_object()) src.fail(path, "an object of dotted keys", &g);
  std::vector<GridAxis> axes;
  for (auto it = g.begin(); it != g.end(); ++it) {
    const std::string key_path = join_path(path, it.key());
    GridAxis axis;
    axis.path = it.key();
    const Json* vals = &*it;
    if (it->is_object() && it->contains("values")) {  // {"values": ..., "sets": [...]}
      reject_unknown(*it, {"values", "sets"}, src, key_path);
      vals = &(*it)["values"];
      if (it->contains("sets"))
        axis.sets = sweep_parse::parse_sets((*it)["sets"], src, join_path(key_path, "sets"));
    }
    if (vals->is_array()) {
      axis.values.assign(vals->begin(), vals->end());
    } else if (vals->is_object()) {
      axis.values = expand_range(*vals, src, key_path);
    } else {
      src.fail(key_path, "a list of values or {\"start\", \"stop\", \"step\"}", &*it);
    }
    if (axis.values.empty()) src.fail(key_path, "at least one value", &*it);
    (void)parse_override(axis.path + "=0");  // rejects malformed dotted keys
    axes.push_back(std::move(axis));
  }
  return axes;
}

void sweep_parse::put_grid_point(const std::vector<GridAxis>& axes, std::size_t g, Json& out) {
  std::vector<std::size_t> digits(axes.size());
  for (std::size_t i = axes.size(); i-- > 0;) {
    digits[i] = g % axes[i].values.size();
    g /= axes[i].values.size();
  }
  for (std::size_t i = 0; i < axes.size(); ++i) out[axes[i].path] = axes[i].values[digits[i]];
}

std::size_t SweepSpec::grid_points() const {
  std::size_t n = 1;
  for (const auto& a : grid) n *= a.values.size();
  return n;
}

std::size_t SweepSpec::design_rows() const {
  if (!design) return 1;
  if (design->method == DesignMethod::kMorris) return design->trajectories * (ranges.size() + 1);
  return design->sensitivity ? design->samples * (ranges.size() + 2) : design->samples;
}

Json SweepSpec::grid_point(std::size_t g) const {
  Json out = Json::object();
  sweep_parse::put_grid_point(grid, g, out);
  return out;
}

Json SweepSpec::point(std::size_t p) const {
  Json out = arms.empty() ? plain_point(p) : arm_point(p);
  for (const auto& l : linked) out[l.path] = l.value_for(out.at(l.from));
  return out;
}

Json SweepSpec::plain_point(std::size_t p) const {
  const std::size_t rows = design_rows();
  Json out = grid_point(p / rows);
  if (!design) return out;
  const std::size_t r = p % rows, d = ranges.size();
  std::vector<double> u(d);
  if (design->sensitivity) {
    saltelli_row(unit, d, r, u.data());
  } else {
    std::copy_n(unit.begin() + static_cast<std::ptrdiff_t>(r * d), d, u.begin());
  }
  for (std::size_t i = 0; i < d; ++i) out[ranges[i].path] = ranges[i].value(u[i]);
  return out;
}

ExperimentSpec SweepSpec::run_spec(std::size_t index) const {
  std::vector<Override> overrides = base_overrides;
  const std::size_t p = point_of_run(index);
  const Json pt = point(p);
  // What set each key, for messages: "grid", "ranges", "arms[i].grid" or "arms[i].set".
  std::string arm_label;
  const SweepArm* arm = arm_of_point(p);
  if (arm) {
    arm_label = "arms[";
    arm_label += std::to_string(static_cast<std::size_t>(arm - arms.data()));
    arm_label += "].";
  }
  for (auto it = pt.begin(); it != pt.end(); ++it) {
    std::string origin = "grid";
    Json value = it.value();
    for (const auto& a : grid) {
      if (a.path == it.key()) value = a.apply(value);  // a per-set axis with "sets"
    }
    for (const auto& r : ranges) {
      if (r.path == it.key()) origin = "ranges";
    }
    for (const auto& l : linked) {
      if (l.path == it.key()) origin = "linked";
    }
    if (arm && arm->set.contains(it.key())) origin = arm_label + "set";
    if (arm) {
      for (const auto& a : arm->grid) {
        if (a.path != it.key()) continue;
        origin = arm_label + "grid";
        value = a.apply(value);
      }
    }
    overrides.push_back({it.key(), std::move(value), origin});
  }
  ExperimentSpec spec = make_experiment(base, base_source, overrides);
  spec.seed = seed;
  spec.run = replication_of_run(index);
  return spec;
}

Json SweepSpec::canonical() const {
  Json out{{"sweep", name}, {"base", base}, {"grid", sweep_parse::grid_json(grid)}};
  if (!arms.empty()) out["arms"] = arms_json();
  out["replications"] = replications;
  out["seed"] = seed;
  if (design) {
    const bool morris = design->method == DesignMethod::kMorris;
    out["design"] = morris ? sweep_parse::morris_design_json(*design)
                           : Json{{"method", to_string(design->method)},
                                  {"samples", design->samples},
                                  {"scramble", to_string(design->scramble)}};
    Json r = Json::object();
    for (const auto& a : ranges) r[a.path] = a.to_json();
    out["ranges"] = std::move(r);
    out["analysis"] = {
        {morris ? "screening" : "sensitivity", morris ? design->screening : design->sensitivity},
        {"bootstrap", design->bootstrap}};
  }
  if (max_events) out["max_events"] = max_events;
  if (max_wall_s > 0) out["max_wall_s"] = max_wall_s;
  put_extras(out);
  return out;
}

SweepSpec parse_sweep(const Json& doc, const std::string& source_name, const std::string& base_dir,
                      const Registry* registry, const std::vector<Override>& overrides) {
  const ConfigSource src(source_name);
  check_keys(doc, src);
  SweepSpec s;
  s.source = source_name;
  s.name = std::filesystem::path(source_name).stem().string();
  if (doc.contains("sweep")) {
    if (!doc["sweep"].is_string() || doc["sweep"].get<std::string>().empty())
      src.fail("sweep", "a non-empty string", &doc["sweep"]);
    s.name = doc["sweep"].get<std::string>();
  }
  if (doc.contains("description")) {
    if (!doc["description"].is_string()) src.fail("description", "a string", &doc["description"]);
    s.description = doc["description"].get<std::string>();
  }
  load_base(doc, src, source_name, base_dir, s);
  sweep_parse::parse_base_overrides(doc, src, overrides, s);
  parse_grid(doc, src, s);
  parse_counts(doc, src, s);
  const std::uint64_t grid_points = grid_point_count(s, src);
  sweep_parse::parse_arms(doc, src, grid_points, s);
  parse_ranges(doc, src, s);
  if (doc.contains("design")) {
    s.design = parse_design(doc["design"], src);
    if (s.ranges.empty()) src.fail("ranges", "at least one ranged key for the design");
  } else if (!s.ranges.empty()) {
    src.fail("design", "a design {\"method\", \"samples\"} for the ranges");
  }
  parse_analysis(doc, src, s);
  if (s.design) draw_design(doc, src, grid_points, s);
  if (s.arms.empty() && !mul_within(s.points(), s.replications, kMaxRuns)) {
    const Json got = static_cast<double>(s.points()) * static_cast<double>(s.replications);
    src.fail("replications", "at most 1e8 runs in all (points x replications)", &got);
  }
  sweep_parse::parse_links(doc, src, s);
  bind_ranges(doc, src, registry, s);
  return s;
}

SweepSpec load_sweep(const std::string& path, const Registry* registry,
                     const std::vector<Override>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot read file");
  std::stringstream text;
  text << in.rdbuf();
  const Json doc = parse_json(text.str(), {path});
  const auto dir = std::filesystem::path(path).parent_path().string();
  return parse_sweep(doc, path, dir.empty() ? "." : dir, registry, overrides);
}

}  // namespace gremlins::sim
