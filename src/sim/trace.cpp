#include "sim/trace.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace gremlins::sim {

TraceWriter::TraceWriter(std::string path) : path_(std::move(path)) {
  const std::filesystem::path target(path_);
  const std::filesystem::path dir =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::string leaf(".");
  leaf += target.filename().string();
  leaf += ".tmp-XXXXXX";
  const std::string tmpl = (dir / leaf).string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0)
    throw std::runtime_error(path_ + ": cannot create the trace file: " + std::strerror(errno));
  tmp_ = name.data();
  ::fchmod(fd, 0644);  // mkstemp creates 0600; a trace is an ordinary output file
  f_ = ::fdopen(fd, "w");
  if (!f_) {
    ::close(fd);
    ::unlink(tmp_.c_str());
    throw std::runtime_error(path_ + ": cannot open the trace file");
  }
  std::setvbuf(f_, nullptr, _IONBF, 0);  // lines are gathered in buf_
  buf_.reserve(kBufferBytes + 4096);
}

TraceWriter::~TraceWriter() {
  if (f_) std::fclose(f_);
  if (!committed_ && !tmp_.empty()) ::unlink(tmp_.c_str());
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
  if (!buf_.empty() && std::fwrite(buf_.data(), 1, buf_.size(), f_) != buf_.size())
    write_failed_ = true;
  buf_.clear();
}

void TraceWriter::commit() {
  if (committed_) return;
  flush_buffer();
  const bool ok = !write_failed_ && std::fflush(f_) == 0 && ::fsync(::fileno(f_)) == 0;
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!ok || !closed) {
    ::unlink(tmp_.c_str());
    throw std::runtime_error(path_ + ": writing the trace failed");
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp_.c_str());
    throw std::runtime_error(path_ + ": rename failed: " + std::strerror(err));
  }
  committed_ = true;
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
