#include "ndrl/core/process.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "ndrl/core/error.hpp"

namespace ndrl {
namespace fs = std::filesystem;

// Sets $PATH for one test and puts the old value back.
class PathGuard {
 public:
  explicit PathGuard(const std::string& value) {
    const char* old = std::getenv("PATH");
    had_ = old != nullptr;
    if (had_) old_ = old;
    ::setenv("PATH", value.c_str(), 1);
  }
  ~PathGuard() {
    if (had_) ::setenv("PATH", old_.c_str(), 1);
    else ::unsetenv("PATH");
  }

 private:
  bool had_ = false;
  std::string old_;
};

class ProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ndrl-process-test-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ProcessTest, PassesShellSyntaxThroughVerbatim) {
  const std::string hostile = "it's; $(touch " + (dir_ / "PWNED").string() + ") `touch x` \"q\"\nnext line | & > y";
  const auto result = run_process({"printf", "%s", hostile}, true);
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.signal, 0);
  EXPECT_EQ(result.output, hostile);
  EXPECT_FALSE(fs::exists(dir_ / "PWNED"));
}

TEST_F(ProcessTest, CapturesStdoutAndStderrTogether) {
  const auto result = run_process({"/bin/sh", "-c", "echo out; echo err >&2"}, true);
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.output, "out\nerr\n");
}

TEST_F(ProcessTest, PropagatesExitStatusAndSignal) {
  EXPECT_EQ(run_process({"/bin/sh", "-c", "exit 3"}, true).exit_code, 3);
  EXPECT_EQ(run_process({"false"}).exit_code, 1);
  const auto killed = run_process({"/bin/sh", "-c", "kill -TERM $$"}, true);
  EXPECT_EQ(killed.signal, SIGTERM);
  EXPECT_EQ(killed.exit_code, 128 + SIGTERM);
}

TEST_F(ProcessTest, ReportsAMissingProgramByName) {
  try {
    run_process({"ndrl-no-such-program", "arg"});
    FAIL() << "no error for a missing program";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::failure);
    EXPECT_NE(std::string(e.what()).find("'ndrl-no-such-program'"), std::string::npos) << e.what();
  }
  const std::string missing = (dir_ / "absent").string();
  try {
    run_process({missing});
    FAIL() << "no error for a missing path";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
}

TEST_F(ProcessTest, FindsProgramsByScanningPath) {
  const fs::path bin = dir_ / "bin";
  fs::create_directories(bin);
  const fs::path tool = bin / "ndrl-test-tool";
  std::ofstream(tool) << "#!/bin/sh\necho found \"$1\"\n";
  std::ofstream(bin / "not-executable") << "#!/bin/sh\n";
  fs::permissions(tool, fs::perms::owner_all);
  fs::permissions(bin / "not-executable", fs::perms::owner_read | fs::perms::owner_write);
  fs::create_directories(bin / "a-directory");

  PathGuard path("::" + (dir_ / "none").string() + ":" + bin.string() + ":/usr/bin:/bin");
  EXPECT_EQ(find_program("ndrl-test-tool"), tool);
  EXPECT_EQ(run_process({"ndrl-test-tool", "a b"}, true).output, "found a b\n");
  EXPECT_TRUE(find_program("not-executable").empty());
  EXPECT_TRUE(find_program("a-directory").empty());
  EXPECT_TRUE(find_program("ndrl-no-such-program").empty());
  EXPECT_TRUE(find_program("").empty());
}

TEST_F(ProcessTest, NeverLooksInTheCurrentDirectoryForAnEmptyPathEntry) {
  const fs::path tool = dir_ / "ndrl-cwd-tool";
  std::ofstream(tool) << "#!/bin/sh\n";
  fs::permissions(tool, fs::perms::owner_all);
  const fs::path cwd = fs::current_path();
  fs::current_path(dir_);
  PathGuard path(":/usr/bin:/bin:");
  EXPECT_TRUE(find_program("ndrl-cwd-tool").empty());
  fs::current_path(cwd);
}

}  // namespace ndrl
