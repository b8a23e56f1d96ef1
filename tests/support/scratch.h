// Folders, environment variables and stand-in programs of one test.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

namespace demcheck::test {

// An empty folder <temp>/demcheck-<group>-<pid>/<name> (made afresh): the tests of one process
// never share one with another process.
inline std::filesystem::path scratch_dir(const std::string& group, const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("demcheck-" + group + "-" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// Sets an environment variable for the scope of a test, restoring the previous value afterwards.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) previous_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnvironment() {
    if (previous_) ::setenv(name_, previous_->c_str(), 1);
    else ::unsetenv(name_);
  }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  const char* name_;
  std::optional<std::string> previous_;
};

// An executable shell script DIR/NAME running BODY: a stand-in for a reference program.
inline std::filesystem::path fake_program(const std::filesystem::path& dir, const std::string& name,
                                          const std::string& body) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / name;
  {
    std::ofstream out(p, std::ios::binary);
    out << "#!/bin/sh\n" << body << "\n";
  }
  std::filesystem::permissions(p, std::filesystem::perms::owner_all);
  return p;
}

}  // namespace demcheck::test
