// run_process: output goes to the log even when the paths are relative to the caller's folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "demcheck/core/subprocess.h"

namespace demcheck {
namespace {

namespace fs = std::filesystem;

TEST(Subprocess, RelativeWorkDirAndLogPath) {
  const fs::path base = fs::temp_directory_path() / ("demcheck_subprocess_" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base / "work");
  const fs::path previous = fs::current_path();
  fs::current_path(base);
  const ProcessResult r = run_process({"sh", "-c", "echo from-the-child; pwd"}, "work", "work/child.log", 10.0);
  fs::current_path(previous);
  ASSERT_TRUE(r.started);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.log_path, (base / "work" / "child.log").string());
  std::ifstream in(base / "work" / "child.log");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("from-the-child"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find((base / "work").string()), std::string::npos) << text.str();
  fs::remove_all(base);
}

TEST(Subprocess, MissingProgramIsNotStarted) {
  const ProcessResult r = run_process({"demcheck-no-such-program"}, ".", "/dev/null", 1.0);
  EXPECT_FALSE(r.started);
  EXPECT_EQ(find_in_path("demcheck-no-such-program"), "");
}

TEST(Subprocess, TimeoutKillsTheProcessGroup) {
  const ProcessResult r = run_process({"sh", "-c", "sleep 30"}, ".", "/dev/null", 0.3);
  EXPECT_TRUE(r.timed_out);
  EXPECT_LT(r.wall_seconds, 5.0);
}

}  // namespace
}  // namespace demcheck
