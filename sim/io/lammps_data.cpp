#include "sim/io/lammps_data.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <regex>
#include <set>
#include <sstream>
#include <unordered_map>

#include "sim/io/atomic_file.hpp"
#include "sim/io/file_bytes.hpp"

namespace crater::sim {

namespace {

// One line of the file: what precedes '#', what follows it (a section's
// style hint, "Atoms # sphere"), and its 1-based number for messages.
struct Line {
  std::vector<std::string_view> words;
  std::string_view comment;
  int number = 0;
};

std::vector<std::string_view> split_words(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t k = 0;
  while (k < s.size()) {
    while (k < s.size() && (s[k] == ' ' || s[k] == '\t' || s[k] == '\r')) ++k;
    const std::size_t start = k;
    while (k < s.size() && s[k] != ' ' && s[k] != '\t' && s[k] != '\r') ++k;
    if (k > start) out.push_back(s.substr(start, k - start));
  }
  return out;
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::string join(const std::vector<std::string_view>& words) {
  std::string out;
  for (auto w : words) {  // append, not " " + ...: GCC 12 warns falsely (-Wrestrict) on the temporary
    if (!out.empty()) out += ' ';
    out.append(w);
  }
  return out;
}

// A data line starts with a number; a section keyword line ("Atoms",
// "Pair Coeffs") with a word.
bool starts_with_number(std::string_view word) {
  const char c = word.front();
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

class Reader {
 public:
  Reader(std::string_view text, std::string name) : name_(std::move(name)) {
    std::size_t start = 0;
    int number = 0;
    while (start <= text.size()) {
      const std::size_t end = std::min(text.find('\n', start), text.size());
      const std::string_view raw = text.substr(start, end - start);
      ++number;
      if (number == 1) {
        title_ = std::string(trim(raw));
      } else {
        const std::size_t hash = raw.find('#');
        Line line{split_words(raw.substr(0, hash)),
                  hash == std::string_view::npos ? std::string_view() : trim(raw.substr(hash + 1)), number};
        if (!line.words.empty()) lines_.push_back(line);
      }
      if (end == text.size()) break;
      start = end + 1;
    }
    last_line_ = number;
  }

  LammpsData read() {
    LammpsData d;
    d.title = title_;
    d.boundary = boundary_in(title_);
    read_header(d);
    std::set<std::string> seen;
    while (at_ < lines_.size()) {
      const Line& keyword = lines_[at_++];
      const std::string section = join(keyword.words);
      if (!seen.insert(section).second) fail(keyword.number, "a second '" + section + "' section");
      if (section == "Atoms")
        read_atoms(keyword, d);
      else if (section == "Velocities")
        read_velocities(keyword, d);
      else if (section == "Masses")
        skip_lines(keyword, static_cast<std::size_t>(d.atom_types));  // atom_style sphere: masses are per atom
      else
        fail(keyword.number, "section '" + section +
                                 "' is not supported: crater reads Atoms (atom_style sphere), Velocities and "
                                 "Masses only");
    }
    if (!seen.contains("Atoms")) fail(0, "no Atoms section; the header says " + std::to_string(natoms_) + " atoms");
    return d;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw LammpsDataError(line > 0 ? name_ + ":" + std::to_string(line) + ": " + what : name_ + ": " + what);
  }

  // ---- numbers -------------------------------------------------------------

  double real(const Line& line, std::size_t k, const char* what) const {
    std::string_view w = line.words[k];
    if (!w.empty() && w.front() == '+') w.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || end != w.data() + w.size() || !std::isfinite(v))
      fail(line.number, std::string(what) + " '" + std::string(line.words[k]) + "' is not a finite number");
    return v;
  }

  std::int64_t integer(const Line& line, std::size_t k, const char* what) const {
    std::string_view w = line.words[k];
    if (!w.empty() && w.front() == '+') w.remove_prefix(1);
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || end != w.data() + w.size())
      fail(line.number, std::string(what) + " '" + std::string(line.words[k]) + "' is not an integer");
    return v;
  }

  // ---- header --------------------------------------------------------------

  static std::string boundary_in(const std::string& title) {
    static const std::regex pattern(R"(boundary\s+([pfsm]{1,2})\s+([pfsm]{1,2})\s+([pfsm]{1,2}))");
    std::smatch m;
    if (!std::regex_search(title, m, pattern)) return {};
    return m[1].str() + " " + m[2].str() + " " + m[3].str();
  }

  void read_header(LammpsData& d) {
    bool have_atoms = false, have_x = false, have_y = false;
    for (; at_ < lines_.size() && starts_with_number(lines_[at_].words.front()); ++at_) {
      const Line& line = lines_[at_];
      const std::vector<std::string_view>& w = line.words;
      // A header line is numbers, then the keyword: "500 atoms", "0 40 xlo xhi".
      std::size_t numbers = 0;
      while (numbers < w.size() && starts_with_number(w[numbers])) ++numbers;
      const std::string keyword = join({w.begin() + static_cast<std::ptrdiff_t>(numbers), w.end()});
      const auto expect_numbers = [&](std::size_t n) {
        if (numbers != n)
          fail(line.number, "'" + join(w) + "': " + keyword + " takes " + std::to_string(n) + " number(s)");
      };
      const auto bounds = [&](double& lo, double& hi) {
        expect_numbers(2);
        lo = real(line, 0, "box bound");
        hi = real(line, 1, "box bound");
        if (!(hi > lo)) fail(line.number, keyword + ": the upper bound must exceed the lower");
      };
      if (keyword == "atoms") {
        expect_numbers(1);
        natoms_ = integer(line, 0, "atom count");
        if (natoms_ < 1)
          fail(line.number, "the header says " + std::string(w[0]) + " atoms; a bed needs at least one");
        have_atoms = true;
      } else if (keyword == "atom types") {
        expect_numbers(1);
        const std::int64_t t = integer(line, 0, "atom type count");
        if (t < 1 || t > 1000000) fail(line.number, "atom types must be between 1 and 1000000");
        d.atom_types = static_cast<int>(t);
      } else if (keyword == "xlo xhi") {
        bounds(d.xlo, d.xhi);
        have_x = true;
      } else if (keyword == "ylo yhi") {
        bounds(d.ylo, d.yhi);
        have_y = true;
      } else if (keyword == "zlo zhi") {
        bounds(d.zlo, d.zhi);
      } else if (keyword == "xy xz yz") {
        expect_numbers(3);
        if (real(line, 0, "tilt") != 0.0 || real(line, 1, "tilt") != 0.0 || real(line, 2, "tilt") != 0.0)
          fail(line.number, "a triclinic box (non-zero tilt); crater's box is orthogonal, periodic in x");
      } else if (numbers == 1 && (keyword == "bonds" || keyword == "angles" || keyword == "dihedrals" ||
                                  keyword == "impropers" || keyword == "ellipsoids" || keyword == "lines" ||
                                  keyword == "triangles" || keyword == "bodies")) {
        if (integer(line, 0, "count") != 0)
          fail(line.number, join(w) + ": crater reads atoms only (atom_style sphere)");
      } else if (numbers == 1 && w.size() == 3 && w[2] == "types") {
        // bond/angle/... types: harmless without bonds
      } else {
        fail(line.number, "unknown header line '" + join(w) +
                              "'; expected 'N atoms', 'N atom types', 'lo hi xlo xhi', 'lo hi ylo yhi', "
                              "'lo hi zlo zhi'");
      }
    }
    if (!have_atoms) fail(0, "the header has no 'N atoms' line");
    if (!have_x || !have_y) fail(0, "the header lacks the box ('xlo xhi' and 'ylo yhi' lines)");
    if (!(d.zlo < 0.0 && d.zhi > 0.0)) fail(0, "zlo zhi must straddle z = 0, where a 2d data file's atoms sit");
  }

  // ---- sections ------------------------------------------------------------

  // The `count` data lines of a section; a keyword line or the end of the
  // file before that many is an error, and so is a further data line after.
  std::vector<const Line*> data_lines(const Line& keyword, std::size_t count, const std::string& what) {
    std::vector<const Line*> out;
    while (out.size() < count) {
      if (at_ >= lines_.size() || !starts_with_number(lines_[at_].words.front())) {
        const int where = at_ < lines_.size() ? lines_[at_].number : last_line_;
        fail(where, "the " + join(keyword.words) + " section (line " + std::to_string(keyword.number) +
                        ") ends after " + std::to_string(out.size()) + " lines; the header says " +
                        std::to_string(count) + " " + what);
      }
      out.push_back(&lines_[at_++]);
    }
    if (at_ < lines_.size() && starts_with_number(lines_[at_].words.front()))
      fail(lines_[at_].number, "the " + join(keyword.words) + " section has more than the header's " +
                                   std::to_string(count) + " " + what);
    return out;
  }

  void skip_lines(const Line& keyword, std::size_t count) { data_lines(keyword, count, "atom types"); }

  void read_atoms(const Line& keyword, LammpsData& d) {
    const std::vector<std::string_view> hint = split_words(keyword.comment);
    if (!hint.empty() && hint.front() != "sphere")
      fail(keyword.number, "Atoms # " + std::string(hint.front()) +
                               ": atom_style " + std::string(hint.front()) +
                               "; crater reads atom_style sphere (id type diameter density x y z [ix iy iz])");
    const auto lines = data_lines(keyword, static_cast<std::size_t>(natoms_), "atoms");
    d.atoms.reserve(lines.size());
    for (const Line* line : lines) {
      const auto& w = line->words;
      if (w.size() != 7 && w.size() != 10)
        fail(line->number, std::to_string(w.size()) +
                               " columns; atom_style sphere has 7 (id type diameter density x y z) or 10 (with "
                               "image flags ix iy iz)");
      LammpsAtom a;
      a.id = integer(*line, 0, "atom id");
      if (a.id < 1) fail(line->number, "atom id " + std::string(w[0]) + ": ids are positive");
      if (!index_.emplace(a.id, d.atoms.size()).second)
        fail(line->number, "atom id " + std::string(w[0]) + " appears twice");
      const std::int64_t type = integer(*line, 1, "atom type");
      if (type < 1 || type > d.atom_types)
        fail(line->number, "atom type " + std::string(w[1]) + " is not in 1.." + std::to_string(d.atom_types) +
                               " (the header's atom types)");
      a.type = static_cast<int>(type);
      a.diameter = real(*line, 2, "diameter");
      if (!(a.diameter > 0.0))
        fail(line->number, "diameter " + std::string(w[2]) + ": a crater grain is a disk of positive diameter");
      a.density = real(*line, 3, "density");
      if (!(a.density > 0.0)) fail(line->number, "density " + std::string(w[3]) + ": must be > 0 (mass per area)");
      a.x = real(*line, 4, "x");
      a.y = real(*line, 5, "y");
      if (real(*line, 6, "z") != 0.0)
        fail(line->number, "z = " + std::string(w[6]) + ": a 2d data file has every atom at z = 0");
      if (w.size() == 10) {
        a.image_x = static_cast<int>(integer(*line, 7, "image flag ix"));
        if (integer(*line, 8, "image flag iy") != 0 || integer(*line, 9, "image flag iz") != 0)
          fail(line->number, "image flags iy, iz must be 0: only x is periodic");
      }
      d.atoms.push_back(a);
    }
  }

  void read_velocities(const Line& keyword, LammpsData& d) {
    if (d.atoms.empty()) fail(keyword.number, "a Velocities section before the Atoms section");
    std::set<std::int64_t> seen;
    for (const Line* line : data_lines(keyword, static_cast<std::size_t>(natoms_), "atoms")) {
      const auto& w = line->words;
      if (w.size() != 7)
        fail(line->number, std::to_string(w.size()) +
                               " columns; atom_style sphere's Velocities have 7 (id vx vy vz wx wy wz)");
      const std::int64_t id = integer(*line, 0, "atom id");
      const auto it = index_.find(id);
      if (it == index_.end()) fail(line->number, "atom id " + std::string(w[0]) + " is not in the Atoms section");
      if (!seen.insert(id).second) fail(line->number, "atom id " + std::string(w[0]) + " has a second velocity");
      LammpsAtom& a = d.atoms[it->second];
      a.vx = real(*line, 1, "vx");
      a.vy = real(*line, 2, "vy");
      a.omega = real(*line, 6, "wz");
      if (real(*line, 3, "vz") != 0.0 || real(*line, 4, "wx") != 0.0 || real(*line, 5, "wy") != 0.0)
        fail(line->number, "vz, wx, wy must be 0 in 2d");
    }
    d.has_velocities = true;
  }

  std::string name_;
  std::string title_;
  std::vector<Line> lines_;
  std::size_t at_ = 0;
  int last_line_ = 0;
  std::int64_t natoms_ = 0;
  std::unordered_map<std::int64_t, std::size_t> index_;  // atom id -> position in atoms
};

}  // namespace

LammpsData parse_lammps_data(std::string_view text, const std::string& name) { return Reader(text, name).read(); }

LammpsData read_lammps_data(const std::string& path) {
  const std::optional<std::string> text = file_bytes(path);
  if (!text) throw LammpsDataError(path + ": cannot open the data file");
  return parse_lammps_data(*text, path);
}

std::string lammps_data_text(const LammpsData& d) {
  std::string out;
  char buf[512];
  const auto put = [&](const char* format, auto... values) {
    std::snprintf(buf, sizeof buf, format, values...);
    out += buf;
  };
  out += d.title + "\n\n";
  put("%zu atoms\n%d atom types\n\n", d.atoms.size(), d.atom_types);
  put("%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\n", d.xlo, d.xhi, d.ylo, d.yhi, d.zlo,
      d.zhi);
  bool images = false;
  for (const LammpsAtom& a : d.atoms) images = images || a.image_x != 0;
  out += "Atoms # sphere\n\n";
  for (const LammpsAtom& a : d.atoms) {
    put("%lld %d %.17g %.17g %.17g %.17g 0", static_cast<long long>(a.id), a.type, a.diameter, a.density, a.x, a.y);
    if (images) put(" %d 0 0", a.image_x);
    out += "\n";
  }
  if (d.has_velocities) {
    out += "\nVelocities\n\n";
    for (const LammpsAtom& a : d.atoms)
      put("%lld %.17g %.17g 0 0 0 %.17g\n", static_cast<long long>(a.id), a.vx, a.vy, a.omega);
  }
  return out;
}

void write_lammps_data(const std::string& path, const LammpsData& data) {
  write_file_atomic(path, lammps_data_text(data));
}

}  // namespace crater::sim
