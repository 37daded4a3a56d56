#include "sim/config_error.hpp"

#include <algorithm>
#include <numeric>

namespace gremlins::sim {

std::string join_path(std::string_view parent, std::string_view key) {
  if (parent.empty()) return std::string(key);
  std::string out(parent);
  out += '.';
  out += key;
  return out;
}

std::string ConfigSource::origin(std::string_view path) const {
  for (const auto& [o, label] : overridden_) {
    const bool same = path == o;
    const bool parent =
        path.size() > o.size() && path.substr(0, o.size()) == o && path[o.size()] == '.';
    const bool child = o.size() > path.size() &&
                       std::string_view(o).substr(0, path.size()) == path && o[path.size()] == '.';
    if (same || parent || child) return file_ + " (" + label + ")";
  }
  return file_;
}

namespace {

// A scalar as JSON text; bytes that are not UTF-8 become U+FFFD instead of throwing.
std::string dump_scalar(const Json& v) {
  return v.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string shorten(std::string text) {
  if (text.size() <= kMaxValueText) return text;
  text.resize(kMaxValueText);
  // Do not end inside a multi-byte UTF-8 sequence.
  while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80) text.pop_back();
  if (!text.empty() && (static_cast<unsigned char>(text.back()) & 0x80)) text.pop_back();
  return text + "...";
}

}  // namespace

std::string describe_value(const Json& v) {
  if (!v.is_structured()) return shorten(dump_scalar(v));
  // One level only: nested arrays and objects are shown as [...] and {...}, so neither
  // the depth nor the size of the value bounds the cost or the length of the message.
  const bool array = v.is_array();
  std::string out(array ? "[" : "{");
  std::size_t shown = 0;
  for (auto it = v.begin(); it != v.end(); ++it) {
    if (out.size() > kMaxValueText) break;
    if (shown++) out += ",";
    if (!array) out += dump_scalar(Json(it.key())) + ":";
    out += it->is_array() ? "[...]" : it->is_object() ? "{...}" : shorten(dump_scalar(*it));
  }
  if (shown < v.size()) out += ",... (" + std::to_string(v.size()) + " in all)";
  return out + (array ? "]" : "}");
}

void ConfigSource::fail(std::string_view path, std::string_view expected, const Json* got) const {
  std::string msg =
      origin(path) + ": key '" + std::string(path) + "': expected " + std::string(expected);
  msg += got ? ", got " + describe_value(*got) : ", but it is missing";
  throw ConfigError(msg);
}

void ConfigSource::unknown_key(std::string_view path, std::string_view key,
                               const std::vector<std::string>& valid) const {
  std::string msg = origin(path) + ": unknown key '" + std::string(path) + "'";
  const std::string near = nearest_key(key, valid);
  if (!near.empty()) msg += ": did you mean '" + near + "'?";
  if (!valid.empty()) {
    msg += " (valid keys here: ";
    for (std::size_t i = 0; i < valid.size(); ++i) msg += (i ? ", " : "") + valid[i];
    msg += ")";
  }
  throw ConfigError(msg);
}

namespace {
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string nearest_key(std::string_view key, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, key.size() / 3) + 1;
  for (const auto& c : candidates) {
    // A key missing only its unit suffix ("rate" for "rate_hz") is as good as a typo.
    const bool prefix = key.size() >= 3 && std::string_view(c).substr(0, key.size()) == key;
    const std::size_t d = prefix ? 1 : edit_distance(key, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

}  // namespace gremlins::sim
