#include "sim/sweep_spec.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace gremlins::sim {

namespace {

const std::vector<std::string> kSweepKeys{"sweep", "description",  "base",
                                          "grid",  "replications", "seed"};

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

}  // namespace

std::size_t SweepSpec::points() const {
  std::size_t n = 1;
  for (const auto& a : grid) n *= a.values.size();
  return n;
}

Json SweepSpec::point(std::size_t p) const {
  Json out = Json::object();
  std::vector<std::size_t> digits(grid.size());
  for (std::size_t i = grid.size(); i-- > 0;) {
    digits[i] = p % grid[i].values.size();
    p /= grid[i].values.size();
  }
  for (std::size_t i = 0; i < grid.size(); ++i) out[grid[i].path] = grid[i].values[digits[i]];
  return out;
}

ExperimentSpec SweepSpec::run_spec(std::size_t index) const {
  std::vector<Override> overrides;
  const Json pt = point(index / replications);
  for (auto it = pt.begin(); it != pt.end(); ++it) {
    overrides.push_back({it.key(), it.value(), "grid"});
  }
  ExperimentSpec spec = make_experiment(base, base_source, overrides);
  spec.seed = seed;
  spec.run = index % replications;
  return spec;
}

Json SweepSpec::canonical() const {
  Json grid_json = Json::object();
  for (const auto& a : grid) grid_json[a.path] = a.values;
  return Json{{"sweep", name},
              {"base", base},
              {"grid", grid_json},
              {"replications", replications},
              {"seed", seed}};
}

SweepSpec parse_sweep(const Json& doc, const std::string& source_name,
                      const std::string& base_dir) {
  const ConfigSource src(source_name);
  if (!doc.is_object()) src.fail("<top level>", "a JSON object", &doc);
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    bool known = false;
    for (const auto& k : kSweepKeys) known = known || k == it.key();
    if (!known) src.unknown_key(it.key(), it.key(), kSweepKeys);
  }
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
    try {
      s.base = Json::parse(text.str());
    } catch (const Json::parse_error& e) {
      throw ConfigError(s.base_source + ": malformed JSON: " + e.what());
    }
  } else if (base.is_object()) {
    s.base_source = source_name + " (base)";
    s.base = base;
  } else {
    src.fail("base", "an experiment file name or an inline experiment", &base);
  }
  if (!s.base.is_object()) throw ConfigError(s.base_source + ": expected a JSON object");
  if (doc.contains("grid")) {
    const Json& g = doc["grid"];
    if (!g.is_object()) src.fail("grid", "an object of dotted keys", &g);
    for (auto it = g.begin(); it != g.end(); ++it) {
      const std::string path = "grid." + it.key();
      GridAxis axis{it.key(), {}};
      if (it->is_array()) {
        axis.values.assign(it->begin(), it->end());
      } else if (it->is_object()) {
        axis.values = expand_range(*it, src, path);
      } else {
        src.fail(path, "a list of values or {\"start\", \"stop\", \"step\"}", &*it);
      }
      if (axis.values.empty()) src.fail(path, "at least one value", &*it);
      (void)parse_override(axis.path + "=0");  // rejects malformed dotted keys
      s.grid.push_back(std::move(axis));
    }
  }
  auto read_count = [&](const char* key, std::uint64_t def, std::uint64_t lo) {
    if (!doc.contains(key)) return def;
    const Json& v = doc[key];
    if (!v.is_number_integer() || v.get<std::int64_t>() < static_cast<std::int64_t>(lo))
      src.fail(key, lo ? "an integer >= 1" : "an unsigned integer", &v);
    return v.get<std::uint64_t>();
  };
  s.replications = read_count("replications", 1, 1);
  const std::uint64_t base_seed = s.base.contains("seed") && s.base["seed"].is_number_unsigned()
                                      ? s.base["seed"].get<std::uint64_t>()
                                      : 1;
  s.seed = read_count("seed", base_seed, 0);
  if (s.runs() > 100'000'000) src.fail("grid", "at most 1e8 runs in all");
  return s;
}

SweepSpec load_sweep(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot read file");
  std::stringstream text;
  text << in.rdbuf();
  Json doc;
  try {
    doc = Json::parse(text.str());
  } catch (const Json::parse_error& e) {
    throw ConfigError(path + ": malformed JSON: " + e.what());
  }
  const auto dir = std::filesystem::path(path).parent_path().string();
  return parse_sweep(doc, path, dir.empty() ? "." : dir);
}

}  // namespace gremlins::sim
