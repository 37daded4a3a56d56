// The "arms" of a sweep file (sim/sweep_spec.hpp): their parsing, and the numbering of
// points and runs, which with arms is one block of runs per arm.

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/experiment_spec.hpp"
#include "sim/sweep_parse.hpp"
#include "sim/sweep_spec.hpp"

namespace gremlins::sim {

namespace {

constexpr std::size_t kMaxArms = 1000;

const std::vector<std::string> kArmKeys{"name", "set", "grid", "replications", "replications_by"};

using sweep_parse::KeyAt;
using sweep_parse::nested;

// Rejects a key that is also (or holds, or sits inside) an earlier key of the grid or the
// arm: applied in turn to the base, one would overwrite the other.
void check_clash(const KeyAt& k, const std::vector<KeyAt>& earlier, const ConfigSource& src,
                 const Json& value) {
  for (const auto& e : earlier) {
    if (k.key == e.key) {
      const bool top = e.path.compare(0, 5, "grid.") == 0;
      src.fail(k.path,
               top ? "a key that is not also in the top-level grid"
                   : "a key that is not also in the arm's grid",
               &value);
    }
    if (nested(k.key, e.key) || nested(e.key, k.key)) {
      std::string expected = "a key that neither holds nor is inside '";
      expected += e.path;
      expected += "' (one would overwrite the other)";
      src.fail(k.path, expected, &value);
    }
  }
}

SweepArm parse_arm(const Json& a, const std::string& path, const ConfigSource& src,
                   const SweepSpec& s) {
  if (!a.is_object())
    src.fail(path, "an object {\"name\", \"set\", \"grid\", \"replications\"}", &a);
  sweep_parse::reject_unknown(a, kArmKeys, src, path);
  SweepArm arm;
  const std::string name_path = path + ".name";
  if (!a.contains("name") || !a["name"].is_string() || a["name"].get<std::string>().empty())
    src.fail(name_path, "a non-empty string", a.contains("name") ? &a["name"] : nullptr);
  arm.name = a["name"].get<std::string>();
  for (std::size_t k = 0; k < s.arms.size(); ++k) {
    if (s.arms[k].name == arm.name) {
      std::string expected = "a name no other arm has (arms[";
      expected += std::to_string(k);
      expected += "] has it too)";
      src.fail(name_path, expected, &a["name"]);
    }
  }
  arm.replications = s.replications;
  if (a.contains("replications")) {
    const Json& r = a["replications"];
    if (!r.is_number_unsigned() || r.get<std::uint64_t>() < 1)
      src.fail(path + ".replications", "an integer >= 1", &r);
    arm.replications = r.get<std::uint64_t>();
  }
  if (a.contains("grid")) arm.grid = sweep_parse::parse_grid_axes(a["grid"], src, path + ".grid");
  if (a.contains("set")) {
    const Json& set = a["set"];
    if (!set.is_object()) src.fail(path + ".set", "an object of dotted keys and values", &set);
    for (auto it = set.begin(); it != set.end(); ++it) {
      (void)parse_override(it.key() + "=0");  // rejects malformed dotted keys
    }
    arm.set = set;
  }
  // Every key once among the grid, the arm's grid and the arm's set.
  std::vector<KeyAt> keys;
  for (const auto& g : s.grid) keys.push_back({g.path, "grid." + g.path, {}});
  for (const auto& g : arm.grid) {
    const KeyAt k{g.path, path + ".grid." + g.path, {}};
    check_clash(k, keys, src, a["grid"][g.path]);
    keys.push_back(k);
  }
  for (auto it = arm.set.begin(); it != arm.set.end(); ++it) {
    const KeyAt k{it.key(), path + ".set." + it.key(), {}};
    check_clash(k, keys, src, it.value());
    keys.push_back(k);
  }
  return arm;
}

}  // namespace

std::optional<std::uint64_t> sweep_parse::grid_size_within(const std::vector<GridAxis>& axes,
                                                           std::uint64_t limit) {
  std::uint64_t n = 1;
  for (const auto& a : axes) {
    const auto m = mul_within(n, a.values.size(), limit);
    if (!m) return std::nullopt;
    n = *m;
  }
  return n;
}

void sweep_parse::parse_arms(const Json& doc, const ConfigSource& src, std::uint64_t grid_points,
                             SweepSpec& s) {
  if (!doc.contains("arms")) return;
  for (const char* k : {"design", "ranges"}) {
    if (doc.contains(k)) {
      std::string expected = "no \"";
      expected += k;
      expected += "\" in a sweep with \"arms\" (arms crossed with a design are not supported)";
      src.fail(k, expected, &doc[k]);
    }
  }
  const Json& arms = doc["arms"];
  if (!arms.is_array() || arms.empty())
    src.fail("arms", "a non-empty list of arms {\"name\", \"set\", \"grid\", \"replications\"}",
             &arms);
  if (arms.size() > kMaxArms) {
    const Json got = arms.size();
    src.fail("arms", "at most 1000 arms", &got);
  }
  std::uint64_t runs = 0;
  for (std::size_t i = 0; i < arms.size(); ++i) {
    std::string path = "arms[";
    path += std::to_string(i);
    path += "]";
    SweepArm arm = parse_arm(arms[i], path, src, s);
    const auto arm_points = grid_size_within(arm.grid, kMaxRuns);
    const auto points = arm_points ? mul_within(grid_points, *arm_points, kMaxRuns) : std::nullopt;
    const auto arm_runs = points ? mul_within(*points, arm.replications, kMaxRuns) : std::nullopt;
    if (!arm_runs || *arm_runs > kMaxRuns - runs) {
      const Json got = arms[i];
      src.fail(path, "at most 1e8 runs in all (over every arm: points x replications)", &got);
    }
    runs += *arm_runs;
    s.arms.push_back(std::move(arm));
  }
}

std::size_t SweepArm::grid_points() const {
  std::size_t n = 1;
  for (const auto& a : grid) n *= a.values.size();
  return n;
}

std::size_t SweepSpec::points() const {
  if (arms.empty()) return grid_points() * design_rows();
  std::size_t n = 0;
  for (const auto& a : arms) n += grid_points() * a.grid_points();
  return n;
}

std::size_t SweepSpec::runs() const {
  if (!run_offsets.empty()) return run_offsets.back();
  if (arms.empty()) return points() * replications;
  std::size_t n = 0;
  for (const auto& a : arms) n += grid_points() * a.grid_points() * a.replications;
  return n;
}

SweepSpec::ArmBlock SweepSpec::arm_block(std::size_t i, bool of_run) const {
  ArmBlock b{0, 0, 0};
  for (const std::size_t g = grid_points(); b.arm < arms.size(); ++b.arm) {
    const std::size_t n = g * arms[b.arm].grid_points(), reps = arms[b.arm].replications;
    if (i < (of_run ? b.first_run + n * reps : b.first_point + n)) return b;
    b.first_point += n;
    b.first_run += n * reps;
  }
  throw std::out_of_range(of_run ? "sweep run beyond the last arm"
                                 : "sweep point beyond the last arm");
}

const SweepArm* SweepSpec::arm_of_point(std::size_t p) const {
  return arms.empty() ? nullptr : &arms[arm_block(p, false).arm];
}

std::size_t SweepSpec::replications_of_point(std::size_t p) const {
  if (!run_offsets.empty()) return run_offsets.at(p + 1) - run_offsets[p];
  return arms.empty() ? replications : arms[arm_block(p, false).arm].replications;
}

std::size_t SweepSpec::run_of_point(std::size_t p, std::size_t r) const {
  if (!run_offsets.empty()) return run_offsets.at(p) + r;
  if (arms.empty()) return p * replications + r;
  const ArmBlock b = arm_block(p, false);
  return b.first_run + (p - b.first_point) * arms[b.arm].replications + r;
}

std::size_t SweepSpec::point_of_run(std::size_t index) const {
  if (!run_offsets.empty()) {
    if (index >= run_offsets.back()) throw std::out_of_range("sweep run beyond the last point");
    const auto it = std::upper_bound(run_offsets.begin(), run_offsets.end(), index);
    return static_cast<std::size_t>(it - run_offsets.begin()) - 1;
  }
  if (arms.empty()) return index / replications;
  const ArmBlock b = arm_block(index, true);
  return b.first_point + (index - b.first_run) / arms[b.arm].replications;
}

std::size_t SweepSpec::replication_of_run(std::size_t index) const {
  if (!run_offsets.empty()) return index - run_offsets[point_of_run(index)];
  if (arms.empty()) return index % replications;
  const ArmBlock b = arm_block(index, true);
  return (index - b.first_run) % arms[b.arm].replications;
}

Json SweepSpec::arm_point(std::size_t p) const {
  const ArmBlock b = arm_block(p, false);
  const SweepArm& arm = arms[b.arm];
  const std::size_t local = p - b.first_point, n = arm.grid_points();
  Json out = grid_point(local / n);
  sweep_parse::put_grid_point(arm.grid, local % n, out);
  for (auto it = arm.set.begin(); it != arm.set.end(); ++it) out[it.key()] = it.value();
  return out;
}

Json SweepSpec::arms_json() const {
  Json out = Json::array();
  for (const auto& a : arms) {
    Json arm{{"name", a.name},
             {"set", a.set},
             {"grid", sweep_parse::grid_json(a.grid)},
             {"replications", a.replications}};
    if (!a.replications_by.empty())
      arm["replications_by"] = sweep_parse::replications_by_json(a.replications_by);
    out.push_back(std::move(arm));
  }
  return out;
}

}  // namespace gremlins::sim
