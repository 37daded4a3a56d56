#pragma once
// Bad input, reported once at the edge. Every message names where the value came from
// (the file, or the --set override that replaced it), the dotted key path and what was
// expected, e.g.
//   experiments/phold.json: key 'lps': expected an integer >= 1, got -3
//   experiments/phold.json (--set lps): key 'lps': expected an integer >= 1, got "x"

#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/json.hpp"

namespace gremlins::sim {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Where a configuration document came from, for error messages.
class ConfigSource {
 public:
  // `overridden` maps each replaced key path to the name of what replaced it
  // (e.g. "--set lps" or "grid lps").
  explicit ConfigSource(std::string file, std::map<std::string, std::string> overridden = {})
      : file_(std::move(file)), overridden_(std::move(overridden)) {}

  const std::string& file() const { return file_; }
  // "FILE", or "FILE (--set KEY)" when KEY, a parent or a child of it was overridden.
  std::string origin(std::string_view path) const;

  [[noreturn]] void fail(std::string_view path, std::string_view expected,
                         const Json* got = nullptr) const;
  [[noreturn]] void unknown_key(std::string_view path, std::string_view key,
                                const std::vector<std::string>& valid) const;

 private:
  std::string file_;
  std::map<std::string, std::string> overridden_;
};

// Where a piece of JSON text came from, for parse_json's messages.
struct JsonOrigin {
  JsonOrigin(std::string source, std::string path = "", std::size_t first_line = 1)
      : source(std::move(source)), path(std::move(path)), first_line(first_line) {}

  std::string source;      // "FILE", or "--set KEY" for a --set value
  std::string path;        // key path of the text's value in its document ("" = the root)
  std::size_t first_line;  // number of the text's first line in the source
};

// Parses JSON text read from user input. Unlike Json::parse, which keeps the last of
// two values given for one key in one object, a key given twice is an error:
//   exp.json: duplicate key 'alliance.tau_s' at line 9, column 5 (first at line 4, column 5)
// (the key path joined to `where.path`; array elements as "states[1]"; columns count
// bytes from 1). Malformed text: "SOURCE: malformed JSON: " and the library's message.
// Both are ConfigError.
Json parse_json(std::string_view text, const JsonOrigin& where);

// The same for text that may also be no JSON at all (a --set value that is plain text):
// std::nullopt if it does not parse. A key given twice is still a ConfigError, and a
// number beyond double's range still throws the library's out_of_range, as Json::parse
// does.
std::optional<Json> parse_json_if_valid(std::string_view text, const JsonOrigin& where);

// Longest text describe_value gives a scalar (bytes, before "...").
inline constexpr std::size_t kMaxValueText = 120;

// A value as it is quoted in messages: scalars as JSON text (strings cut after
// kMaxValueText bytes, bytes that are not UTF-8 shown as U+FFFD), arrays and objects one
// level deep with nested ones abbreviated to [...] / {...}, at most about kMaxValueText
// bytes of elements. Never recurses and never throws on the value's content.
std::string describe_value(const Json& v);

// Joins a parent key path and a key: join_path("", "a") == "a", join_path("a", "b") == "a.b".
std::string join_path(std::string_view parent, std::string_view key);

// The candidate closest to `key` by edit distance, or "" if none is plausibly meant.
std::string nearest_key(std::string_view key, const std::vector<std::string>& candidates);

}  // namespace gremlins::sim
