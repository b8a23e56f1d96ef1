// Writing output files so that a crash never leaves half a file behind.
#pragma once

#include <string>

namespace demcheck {

// Writes `content` to PATH.tmp, then renames it over PATH. Throws std::runtime_error on failure.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace demcheck
