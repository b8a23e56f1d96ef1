// Reading a file the test wrote or the source tree holds, whole.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace demcheck::test {

// The file's bytes ("" if it cannot be opened).
inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace demcheck::test
