#pragma once
// Output files that never appear half-written: the content goes to a temporary file in
// the same directory as the target (so the final rename cannot cross file systems), is
// flushed to disk, and is renamed over the target. On any failure the temporary is
// removed and std::runtime_error names the target path:
//   PATH: cannot create temporary file: ...   PATH: chmod failed: ...
//   PATH: write failed: ...   PATH: fsync failed: ...   PATH: close failed: ...
//   PATH: rename failed: ...

#include <string>
#include <string_view>

namespace gremlins::sim {

// A temporary ".NAME.tmp-XXXXXX" beside `path`, mode 0644 like any output file (mkstemp
// creates it 0600). Removed on destruction unless commit() renamed it onto the path.
class TempFile {
 public:
  // Creates the temporary; throws if it cannot be created or its mode cannot be set.
  explicit TempFile(std::string path);
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  // Appends `data` (retrying short and interrupted writes). Does not throw: the first
  // failure is kept, later writes are skipped, and commit() reports it, so a writer in
  // the middle of a run (the trace) needs no error handling of its own.
  void write(std::string_view data);

  // Flushes to disk and renames the temporary onto the path; throws (removing the
  // temporary) on a failed write, fsync, close or rename. A second call after success
  // does nothing; after a failure the file is spent (std::logic_error).
  void commit();

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return tmp_; }

 private:
  [[noreturn]] void fail(const char* what, int err);

  std::string path_, tmp_;
  int fd_ = -1;
  int write_errno_ = 0;
  bool committed_ = false;
};

// `content` as the whole of `path`, through a TempFile.
void write_file_atomically(const std::string& path, std::string_view content);

}  // namespace gremlins::sim
