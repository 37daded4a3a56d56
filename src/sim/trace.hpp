#pragma once
// `gremlins run FILE --trace PATH`: the run's change points as JSON lines (docs/trace.md
// defines the format). The first line names the format and its version and describes
// the run: {"format": "gremlins-trace", "version": 2, "kind": ..., ...}; every further
// line is one event {"t": seconds, "ev": name, ...}, in simulated-time order.
//
// Lines go to a temporary file beside PATH (a TempFile, sim/atomic_file.hpp), renamed
// onto PATH by commit(): a run that fails leaves no trace (and no half-written one)
// behind. A kind that has nothing to trace writes only the header. Costs nothing when no
// trace is asked for: models test a null TraceWriter pointer before formatting anything.

#include <cstddef>
#include <string>
#include <string_view>

#include "sim/atomic_file.hpp"
#include "sim/json.hpp"

namespace gremlins::sim {

inline constexpr int kTraceVersion = 2;

class TraceWriter {
 public:
  // Throws std::runtime_error naming `path` if the temporary cannot be created (or its
  // mode set).
  explicit TraceWriter(std::string path);
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  // The first line: format, version, kind, then the members of `meta`. Once.
  void header(const std::string& kind, const Json& meta);
  bool has_header() const { return header_; }
  // One event line (a complete JSON object without the newline). Lines are gathered in
  // memory and written kBufferBytes at a time (one write(2) each); a failed write is
  // reported by commit(), never by the run.
  void line(std::string_view json);
  // Flushes and renames the temporary onto the path; throws std::runtime_error naming
  // the path (and removes the temporary) if a write, the flush or the rename failed.
  void commit();
  const std::string& path() const { return file_.path(); }
  std::size_t lines() const { return lines_; }

 private:
  static constexpr std::size_t kBufferBytes = 1 << 18;
  void flush_buffer();

  TempFile file_;
  std::string buf_;
  bool header_ = false;
  std::size_t lines_ = 0;
};

// Formats a double for a trace line: shortest round-trip form (like JSON numbers); null
// for NaN and infinities.
std::string trace_number(double v);
// The same, appended to `out` without a temporary string.
void append_trace_number(std::string& out, double v);

}  // namespace gremlins::sim
