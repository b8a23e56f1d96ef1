// Running the demcheck program from a test, as a user runs it: the exit code and everything it
// printed (stdout and stderr together).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace demcheck::test {

struct CliResult {
  int exit_code;
  std::string output;
};

inline CliResult run_demcheck(const std::string& args) {
  const std::filesystem::path log =
      std::filesystem::temp_directory_path() / ("demcheck_cli_" + std::to_string(::getpid()) + ".log");
  const std::string command = std::string(DEMCHECK_CLI) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(log);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

// An empty folder of this test's own under the temporary directory.
inline std::filesystem::path fresh_test_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("demcheck_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace demcheck::test
