#pragma once
// `gremlins run FILE --trace PATH`: the run's change points as JSON lines (docs/trace.md
// defines the format). The first line names the format and its version and describes
// the run: {"format": "gremlins-trace", "version": 2, "kind": ..., ...}; every further
// line is one event {"t": seconds, "ev": name, ...}, in simulated-time order.
//
// Lines go to a temporary file beside PATH, renamed onto PATH by commit(): a run that
// fails leaves no trace (and no half-written one) behind. A kind that has nothing to
// trace writes only the header. Costs nothing when no trace is asked for: models test a
// null TraceWriter pointer before formatting anything.

#include <cstdio>
#include <string>
#include <string_view>

#include "sim/json.hpp"

namespace gremlins::sim {

inline constexpr int kTraceVersion = 2;

class TraceWriter {
 public:
  // Throws std::runtime_error naming `path` if the temporary cannot be created.
  explicit TraceWriter(std::string path);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  // The first line: format, version, kind, then the members of `meta`. Once.
  void header(const std::string& kind, const Json& meta);
  bool has_header() const { return header_; }
  // One event line (a complete JSON object without the newline).
  void line(std::string_view json);
  // Flushes and renames the temporary onto the path.
  void commit();
  const std::string& path() const { return path_; }
  std::size_t lines() const { return lines_; }

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
  bool header_ = false;
  bool committed_ = false;
  std::size_t lines_ = 0;
};

// Formats a double for a trace line: shortest round-trip form (like JSON numbers).
std::string trace_number(double v);

}  // namespace gremlins::sim
