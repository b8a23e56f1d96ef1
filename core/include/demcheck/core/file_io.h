// Writing output files so that a crash never leaves half a file behind.
#pragma once

#include <string>

namespace demcheck {

// Writes `content` to PATH.tmp, then renames it over PATH. Throws std::runtime_error on failure.
void write_file_atomically(const std::string& path, const std::string& content);

// The whole file as bytes. Throws std::runtime_error "missing output PATH" when it cannot be opened
// (a reference program's output that is not there).
std::string read_output_file(const std::string& path);

}  // namespace demcheck
