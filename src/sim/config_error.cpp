#include "sim/config_error.hpp"

#include <algorithm>
#include <cstddef>
#include <functional>
#include <iterator>
#include <numeric>
#include <utility>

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

// The text's characters for the parser, recording in *read how far it has read, so the
// parser's callback knows where in the text a key ends.
class TrackedChars {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  TrackedChars(const char* p, const char** read) : p_(p), read_(read) {}
  reference operator*() const { return *p_; }
  TrackedChars& operator++() {
    *read_ = ++p_;
    return *this;
  }
  TrackedChars operator++(int) {
    TrackedChars before = *this;
    ++*this;
    return before;
  }
  bool operator==(const TrackedChars& o) const { return p_ == o.p_; }
  bool operator!=(const TrackedChars& o) const { return p_ != o.p_; }

 private:
  const char* p_;
  const char** read_;
};

// The parser callback: for every open object the keys seen so far and where they start,
// for every open array the number of elements done, so a key given twice is reported
// with its key path and both places.
class DuplicateKeyCheck {
 public:
  DuplicateKeyCheck(std::string_view text, const JsonOrigin& where, const char** read)
      : text_(text), where_(where), read_(read) {}

  bool operator()(int /*depth*/, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        open(event == Json::parse_event_t::object_start);
        break;
      case Json::parse_event_t::key:
        key(parsed.get_ref<const std::string&>());
        break;
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        --depth_;
        element_done();
        break;
      case Json::parse_event_t::value:
        element_done();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool object = false;
    std::size_t elements = 0;                               // arrays: elements done
    std::vector<std::pair<std::string, std::size_t>> keys;  // objects: key, offset of its '"'
  };

  void open(bool object) {
    if (depth_ == frames_.size()) frames_.emplace_back();
    Frame& f = frames_[depth_++];
    f.object = object;
    f.elements = 0;
    f.keys.clear();
  }

  void element_done() {
    if (depth_ > 0 && !frames_[depth_ - 1].object) ++frames_[depth_ - 1].elements;
  }

  void key(const std::string& k) {
    // The parser has just read the key's closing quote; its opening one is the first
    // quote before it that no backslash escapes.
    const std::size_t close = static_cast<std::size_t>(*read_ - text_.data()) - 1;
    std::size_t start = close;
    while (start > 0) {
      --start;
      if (text_[start] != '"') continue;
      std::size_t slashes = 0;
      while (slashes < start && text_[start - 1 - slashes] == '\\') ++slashes;
      if (slashes % 2 == 0) break;
    }
    auto& keys = frames_[depth_ - 1].keys;
    for (const auto& [seen, at] : keys) {
      if (seen == k) duplicate(k, at, start);
    }
    keys.emplace_back(k, start);
  }

  // "line L, column C" of a byte offset into the text.
  std::string place(std::size_t offset) const {
    const std::string_view before = text_.substr(0, offset);
    const std::size_t lines =
        static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t nl = before.rfind('\n');
    const std::size_t column = nl == std::string_view::npos ? offset + 1 : offset - nl;
    return "line " + std::to_string(where_.first_line + lines) + ", column " +
           std::to_string(column);
  }

  [[noreturn]] void duplicate(const std::string& k, std::size_t first, std::size_t again) const {
    // Appended in place: the path is as long as the nesting is deep.
    std::string path = where_.path;
    const auto add_key = [&path](const std::string& key) {
      if (!path.empty()) path += '.';
      path += key;
    };
    for (std::size_t i = 0; i + 1 < depth_; ++i) {
      const Frame& f = frames_[i];
      if (f.object) {
        add_key(f.keys.back().first);
      } else {
        path += '[';
        path += std::to_string(f.elements);
        path += ']';
      }
    }
    add_key(k);
    throw ConfigError(where_.source + ": duplicate key '" + path + "' at " + place(again) +
                      " (first at " + place(first) + ")");
  }

  std::string_view text_;
  const JsonOrigin& where_;
  const char** read_;
  std::vector<Frame> frames_;  // frames_[0, depth_) are the open objects and arrays
  std::size_t depth_ = 0;
};

Json parse_checked(std::string_view text, const JsonOrigin& where, bool allow_exceptions) {
  const char* read = text.data();
  DuplicateKeyCheck check(text, where, &read);
  return Json::parse(TrackedChars(text.data(), &read),
                     TrackedChars(text.data() + text.size(), &read), std::ref(check),
                     allow_exceptions);
}

}  // namespace

Json parse_json(std::string_view text, const JsonOrigin& where) {
  try {
    return parse_checked(text, where, /*allow_exceptions=*/true);
  } catch (const Json::exception& e) {  // parse_error, or out_of_range for a huge number
    throw ConfigError(where.source + ": malformed JSON: " + e.what());
  }
}

std::optional<Json> parse_json_if_valid(std::string_view text, const JsonOrigin& where) {
  Json j = parse_checked(text, where, /*allow_exceptions=*/false);
  if (j.is_discarded()) return std::nullopt;
  return j;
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
