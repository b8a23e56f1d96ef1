// Readers of LAMMPS text dumps: `dump custom` (per atom) and `dump local` (per sphere pair).
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "demcheck/lammps/lammps.h"

namespace demcheck::lammps {

namespace {

// The text split into lines without copying (a dump of a 148-case sweep is ~85 MB); numbers are
// read with std::from_chars, which rounds exactly as strtod does but skips its locale.
struct Lines {
  std::string_view text;
  std::size_t at = 0;
  long number = 0;
  explicit Lines(const std::string& t) : text(t) {}
  bool next(std::string_view& line) {
    if (at >= text.size()) return false;
    const std::size_t end = std::min(text.find('\n', at), text.size());
    line = text.substr(at, end - at);
    at = end + 1;
    ++number;
    return true;
  }
  bool next(std::string& line) {
    std::string_view view;
    if (!next(view)) return false;
    line.assign(view);
    return true;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("dump line {}: {}", number, what));
  }
  std::string expect(const std::string& prefix) {
    std::string line;
    if (!next(line)) fail("unexpected end, expected \"" + prefix + "\"");
    if (line.rfind(prefix, 0) != 0) fail("expected \"" + prefix + "\", got \"" + line + "\"");
    return line.substr(prefix.size());
  }
  long integer() {
    std::string line;
    if (!next(line)) fail("unexpected end, expected an integer");
    char* end = nullptr;
    const long v = std::strtol(line.c_str(), &end, 10);
    if (end == line.c_str()) fail("expected an integer, got \"" + line + "\"");
    return v;
  }
  // Exactly `count` numbers of the next line into `v` (reused between lines).
  void numbers(std::size_t count, std::vector<double>& v) {
    std::string_view line;
    if (!next(line)) fail("unexpected end of a frame");
    v.clear();
    const char* p = line.data();
    const char* const last = line.data() + line.size();
    while (v.size() < count) {
      while (p < last && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
      if (p < last && *p == '+') ++p;  // strtod accepts a leading '+', from_chars does not
      double x = 0.0;
      const auto [end, error] = std::from_chars(p, last, x);
      if (error != std::errc() || end == p)
        fail(fmt::format("expected {} numbers, got \"{}\"", count, std::string(line)));
      v.push_back(x);
      p = end;
    }
  }
};

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

// One frame's header up to the column line: step, row count, column names.
struct Header {
  long step = 0;
  long rows = 0;
  std::vector<std::string> columns;
};

bool read_header(Lines& lines, const char* count_item, const char* columns_item, Header& h) {
  std::string line;
  do {
    if (!lines.next(line)) return false;
  } while (line.empty());
  if (line != "ITEM: TIMESTEP") lines.fail("expected \"ITEM: TIMESTEP\", got \"" + line + "\"");
  h.step = lines.integer();
  lines.expect(count_item);
  h.rows = lines.integer();
  lines.expect("ITEM: BOX BOUNDS");
  for (int k = 0; k < 3; ++k) lines.next(line);
  h.columns = words(lines.expect(columns_item));
  return true;
}

int column(const Header& h, const std::string& name, Lines& lines) {
  const auto it = std::find(h.columns.begin(), h.columns.end(), name);
  if (it == h.columns.end()) lines.fail("missing column " + name);
  return static_cast<int>(it - h.columns.begin());
}

}  // namespace

std::vector<DumpFrame> parse_atom_dump(const std::string& text) {
  Lines lines(text);
  std::vector<DumpFrame> frames;
  Header h;
  while (read_header(lines, "ITEM: NUMBER OF ATOMS", "ITEM: ATOMS", h)) {
    auto col = [&](const std::string& name) { return column(h, name, lines); };
    const int id = col("id");
    const int x = col("x"), v = col("vx"), w = col("omegax"), f = col("fx"), t = col("tqx");
    std::vector<int> wall_flags;
    for (std::size_t k = 0; k < h.columns.size(); ++k)
      if (h.columns[k].rfind("f_wall_", 0) == 0 && h.columns[k].size() > 3 &&
          h.columns[k].compare(h.columns[k].size() - 3, 3, "[1]") == 0)
        wall_flags.push_back(static_cast<int>(k));  // [2], [3], [4] follow: the force on the atom
    std::vector<int> stick_columns;  // thinned frames (deck.cpp): f_stick_<wall>
    for (std::size_t k = 0; k < h.columns.size(); ++k)
      if (h.columns[k].rfind("f_stick_", 0) == 0) stick_columns.push_back(static_cast<int>(k));
    DumpFrame frame;
    frame.step = h.step;
    std::vector<double> n;
    for (long r = 0; r < h.rows; ++r) {
      lines.numbers(h.columns.size(), n);
      auto vec = [&](int c) { return Vec3(n[c], n[c + 1], n[c + 2]); };
      AtomRow row;
      row.id = static_cast<int>(n[id]);
      row.position = vec(x);
      row.velocity = vec(v);
      row.angular_velocity = vec(w);
      row.force = vec(f);
      row.torque = vec(t);
      for (int c : wall_flags) {
        if (n[c] != 0.0) row.wall_contact = true;
        row.wall_force += vec(c + 1);
      }
      for (int c : stick_columns)
        if (n[c] > 0.0) row.stuck = true;
      frame.atoms.push_back(row);
    }
    std::sort(frame.atoms.begin(), frame.atoms.end(), [](const AtomRow& a, const AtomRow& b) { return a.id < b.id; });
    // A run continued by a second `run` does not repeat its last frame, but be safe.
    if (!frames.empty() && frames.back().step == frame.step) frames.back() = std::move(frame);
    else frames.push_back(std::move(frame));
  }
  return frames;
}

void parse_pair_dump(const std::string& text, std::vector<DumpFrame>& frames) {
  Lines lines(text);
  std::map<long, std::size_t> index;
  for (std::size_t k = 0; k < frames.size(); ++k) index[frames[k].step] = k;
  Header h;
  while (read_header(lines, "ITEM: NUMBER OF ENTRIES", "ITEM: ENTRIES", h)) {
    if (h.columns.size() != 6) lines.fail("expected 6 pair columns (ids, distance, force)");
    const auto it = index.find(h.step);
    if (it == index.end()) lines.fail(fmt::format("pair frame at step {} has no atom frame", h.step));
    std::vector<PairRow> pairs;
    std::vector<double> n;
    for (long r = 0; r < h.rows; ++r) {
      lines.numbers(6, n);
      pairs.push_back({static_cast<int>(n[0]), static_cast<int>(n[1]), n[2], Vec3(n[3], n[4], n[5])});
    }
    frames[it->second].pairs = std::move(pairs);
  }
}

}  // namespace demcheck::lammps
