#include "sim/io/lammps_dump.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <sstream>

#include "sim/io/atomic_file.hpp"
#include "sim/io/file_bytes.hpp"
#include "sim/io/lammps_bed.hpp"
#include "sim/io/lammps_data.hpp"

namespace crater::sim {

namespace {

int dump_type(Kind k) { return k == Kind::Wall ? kLammpsWallType : lammps_type(k); }

// The dump's lines one by one, numbered for messages.
class Lines {
 public:
  Lines(std::string_view text, std::string name) : text_(text), name_(std::move(name)) {}
  bool done() {
    while (pos_ < text_.size() && blank(peek_line())) take();
    return pos_ >= text_.size();
  }
  std::string_view take() {
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    std::string_view line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    ++number_;
    return line;
  }
  // The next line, which must start with `item` (after "ITEM: ").
  std::string_view item(std::string_view item) {
    if (pos_ >= text_.size()) fail(fmt::format("the file ends where ITEM: {} was expected", item));
    const std::string_view line = take();
    const std::string head = fmt::format("ITEM: {}", item);
    if (line.substr(0, head.size()) != head) fail(fmt::format("expected 'ITEM: {}', found '{}'", item, line));
    return line.substr(head.size());
  }
  std::vector<double> numbers(std::size_t count, std::string_view what) {
    if (pos_ >= text_.size()) fail(fmt::format("the file ends where {} was expected", what));
    const std::string_view line = take();
    std::vector<double> out;
    std::size_t k = 0;
    while (true) {
      while (k < line.size() && (line[k] == ' ' || line[k] == '\t')) ++k;
      if (k >= line.size()) break;
      const std::size_t start = k;
      while (k < line.size() && line[k] != ' ' && line[k] != '\t') ++k;
      double v = 0.0;
      const auto [end, ec] = std::from_chars(line.data() + start, line.data() + k, v);
      if (ec != std::errc() || end != line.data() + k || !std::isfinite(v))
        fail(fmt::format("{}: '{}' is not a finite number", what, line.substr(start, k - start)));
      out.push_back(v);
    }
    if (out.size() != count)
      fail(fmt::format("{}: {} numbers where {} were expected", what, out.size(), count));
    return out;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw LammpsDataError(fmt::format("{}:{}: {}", name_, number_, why));
  }
  std::string_view peek_line() const {
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    return text_.substr(pos_, end - pos_);
  }

 private:
  static bool blank(std::string_view s) { return s.find_first_not_of(" \t\r") == std::string_view::npos; }
  std::string_view text_;
  std::string name_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

std::vector<std::string> words_of(std::string_view s) {
  std::vector<std::string> out;
  std::istringstream in{std::string(s)};
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::uint64_t whole(double v, Lines& lines, std::string_view what) {
  if (v < 0.0 || v != std::floor(v) || v > 9.0e18) lines.fail(fmt::format("{}: {} is not a count", what, v));
  return static_cast<std::uint64_t>(v);
}

}  // namespace

std::string lammps_dump_text(const World& world, std::uint64_t step, double time) {
  const Particles& p = world.particles();
  const Box& box = world.config().box;
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  const LammpsBounds b = lammps_bounds(p, box);
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "ITEM: TIME\n{}\nITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\n", time,
                 step, p.size());
  fmt::format_to(std::back_inserter(out), "ITEM: BOX BOUNDS {} mm pp\n{} {}\n{} {}\n-0.5 0.5\nITEM: ATOMS {}\n",
                 box.periodic_x ? "pp" : "mm", b.xlo, b.xhi, b.ylo, b.yhi, kLammpsDumpColumns);
  for (std::size_t i : order)
    fmt::format_to(std::back_inserter(out), "{} {} {} {} 0 {} {} 0 {} {}\n", p.id[i] + 1, dump_type(p.kind[i]), p.x[i],
                   p.y[i], p.vx[i], p.vy[i], p.radius[i], p.omega[i]);
  return fmt::to_string(out);
}

void write_lammps_dump(const std::string& path, const World& world, std::uint64_t step, double time) {
  write_file_atomic(path, lammps_dump_text(world, step, time));
}

std::size_t LammpsDumpFrame::column(std::string_view name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end())
    throw LammpsDataError(fmt::format("the dump has no column '{}' (it has: {})", name, fmt::join(columns, " ")));
  return static_cast<std::size_t>(it - columns.begin());
}

std::vector<double> LammpsDumpFrame::values(std::string_view name) const {
  const std::size_t c = column(name);
  std::vector<double> out;
  out.reserve(atoms.size());
  for (const std::vector<double>& row : atoms) out.push_back(row[c]);
  return out;
}

std::vector<LammpsDumpFrame> parse_lammps_dump(std::string_view text, const std::string& name) {
  Lines lines(text, name);
  std::vector<LammpsDumpFrame> frames;
  while (!lines.done()) {
    LammpsDumpFrame f;
    if (lines.peek_line().rfind("ITEM: TIME", 0) == 0 && lines.peek_line().rfind("ITEM: TIMESTEP", 0) != 0) {
      lines.item("TIME");
      f.has_time = true;
      f.time = lines.numbers(1, "the time")[0];
    }
    lines.item("TIMESTEP");
    f.step = whole(lines.numbers(1, "the time step")[0], lines, "the time step");
    lines.item("NUMBER OF ATOMS");
    const std::uint64_t n = whole(lines.numbers(1, "the number of atoms")[0], lines, "the number of atoms");
    const std::vector<std::string> flags = words_of(lines.item("BOX BOUNDS"));
    if (flags.size() != 3) lines.fail("BOX BOUNDS: three boundary flags expected, 'pp mm pp'");
    f.bounds = fmt::format("{}", fmt::join(flags, " "));
    const auto x = lines.numbers(2, "the x bounds"), y = lines.numbers(2, "the y bounds"),
               z = lines.numbers(2, "the z bounds");
    f.xlo = x[0], f.xhi = x[1], f.ylo = y[0], f.yhi = y[1], f.zlo = z[0], f.zhi = z[1];
    f.columns = words_of(lines.item("ATOMS"));
    if (f.columns.empty()) lines.fail("ITEM: ATOMS names no columns");
    // Each row is at least two characters a column: a count beyond the text left is corrupt.
    if (n > text.size()) lines.fail(fmt::format("NUMBER OF ATOMS {} is more than the file can hold", n));
    f.atoms.reserve(static_cast<std::size_t>(n));
    for (std::uint64_t k = 0; k < n; ++k) f.atoms.push_back(lines.numbers(f.columns.size(), "an atom row"));
    frames.push_back(std::move(f));
  }
  if (frames.empty()) throw LammpsDataError(name + ": no frame (an empty dump)");
  return frames;
}

std::vector<LammpsDumpFrame> read_lammps_dump(const std::string& path) {
  const std::optional<std::string> text = file_bytes(path);
  if (!text) throw LammpsDataError(path + ": cannot be read");
  return parse_lammps_dump(*text, path);
}

}  // namespace crater::sim
