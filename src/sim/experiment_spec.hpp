#pragma once
// An experiment document: a JSON object with a "kind" and that kind's parameters, plus
// the reserved keys
//   "experiment"  name for the results (default: the file name without .json)
//   "description" free text
//   "seed"        unsigned integer, default 1
//   "run"         unsigned integer replication index, default 0
// Command-line overrides (--set dotted.key=value) are applied to the document before it
// is split, so they can reach any key, reserved or not. A value is read as JSON when it
// parses as JSON (numbers, true/false, null, arrays, objects, "quoted strings") and as a
// plain string otherwise. In a document and in a --set value alike, an object that gives
// one key twice is an error (parse_json in config_error.hpp), never "the last one wins".

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/config_error.hpp"
#include "sim/json.hpp"

namespace gremlins::sim {

struct Override {
  std::string path;
  Json value;
  std::string origin = "--set";  // what set it, for messages ("--set", "grid")
};

struct ExperimentSpec {
  std::string name;
  std::string kind;
  std::string description;
  std::uint64_t seed = 1;
  std::uint64_t run = 0;
  Json params = Json::object();  // the document less its reserved keys
  ConfigSource source{"<none>"};
};

// Parses "a.b.c=value". Throws ConfigError naming the argument, also when the key or a
// plain-string value is not UTF-8 (JSON text must be; see parse_experiment).
Override parse_override(std::string_view text);

// Sets `value` at the dotted `path` of `doc`, creating objects on the way.
void apply_override(Json& doc, const Override& o, const std::string& source_name);

// Builds a spec from document text. `source_name` is used in messages and, stripped of
// directories and ".json", as the default experiment name.
ExperimentSpec parse_experiment(std::string_view text, const std::string& source_name,
                                const std::vector<Override>& overrides = {});

// The same from an already parsed document.
ExperimentSpec make_experiment(Json doc, const std::string& source_name,
                               const std::vector<Override>& overrides = {});

// Reads and parses a file; an unreadable file is a ConfigError naming it.
ExperimentSpec load_experiment(const std::string& path,
                               const std::vector<Override>& overrides = {});

}  // namespace gremlins::sim
