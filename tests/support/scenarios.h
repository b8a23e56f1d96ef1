// Scenario files as text, for the tests that parse or run a small scenario: the minimal scenarios
// by name, and ScenarioText, which derives another file from one of them by changing a key, e.g.
//   ScenarioText(kSphereOnPlate).set("run.dt", "2e-5").add("run.record_every", "5").str()
// An edit that does not find what it names is a test failure (the text stays unchanged).
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace demcheck::test {

// The smallest valid file: a sphere dropped onto a plate (test 3's setting), Hooke and Hertz.
// Lines: 1 [test], 4 [run], 6 dt, 9 [materials.bead], 12 restitution, 14 [bodies.ball], 17 radius,
// 18 mass, 19 position, 20 velocity, 22 [bodies.floor], 26 normal (the last line).
inline constexpr std::string_view kSphereOnPlate = R"([test]
name = "normal_impact"

[run]
models = ["hooke", "hertz"]
dt = 1e-5
duration = 0.1

[materials.bead]
young = 0.5e6
poisson = 0.3
restitution = 0.5

[bodies.ball]
shape = "sphere"
material = "bead"
radius = 0.5
mass = 1.0
position = [0, 0, 0.6]
velocity = [0, 0, -1]

[bodies.floor]
shape = "plate"
material = "bead"
position = [0, 0, 0]
normal = [0, 0, 1]
)";

// A short run of two spheres meeting head on: Hertz, e = 0.5, 1 m/s each, already 5 mm from
// touching. Lines: 1 empty, 2 [test], 5 [run], 7 dt, 10 [materials.bead], 13 restitution,
// 15 [bodies.left], 23 [bodies.right], 26 its radius.
inline constexpr std::string_view kSpheresHeadOn = R"(
[test]
name = "normal_impact"

[run]
models = ["hertz"]
dt = 2e-5
duration = 0.04

[materials.bead]
young = 0.5e6
poisson = 0.3
restitution = 0.5

[bodies.left]
shape = "sphere"
material = "bead"
radius = 0.5
mass = 1.0
position = [0, 0, -0.5025]
velocity = [0, 0, 1.0]

[bodies.right]
shape = "sphere"
material = "bead"
radius = 0.5
mass = 1.0
position = [0, 0, 0.5025]
velocity = [0, 0, -1.0]
)";

// A settling bed: 40 glass beads of a seeded [cloud] above a plate, Hertz, stopping once at rest.
// Lines: 1 [test], 5 [run], 10 [stop], 14 [materials.glass], 19 [bodies.floor], 25 [cloud],
// 26 count, 27 material, 31 radius_cutoff, 33 hi.
inline constexpr std::string_view kSettlingBed = R"([test]
name = "settling"
case = "bed"

[run]
models = ["hertz"]
dt = 1e-6
duration = 0.5

[stop]
kinetic_energy = 1e-9
min_time = 0.01

[materials.glass]
young = 70e6
poisson = 0.24
restitution = 0.97

[bodies.floor]
shape = "plate"
material = "glass"
position = [0, 0, 0]
normal = [0, 0, 1]

[cloud]
count = 40
material = "glass"
density = 2500
mean_radius = 0.5e-3
radius_std = 0.05e-3
radius_cutoff = 0.1e-3
lo = [0, 0, 0]
hi = [4e-3, 4e-3, 8e-3]
seed = 7
)";

// A scenario text and edits of it. Keys are dotted paths, "run.dt" or "bodies.ball.radius": the
// table ([run], [bodies.ball]) and the key written as `key = value` on a line of its own in it.
class ScenarioText {
 public:
  explicit ScenarioText(std::string_view text) : text_(text) {}

  // The value of KEY replaced (VALUE as TOML text); the line keeps its number.
  ScenarioText& set(std::string_view key, std::string_view value) {
    const std::size_t line = key_line(key);
    if (line != npos) lines_[line] = std::string(leaf(key)) + " = " + std::string(value);
    return join();
  }

  // `KEY = VALUE` added as the last key of KEY's table (the lines after it move down by one).
  ScenarioText& add(std::string_view key, std::string_view value) {
    split();
    const std::string table(parent(key));
    std::size_t header = npos;
    for (std::size_t k = 0; k < lines_.size(); ++k)
      if (lines_[k] == "[" + table + "]") header = k;
    if (header == npos) {
      ADD_FAILURE() << "no table [" << table << "] for " << key << " in:\n" << text_;
      return *this;
    }
    std::size_t end = header + 1;
    while (end < lines_.size() && !lines_[end].empty() && lines_[end].front() != '[') ++end;
    lines_.insert(lines_.begin() + static_cast<std::ptrdiff_t>(end),
                  std::string(leaf(key)) + " = " + std::string(value));
    return join();
  }

  // KEY's line removed (the lines after it move up by one).
  ScenarioText& remove(std::string_view key) {
    const std::size_t line = key_line(key);
    if (line != npos) lines_.erase(lines_.begin() + static_cast<std::ptrdiff_t>(line));
    return join();
  }

  // One exact piece of text replaced; it must occur exactly once.
  ScenarioText& replace(std::string_view from, std::string_view to) {
    const std::size_t at = text_.find(from);
    if (at == std::string::npos) {
      ADD_FAILURE() << "not in the document: " << from;
      return *this;
    }
    if (text_.find(from, at + 1) != std::string::npos) {
      ADD_FAILURE() << "ambiguous: " << from;
      return *this;
    }
    text_.replace(at, from.size(), to);
    return *this;
  }

  // TEXT added at the end.
  ScenarioText& append(std::string_view text) {
    text_ += text;
    return *this;
  }

  const std::string& str() const { return text_; }
  operator const std::string&() const { return text_; }  // NOLINT: stands where the text is expected

 private:
  static constexpr std::size_t npos = std::string::npos;

  static std::string_view parent(std::string_view key) {
    const std::size_t dot = key.rfind('.');
    return dot == npos ? std::string_view() : key.substr(0, dot);
  }
  static std::string_view leaf(std::string_view key) {
    const std::size_t dot = key.rfind('.');
    return dot == npos ? key : key.substr(dot + 1);
  }

  void split() {
    lines_.clear();
    std::size_t start = 0;
    for (std::size_t end; (end = text_.find('\n', start)) != npos; start = end + 1)
      lines_.push_back(text_.substr(start, end - start));
    lines_.push_back(text_.substr(start));  // after the last newline: "" when the text ends with one
  }

  ScenarioText& join() {
    std::string text;
    for (std::size_t k = 0; k < lines_.size(); ++k) text += (k == 0 ? "" : "\n") + lines_[k];
    text_ = text;
    return *this;
  }

  // The line of KEY (split() first), or npos with a test failure when it is not there exactly once.
  std::size_t key_line(std::string_view key) {
    split();
    const std::string table(parent(key)), prefix = std::string(leaf(key)) + " =";
    std::string current;
    std::size_t found = npos;
    int matches = 0;
    for (std::size_t k = 0; k < lines_.size(); ++k) {
      const std::string& line = lines_[k];
      if (!line.empty() && line.front() == '[') current = line.substr(1, line.find(']') - 1);
      else if (current == table && line.rfind(prefix, 0) == 0) {
        found = k;
        ++matches;
      }
    }
    if (matches != 1) {
      ADD_FAILURE() << key << " is in the document " << matches << " times, not once:\n" << text_;
      return npos;
    }
    return found;
  }

  std::string text_;
  std::vector<std::string> lines_;
};

}  // namespace demcheck::test
