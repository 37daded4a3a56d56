#include "sim/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace gremlins::sim {
namespace {

namespace fs = std::filesystem;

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

}  // namespace
}  // namespace gremlins::sim
