#include "sim/experiment_spec.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace gremlins::sim {

namespace {

std::vector<std::string> split_path(std::string_view path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = path.find('.', start);
    parts.emplace_back(path.substr(start, dot == std::string_view::npos ? dot : dot - start));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return parts;
}

// True if `s` is well-formed UTF-8 (no overlong forms, surrogates or values > U+10FFFF).
bool is_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    unsigned lo = 0x80, hi = 0xBF;
    if (c < 0x80) {
      ++i;
      continue;
    } else if (c >= 0xC2 && c <= 0xDF) {
      n = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 2;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 3;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      return false;
    }
    for (std::size_t k = 1; k <= n; ++k) {
      if (i + k >= s.size()) return false;
      const auto b = static_cast<unsigned char>(s[i + k]);
      if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xBF)) return false;
    }
    i += n + 1;
  }
  return true;
}

std::uint64_t read_unsigned(const Json& doc, const char* key, std::uint64_t def,
                            const ConfigSource& src) {
  const auto it = doc.find(key);
  if (it == doc.end()) return def;
  if (it->is_number_unsigned()) return it->get<std::uint64_t>();
  if (it->is_number_integer() && it->get<std::int64_t>() >= 0) return it->get<std::uint64_t>();
  src.fail(key, "an unsigned integer", &*it);
}

std::string read_string(const Json& doc, const char* key, std::string def,
                        const ConfigSource& src) {
  const auto it = doc.find(key);
  if (it == doc.end()) return def;
  if (!it->is_string() || it->get<std::string>().empty()) src.fail(key, "a non-empty string", &*it);
  return it->get<std::string>();
}

}  // namespace

Override parse_override(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw ConfigError("--set " + std::string(text) + ": expected dotted.key=value");
  }
  Override o;
  o.path = std::string(text.substr(0, eq));
  for (const auto& part : split_path(o.path)) {
    if (part.empty()) throw ConfigError("--set " + std::string(text) + ": empty key in path");
  }
  const std::string value(text.substr(eq + 1));
  // Keys and plain-string values must be UTF-8 like any JSON text (a file with other
  // bytes is already rejected by the parser), or every later message and result would
  // fail to serialise them.
  if (!is_utf8(o.path)) {
    throw ConfigError("--set " + describe_value(Json(o.path)) + ": expected UTF-8 text");
  }
  std::optional<Json> json;
  try {
    json = parse_json_if_valid(value, {"--set " + o.path, o.path});
  } catch (const Json::exception& e) {  // a number beyond double's range still throws
    throw ConfigError("--set " + o.path + ": expected a JSON value or plain text, got " +
                      describe_value(Json(is_utf8(value) ? value : std::string("?"))) + " (" +
                      e.what() + ")");
  }
  if (json) {
    o.value = std::move(*json);
  } else {
    if (!is_utf8(value)) {
      throw ConfigError("--set " + o.path + ": expected UTF-8 text, got " +
                        describe_value(Json(value)));
    }
    o.value = value;
  }
  return o;
}

void apply_override(Json& doc, const Override& o, const std::string& source_name) {
  Json* node = &doc;
  const auto parts = split_path(o.path);
  std::string walked;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    walked = join_path(walked, parts[i]);
    Json& next = (*node)[parts[i]];
    if (next.is_null()) next = Json::object();
    if (!next.is_object()) {
      throw ConfigError(source_name + " (" + o.origin + " " + o.path + "): key '" + walked +
                        "' is not an object, so '" + o.path + "' cannot be set");
    }
    node = &next;
  }
  (*node)[parts.back()] = o.value;
}

ExperimentSpec parse_experiment(std::string_view text, const std::string& source_name,
                                const std::vector<Override>& overrides) {
  return make_experiment(parse_json(text, {source_name}), source_name, overrides);
}

ExperimentSpec make_experiment(Json doc, const std::string& source_name,
                               const std::vector<Override>& overrides) {
  if (!doc.is_object()) {
    throw ConfigError(source_name + ": expected a JSON object at the top level, got " +
                      std::string(doc.type_name()));
  }
  std::map<std::string, std::string> overridden;
  for (const auto& o : overrides) {
    apply_override(doc, o, source_name);
    overridden[o.path] = o.origin + " " + o.path;
  }
  ExperimentSpec spec;
  spec.source = ConfigSource(source_name, overridden);
  const auto kind = doc.find("kind");
  if (kind == doc.end()) spec.source.fail("kind", "a string naming the experiment kind");
  if (!kind->is_string()) spec.source.fail("kind", "a string naming the experiment kind", &*kind);
  spec.kind = kind->get<std::string>();
  spec.name = read_string(doc, "experiment", std::filesystem::path(source_name).stem().string(),
                          spec.source);
  spec.description = read_string(doc, "description", "", spec.source);
  spec.seed = read_unsigned(doc, "seed", 1, spec.source);
  spec.run = read_unsigned(doc, "run", 0, spec.source);
  for (const char* reserved : {"kind", "experiment", "description", "seed", "run"}) {
    doc.erase(reserved);
  }
  spec.params = std::move(doc);
  return spec;
}

ExperimentSpec load_experiment(const std::string& path, const std::vector<Override>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot read file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": error while reading file");
  return parse_experiment(text.str(), path, overrides);
}

}  // namespace gremlins::sim
