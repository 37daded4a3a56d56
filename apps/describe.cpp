#include "describe.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace gremlins::app {

namespace {

const char* const kReserved[] = {"kind", "experiment", "description", "seed", "run"};

std::string group_heading(const std::string& path, const std::vector<sim::ParamGroup>& groups) {
  std::string h = "shared parameters, " + path + ".*";
  for (const auto& g : groups)
    if (g.path == path && !g.meaning.empty()) h += ": " + g.meaning;
  return h;
}

sim::Json param_json(const sim::ParamInfo& p) {
  sim::Json j = sim::Json::object();
  j["key"] = p.path;
  j["type"] = p.type;
  j["unit"] = p.unit;
  j["default"] = p.default_value;
  j["range"] = p.constraint;
  j["doc"] = p.meaning;
  j["own"] = p.group.empty();
  j["group"] = p.group.empty() ? sim::Json(nullptr) : sim::Json(p.group);
  return j;
}

// The metrics with their meaning, and whether each is categorical (ids, outcomes, names)
// where the kind says so: the field is left out while ExperimentKind declares no
// categorical_metrics().
template <class Kind>
sim::Json metrics_json(const Kind& kind) {
  sim::Json out = sim::Json::array();
  for (const auto& [m, meaning] : kind.metric_docs())
    out.push_back({{"name", m}, {"doc", meaning}});
  if constexpr (requires { kind.categorical_metrics(); }) {
    const std::vector<std::string> cat = kind.categorical_metrics();
    for (auto& m : out)
      m["categorical"] =
          std::find(cat.begin(), cat.end(), m["name"].get<std::string>()) != cat.end();
  }
  return out;
}

void kind_json(const sim::ExperimentKind& kind, std::ostream& out) {
  sim::Json doc = sim::Json::object();
  doc["kind"] = kind.name();
  doc["summary"] = kind.summary();
  doc["reserved"] = sim::Json::array();
  for (const char* r : kReserved) doc["reserved"].push_back(r);
  doc["params"] = sim::Json::array();
  for (const auto& p : sim::own_keys_first(kind.params())) doc["params"].push_back(param_json(p));
  doc["groups"] = sim::Json::array();
  for (const auto& g : kind.param_groups())
    doc["groups"].push_back({{"path", g.path}, {"doc", g.meaning}});
  doc["metrics"] = metrics_json(kind);
  out << doc.dump(2) << "\n";
}

}  // namespace

void describe_kinds(const sim::Registry& reg, bool json, std::ostream& out) {
  if (json) {
    sim::Json kinds = sim::Json::array();
    for (const auto& n : reg.names())
      kinds.push_back({{"kind", n}, {"summary", reg.find(n)->summary()}});
    out << sim::Json{{"kinds", kinds}}.dump(2) << "\n";
    return;
  }
  out << "experiment kinds:\n";
  for (const auto& n : reg.names()) out << "  " << n << "  " << reg.find(n)->summary() << "\n";
}

void describe_kind(const sim::ExperimentKind& kind, bool json, std::ostream& out) {
  if (json) return kind_json(kind, out);
  out << "kind \"" << kind.name() << "\": " << kind.summary() << "\n"
      << "reserved keys: kind, experiment, description, seed (default 1), run (default 0)\n";
  const auto groups = kind.param_groups();
  std::string heading;
  bool first = true;
  for (const auto& p : sim::own_keys_first(kind.params())) {
    const std::string h = p.group.empty() ? "own parameters:" : group_heading(p.group, groups);
    if (first || h != heading) out << h << "\n";
    heading = h;
    first = false;
    out << "  " << p.path << "  (" << p.type;
    if (!p.unit.empty()) out << ", unit " << p.unit;
    if (!p.default_value.is_null()) out << ", default " << p.default_value.dump();
    if (!p.constraint.empty()) out << ", " << p.constraint;
    out << ")\n      " << p.meaning << "\n";
  }
  const auto metrics = kind.metric_docs();
  if (!metrics.empty()) out << "metrics:\n";
  for (const auto& [m, meaning] : metrics) out << "  " << m << "\n      " << meaning << "\n";
}

}  // namespace gremlins::app
