#include "sim/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <utility>
#include <vector>

namespace gremlins::sim {

TempFile::TempFile(std::string path) : path_(std::move(path)) {
  const std::filesystem::path target(path_);
  const std::filesystem::path dir =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::string leaf = ".";
  leaf += target.filename().string();
  leaf += ".tmp-XXXXXX";
  const std::string tmpl = (dir / leaf).string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  fd_ = ::mkstemp(name.data());
  if (fd_ < 0) {
    throw std::runtime_error(path_ + ": cannot create temporary file: " + std::strerror(errno));
  }
  tmp_ = name.data();
  if (::fchmod(fd_, 0644) != 0) fail("chmod failed", errno);
}

TempFile::~TempFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !tmp_.empty()) ::unlink(tmp_.c_str());
}

void TempFile::fail(const char* what, int err) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(tmp_.c_str());
  tmp_.clear();
  throw std::runtime_error(path_ + ": " + what + ": " + std::strerror(err));
}

void TempFile::write(std::string_view data) {
  if (write_errno_ != 0 || fd_ < 0) return;
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd_, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      write_errno_ = errno;
      return;
    }
    done += static_cast<std::size_t>(n);
  }
}

void TempFile::commit() {
  if (committed_) return;
  if (fd_ < 0) throw std::logic_error(path_ + ": TempFile::commit after a failure");
  if (write_errno_ != 0) fail("write failed", write_errno_);
  if (::fsync(fd_) != 0) fail("fsync failed", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("close failed", errno);
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) fail("rename failed", errno);
  committed_ = true;
}

void write_file_atomically(const std::string& path, std::string_view content) {
  TempFile f(path);
  f.write(content);
  f.commit();
}

}  // namespace gremlins::sim
