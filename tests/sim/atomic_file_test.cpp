#include "sim/atomic_file.hpp"

#include <dlfcn.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "sim/trace.hpp"

// fchmod(2) fails only on unusual file systems (some FUSE and network mounts), so this
// test program defines its own, which the library's calls reach instead of libc's: it
// fails with `fchmod_errno` when that is set and forwards to libc's otherwise.
namespace {
std::atomic<int> fchmod_errno{0};
}  // namespace

extern "C" int fchmod(int fd, mode_t mode) noexcept {
  if (const int e = fchmod_errno.load()) {
    errno = e;
    return -1;
  }
  using Fn = int (*)(int, mode_t);
  static const Fn real = reinterpret_cast<Fn>(::dlsym(RTLD_NEXT, "fchmod"));
  return real(fd, mode);
}

namespace gremlins::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Makes fchmod fail while in scope.
struct FailingChmod {
  FailingChmod() { fchmod_errno = EPERM; }
  ~FailingChmod() { fchmod_errno = 0; }
};

// Files may grow to `bytes` while in scope; a write beyond fails with EFBIG (the signal
// that would end the process is ignored).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &saved_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim = saved_;
    lim.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &lim);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit saved_{};
  void (*old_handler_)(int) = nullptr;
};

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(dir), fs::directory_iterator{}));
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gremlins_atomic_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(AtomicFile, WritesWholeContentAndLeavesNoTemporary) {
  const auto p = dir_ / "out.json";
  write_file_atomically(p.string(), "hello\n");
  EXPECT_EQ(slurp(p), "hello\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), 1);
}

TEST_F(AtomicFile, ReplacesAnExistingFile) {
  const auto p = dir_ / "out.json";
  write_file_atomically(p.string(), "first, longer content");
  write_file_atomically(p.string(), "second");
  EXPECT_EQ(slurp(p), "second");
}

TEST_F(AtomicFile, MissingDirectoryFailsWithoutCreatingAnything) {
  const auto p = dir_ / "missing" / "out.json";
  EXPECT_THROW(write_file_atomically(p.string(), "x"), std::runtime_error);
  EXPECT_FALSE(fs::exists(p));
}

TEST_F(AtomicFile, RenameOntoADirectoryFailsAndCleansUp) {
  const auto p = dir_ / "taken";
  fs::create_directories(p / "child");
  EXPECT_THROW(write_file_atomically(p.string(), "x"), std::runtime_error);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), 1);
}

TEST_F(AtomicFile, IsReadableByAllLikeAnOrdinaryOutputFile) {
  const auto p = dir_ / "out.json";
  write_file_atomically(p.string(), "x");
  EXPECT_EQ(fs::status(p).permissions(), fs::perms(0644));
}

TEST_F(AtomicFile, FailedChmodIsAnErrorNamingThePathAndLeavesNothing) {
  const auto p = dir_ / "out.json";
  FailingChmod failing;
  EXPECT_THAT(error_of([&] { write_file_atomically(p.string(), "x"); }),
              HasSubstr(p.string() + ": chmod failed: "));
  EXPECT_EQ(entries(dir_), 0u);
}

TEST_F(AtomicFile, FailedWriteIsAnErrorNamingThePathAndLeavesNothing) {
  const auto p = dir_ / "out.json";
  FileSizeLimit limit(100);
  EXPECT_THAT(error_of([&] { write_file_atomically(p.string(), std::string(1000, 'x')); }),
              HasSubstr(p.string() + ": write failed: "));
  EXPECT_EQ(entries(dir_), 0u);
}

TEST_F(AtomicFile, TempFileLivesBesideItsPathUntilCommitRenamesIt) {
  const auto p = dir_ / "out.csv";
  TempFile f(p.string());
  EXPECT_EQ(f.path(), p.string());
  EXPECT_EQ(fs::path(f.temp_path()).parent_path(), dir_);
  EXPECT_THAT(fs::path(f.temp_path()).filename().string(), ::testing::StartsWith(".out.csv.tmp-"));
  EXPECT_EQ(fs::status(f.temp_path()).permissions(), fs::perms(0644));
  f.write("a,b\n");
  f.write("");
  f.write("1,2\n");
  EXPECT_FALSE(fs::exists(p));
  f.commit();
  f.commit();  // once only: a second call does nothing
  EXPECT_EQ(slurp(p), "a,b\n1,2\n");
  EXPECT_EQ(entries(dir_), 1u);
}

TEST_F(AtomicFile, TempFileNotCommittedIsRemovedAndTheTargetKept) {
  const auto p = dir_ / "out.json";
  write_file_atomically(p.string(), "old");
  {
    TempFile f(p.string());
    f.write("new");
  }
  EXPECT_EQ(slurp(p), "old");
  EXPECT_EQ(entries(dir_), 1u);
}

TEST_F(AtomicFile, TempFileInTheWorkingDirectoryForAPlainName) {
  const auto cwd = fs::current_path();
  fs::current_path(dir_);
  {
    TempFile f("plain.txt");
    EXPECT_EQ(fs::path(f.temp_path()).parent_path(), fs::path("."));
    f.write("x");
    f.commit();
  }
  fs::current_path(cwd);
  EXPECT_EQ(slurp(dir_ / "plain.txt"), "x");
}

TEST_F(AtomicFile, TempFileFailedChmodThrowsNamingThePathAndLeavesNothing) {
  const auto p = dir_ / "out.json";
  FailingChmod failing;
  EXPECT_EQ(error_of([&] { TempFile f(p.string()); }),
            p.string() + ": chmod failed: " + std::strerror(EPERM));
  EXPECT_EQ(entries(dir_), 0u);
}

TEST_F(AtomicFile, TempFileFailedWriteIsReportedByCommitWhichRemovesIt) {
  const auto p = dir_ / "out.json";
  FileSizeLimit limit(10);
  TempFile f(p.string());
  EXPECT_NO_THROW(f.write(std::string(100, 'x')));
  EXPECT_NO_THROW(f.write("more"));
  EXPECT_EQ(error_of([&] { f.commit(); }), p.string() + ": write failed: " + std::strerror(EFBIG));
  EXPECT_EQ(entries(dir_), 0u);
}

TEST_F(AtomicFile, TraceIsWrittenBesideItsPathAndRenamedOntoItByCommit) {
  const auto p = dir_ / "run.trace";
  {
    TraceWriter w(p.string());
    w.header("phold", Json{{"lps", 2}});
    w.line(R"({"t":0.5,"ev":"x"})");
    EXPECT_FALSE(fs::exists(p));
    EXPECT_EQ(entries(dir_), 1u);  // the temporary
    w.commit();
    EXPECT_EQ(w.lines(), 2u);
  }
  EXPECT_EQ(slurp(p),
            "{\"format\":\"gremlins-trace\",\"version\":2,\"kind\":\"phold\",\"lps\":2}\n"
            "{\"t\":0.5,\"ev\":\"x\"}\n");
  EXPECT_EQ(fs::status(p).permissions(), fs::perms(0644));
  EXPECT_EQ(entries(dir_), 1u);
}

TEST_F(AtomicFile, TraceOfARunThatFailsLeavesNothing) {
  {
    TraceWriter w((dir_ / "run.trace").string());
    w.line(R"({"t":0,"ev":"x"})");
  }
  EXPECT_EQ(entries(dir_), 0u);
}

TEST_F(AtomicFile, TraceFailedChmodIsAnErrorNamingThePathAndLeavesNothing) {
  // A trace left 0600 by mkstemp would differ from every other output file.
  const auto p = dir_ / "run.trace";
  FailingChmod failing;
  EXPECT_THAT(error_of([&] { TraceWriter w(p.string()); }),
              HasSubstr(p.string() + ": chmod failed: "));
  EXPECT_EQ(entries(dir_), 0u);
}

TEST_F(AtomicFile, TraceFailedWriteIsReportedByCommitNotByTheRun) {
  const auto p = dir_ / "run.trace";
  FileSizeLimit limit(1000);
  TraceWriter w(p.string());
  const std::string line(1000, ' ');
  // Enough to fill the buffer more than once: the writes fail, the lines do not throw.
  for (int i = 0; i < 600; ++i) EXPECT_NO_THROW(w.line(line));
  EXPECT_THAT(error_of([&] { w.commit(); }), HasSubstr(p.string() + ": write failed: "));
  EXPECT_EQ(entries(dir_), 0u);
}

}  // namespace
}  // namespace gremlins::sim
