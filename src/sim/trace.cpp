#include "sim/trace.hpp"

#include <charconv>
#include <cmath>
#include <utility>

namespace gremlins::sim {

TraceWriter::TraceWriter(std::string path) : file_(std::move(path)) {
  buf_.reserve(kBufferBytes + 4096);
}

void TraceWriter::header(const std::string& kind, const Json& meta) {
  if (header_) return;
  Json h = {{"format", "gremlins-trace"}, {"version", kTraceVersion}, {"kind", kind}};
  for (auto it = meta.begin(); it != meta.end(); ++it) h[it.key()] = *it;
  header_ = true;
  line(h.dump());
}

void TraceWriter::line(std::string_view json) {
  buf_.append(json);
  buf_ += '\n';
  ++lines_;
  if (buf_.size() >= kBufferBytes) flush_buffer();
}

void TraceWriter::flush_buffer() {
  file_.write(buf_);
  buf_.clear();
}

void TraceWriter::commit() {
  flush_buffer();
  file_.commit();
}

std::string trace_number(double v) {
  std::string s;
  append_trace_number(s, v);
  return s;
}

void append_trace_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace gremlins::sim
