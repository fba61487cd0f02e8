#include "sim/io/bed_file.hpp"

#include "sim/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace crater::sim {

// The format is little-endian and doubles are copied as raw bytes; a
// big-endian port would need byte swapping in put/get below.
static_assert(std::endian::native == std::endian::little, "bed files assume a little-endian host");
static_assert(sizeof(Kind) == 1 && sizeof(double) == 8);
// Tripwire: a new Particles array must be added to the format (and the version
// bumped), otherwise a reloaded state would silently lose it.
static_assert(sizeof(Particles) == 17 * sizeof(std::vector<double>),
              "Particles changed: update the bed file format and kBedFileVersion");

namespace {

using Bytes = std::vector<unsigned char>;

constexpr char kMagic[8] = {'C', 'R', 'A', 'T', 'R', 'B', 'E', 'D'};
constexpr std::uint32_t kOldestVersion = 1;  // version 1: no neighbour-list clock
constexpr std::uint64_t kChecksumSize = 8;
constexpr std::uint64_t kSpringSize = 16;
constexpr std::uint64_t kPreambleSize = 16;  // magic, version, header size

constexpr std::uint64_t header_size_of(std::uint32_t version) { return version >= 2 ? 96 : 88; }

struct DoubleArray {
  const char* name;
  std::vector<double> Particles::*member;
};
constexpr std::array<DoubleArray, 15> kDoubleArrays{{
    {"x", &Particles::x},
    {"y", &Particles::y},
    {"vx", &Particles::vx},
    {"vy", &Particles::vy},
    {"theta", &Particles::theta},
    {"omega", &Particles::omega},
    {"fx", &Particles::fx},
    {"fy", &Particles::fy},
    {"torque", &Particles::torque},
    {"radius", &Particles::radius},
    {"mass", &Particles::mass},
    {"inv_mass", &Particles::inv_mass},
    {"inertia", &Particles::inertia},
    {"inv_inertia", &Particles::inv_inertia},
    {"x_initial", &Particles::x_initial},
}};
// Version 2 adds the clock's two position blocks (x_at_build, y_at_build).
constexpr std::uint64_t particle_record_size(std::uint32_t version) {
  return 8 * (kDoubleArrays.size() + (version >= 2 ? 2 : 0)) + 4 + 1;
}

// FNV-1a 64. Each step h ← (h ^ byte) · prime is a bijection of h for a fixed
// byte, so any change of a single byte always changes the final hash.
std::uint64_t fnv1a(const unsigned char* data, std::size_t size) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t k = 0; k < size; ++k) {
    h ^= data[k];
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string hex16(std::uint64_t h) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw BedFileError(path + ": " + what);
}

std::string os_reason(int error) { return std::strerror(error); }

// Overflow-safe size arithmetic: counts come from an untrusted header.
std::uint64_t sat_mul(std::uint64_t a, std::uint64_t b) {
  return b != 0 && a > std::numeric_limits<std::uint64_t>::max() / b
             ? std::numeric_limits<std::uint64_t>::max()
             : a * b;
}
std::uint64_t sat_add(std::uint64_t a, std::uint64_t b) {
  return a > std::numeric_limits<std::uint64_t>::max() - b
             ? std::numeric_limits<std::uint64_t>::max()
             : a + b;
}

struct Header {
  std::uint32_t version = kBedFileVersion;
  std::uint32_t header_size = static_cast<std::uint32_t>(header_size_of(kBedFileVersion));
  std::uint64_t particles = 0, springs = 0;
  std::uint8_t periodic_x = 0;
  std::array<std::uint8_t, 7> padding{};
  double x_min = 0.0, width = 0.0, time = 0.0;
  std::uint64_t steps = 0;
  std::uint64_t preparation_size = 0, summary_size = 0;
  std::uint64_t builds_since_sort = 0;  // version 2

  std::uint64_t file_size() const {
    std::uint64_t size = header_size_of(version) + kChecksumSize;
    size = sat_add(size, sat_mul(particles, particle_record_size(version)));
    size = sat_add(size, sat_mul(springs, kSpringSize));
    size = sat_add(size, preparation_size);
    return sat_add(size, summary_size);
  }
};

// ---- Writing -------------------------------------------------------------

class Writer {
 public:
  template <class T>
  void put(const T& value) {
    put_raw(&value, sizeof value);
  }
  template <class T>
  void put_array(const std::vector<T>& v) {
    put_raw(v.data(), v.size() * sizeof(T));
  }
  void put_raw(const void* data, std::size_t size) {
    if (size == 0) return;  // data may be null for an empty vector
    const auto* p = static_cast<const unsigned char*>(data);
    bytes_.insert(bytes_.end(), p, p + size);
  }
  Bytes& bytes() { return bytes_; }

 private:
  Bytes bytes_;
};

// A state whose arrays disagree in length cannot be described by one count.
void check_writable(const std::string& path, const BedFile& bed) {
  const Particles& p = bed.state.particles;
  const std::size_t n = p.size();
  for (const DoubleArray& a : kDoubleArrays)
    if ((p.*a.member).size() != n)
      fail(path, std::string("cannot write: particle array '") + a.name + "' has " +
                     std::to_string((p.*a.member).size()) + " entries, x has " + std::to_string(n));
  if (p.kind.size() != n || p.id.size() != n)
    fail(path, "cannot write: particle arrays 'kind'/'id' do not match the particle count");
  const WorldState& s = bed.state;
  const bool clock = !s.x_at_build.empty() || !s.y_at_build.empty();
  if (clock && (s.x_at_build.size() != n || s.y_at_build.size() != n))
    fail(path, "cannot write: the neighbour-list clock (x_at_build/y_at_build) has " +
                   std::to_string(s.x_at_build.size()) + "/" + std::to_string(s.y_at_build.size()) +
                   " entries, x has " + std::to_string(n));
}

// The clock's positions: a state without one (built by hand) is written as
// if its lists had just been built, at the particles' positions.
const std::vector<double>& x_at_build(const WorldState& s) {
  return s.x_at_build.empty() ? s.particles.x : s.x_at_build;
}
const std::vector<double>& y_at_build(const WorldState& s) {
  return s.y_at_build.empty() ? s.particles.y : s.y_at_build;
}

Header header_of(const BedFile& bed) {
  Header h;
  h.particles = bed.state.particles.size();
  h.springs = bed.state.springs.size();
  h.periodic_x = bed.box.periodic_x ? 1 : 0;
  h.x_min = bed.box.x_min;
  h.width = bed.box.width;
  h.time = bed.state.time;
  h.steps = bed.state.steps;
  h.preparation_size = bed.preparation.size();
  h.summary_size = bed.summary.size();
  h.builds_since_sort = bed.state.builds_since_sort;
  return h;
}

Bytes encode(const BedFile& bed) {
  const Particles& p = bed.state.particles;
  const Header h = header_of(bed);
  Writer w;
  w.put_raw(kMagic, sizeof kMagic);
  w.put(h.version);
  w.put(h.header_size);
  w.put(h.particles);
  w.put(h.springs);
  w.put(h.periodic_x);
  w.put(h.padding);
  w.put(h.x_min);
  w.put(h.width);
  w.put(h.time);
  w.put(h.steps);
  w.put(h.preparation_size);
  w.put(h.summary_size);
  w.put(h.builds_since_sort);
  for (const DoubleArray& a : kDoubleArrays) w.put_array(p.*a.member);
  w.put_array(x_at_build(bed.state));
  w.put_array(y_at_build(bed.state));
  w.put_array(p.id);
  w.put_array(p.kind);
  for (const SpringMemory& s : bed.state.springs) {
    w.put(s.id_a);
    w.put(s.id_b);
    w.put(s.xi);
  }
  w.put_raw(bed.preparation.data(), bed.preparation.size());
  w.put_raw(bed.summary.data(), bed.summary.size());
  w.put(fnv1a(w.bytes().data(), w.bytes().size()));
  return std::move(w.bytes());
}

// ---- Reading -------------------------------------------------------------

Bytes read_whole_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(path, "cannot open: " + os_reason(errno));
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    fail(path, "cannot read: not a regular file");
  }
  Bytes bytes(static_cast<std::size_t>(info.st_size));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : 0;
      ::close(fd);
      fail(path,
           error ? "cannot read: " + os_reason(error) : "cannot read: file shrank while reading");
    }
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return bytes;
}

// Sequential reads from a buffer whose size has already been checked.
class Reader {
 public:
  explicit Reader(const Bytes& bytes, std::size_t offset = 0) : bytes_(bytes), at_(offset) {}
  template <class T>
  T get() {
    T value{};
    get_raw(&value, sizeof value);
    return value;
  }
  template <class T>
  void get_array(std::vector<T>& v, std::size_t n) {
    v.resize(n);
    get_raw(v.data(), n * sizeof(T));
  }
  std::string get_string(std::size_t n) {
    std::string s(n, '\0');
    get_raw(s.data(), n);
    return s;
  }
  void get_raw(void* out, std::size_t size) {
    if (size == 0) return;  // out may be null for an empty vector
    std::memcpy(out, bytes_.data() + at_, size);
    at_ += size;
  }

 private:
  const Bytes& bytes_;
  std::size_t at_;
};

std::string truncated(std::uint64_t expected, std::size_t actual) {
  return "truncated: expected at least " + std::to_string(expected) + " bytes, file has " +
         std::to_string(actual);
}

// Magic, version and header size: what must hold before the rest of the
// header can even be interpreted.
void check_preamble(const std::string& path, const Bytes& bytes) {
  const std::uint64_t smallest = header_size_of(kBedFileVersion) + kChecksumSize;
  if (bytes.size() < sizeof kMagic) fail(path, truncated(smallest, bytes.size()));
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    fail(path, "bad magic: not a crater bed file (expected \"CRATRBED\" at the start)");
  if (bytes.size() < kPreambleSize) fail(path, truncated(smallest, bytes.size()));
  Reader r(bytes, sizeof kMagic);
  const auto version = r.get<std::uint32_t>();
  if (version < kOldestVersion || version > kBedFileVersion)
    fail(path, "unsupported version: the file has format version " + std::to_string(version) +
                   ", this build reads versions " + std::to_string(kOldestVersion) + " to " +
                   std::to_string(kBedFileVersion));
  const auto header_size = r.get<std::uint32_t>();
  if (header_size != header_size_of(version))
    fail(path, "inconsistent sizes: header size field is " + std::to_string(header_size) +
                   ", format version " + std::to_string(version) + " has " +
                   std::to_string(header_size_of(version)));
  if (bytes.size() < header_size + kChecksumSize)
    fail(path, truncated(header_size + kChecksumSize, bytes.size()));
}

Header parse_header(const Bytes& bytes) {
  Reader r(bytes, sizeof kMagic);
  Header h;
  h.version = r.get<std::uint32_t>();
  h.header_size = r.get<std::uint32_t>();
  h.particles = r.get<std::uint64_t>();
  h.springs = r.get<std::uint64_t>();
  h.periodic_x = r.get<std::uint8_t>();
  h.padding = r.get<std::array<std::uint8_t, 7>>();
  h.x_min = r.get<double>();
  h.width = r.get<double>();
  h.time = r.get<double>();
  h.steps = r.get<std::uint64_t>();
  h.preparation_size = r.get<std::uint64_t>();
  h.summary_size = r.get<std::uint64_t>();
  if (h.version >= 2) h.builds_since_sort = r.get<std::uint64_t>();
  return h;
}

// The file must be exactly as long as the header's counts say: shorter means
// truncated (or a count corrupted upwards), longer means trailing garbage.
void check_size(const std::string& path, const Header& h, std::size_t actual) {
  const std::uint64_t expected = h.file_size();
  if (expected == actual) return;
  const std::string counts =
      " (header: " + std::to_string(h.particles) + " particles x " +
      std::to_string(particle_record_size(h.version)) + " bytes, " + std::to_string(h.springs) + " springs x " +
      std::to_string(kSpringSize) + " bytes, text lengths " + std::to_string(h.preparation_size) +
      " and " + std::to_string(h.summary_size) + ")";
  if (actual < expected)
    fail(path, "truncated: the header implies " + std::to_string(expected) + " bytes, file has " +
                   std::to_string(actual) + counts);
  fail(path, "inconsistent sizes: the header implies " + std::to_string(expected) +
                 " bytes, file has " + std::to_string(actual) + " (trailing data)" + counts);
}

void check_checksum(const std::string& path, const Bytes& bytes) {
  const std::size_t body = bytes.size() - kChecksumSize;
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + body, sizeof stored);
  const std::uint64_t computed = fnv1a(bytes.data(), body);
  if (stored != computed)
    fail(path, "checksum mismatch: file altered or corrupted (stored " + hex16(stored) +
                   ", computed " + hex16(computed) + ")");
}

void check_header_values(const std::string& path, const Header& h) {
  if (h.periodic_x > 1)
    fail(path, "invalid value: box.periodic_x byte is " + std::to_string(h.periodic_x) +
                   ", expected 0 or 1");
  for (std::uint8_t b : h.padding)
    if (b != 0) fail(path, "invalid value: header padding bytes are not zero");
  if (!std::isfinite(h.x_min) || !std::isfinite(h.width) || !(h.width > 0.0))
    fail(path, "invalid value: box x_min/width not finite or width not positive");
  if (!std::isfinite(h.time)) fail(path, "invalid value: time is not finite");
  // Ids are u32 and must be a permutation of 0..n-1.
  if (h.particles > std::numeric_limits<std::uint32_t>::max())
    fail(path, "invalid value: particle count " + std::to_string(h.particles) +
                   " exceeds the 32-bit id range");
}

std::string at_particle(const char* array, std::size_t i) {
  return std::string("particle ") + std::to_string(i) + " ('" + array + "')";
}

void check_clock(const std::string& path, const WorldState& s) {
  for (const auto* v : {&s.x_at_build, &s.y_at_build})
    for (std::size_t i = 0; i < v->size(); ++i)
      if (!std::isfinite((*v)[i]))
        fail(path, "invalid value: " + at_particle(v == &s.x_at_build ? "x_at_build" : "y_at_build", i) +
                       " is not finite");
}

void check_particles(const std::string& path, const Particles& p) {
  for (const DoubleArray& a : kDoubleArrays) {
    const std::vector<double>& v = p.*a.member;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i]))
        fail(path, "invalid value: " + at_particle(a.name, i) + " is not finite");
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.radius[i] > 0.0))
      fail(path, "invalid value: " + at_particle("radius", i) + " is not positive");
    if (!(p.mass[i] > 0.0))
      fail(path, "invalid value: " + at_particle("mass", i) + " is not positive");
    if (!(p.inertia[i] > 0.0))
      fail(path, "invalid value: " + at_particle("inertia", i) + " is not positive");
    if (p.inv_mass[i] < 0.0 || p.inv_inertia[i] < 0.0)
      fail(path, "invalid value: " + at_particle("inv_mass/inv_inertia", i) + " is negative");
  }
  std::vector<bool> seen(p.size(), false);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::uint32_t id = p.id[i];
    if (id >= p.size() || seen[id])
      fail(path, "invalid value: ids are not a permutation of 0.." + std::to_string(p.size()) +
                     "-1 (" + at_particle("id", i) + " is " + std::to_string(id) + ")");
    seen[id] = true;
  }
}

// Two particles overlapping by more than this fraction of the smaller one's
// diameter are no state a contact law starts from (a run's health check
// stops at 0.4; a settled bed stays below 0.03): two grains written at one
// place, or a bed made by something else than a relaxation.
constexpr double kMaxStoredOverlap = 0.5;

// Refuses coincident or deeply overlapping particles, naming both by id.
// A grid of cells two small radii wide finds the pairs in O(N); particles
// much larger than the median (a ball) are checked against every particle.
void check_overlaps(const std::string& path, const Particles& p, const Box& box) {
  const std::size_t n = p.size();
  if (n < 2) return;
  std::vector<double> radii(p.radius.begin(), p.radius.end());
  std::nth_element(radii.begin(), radii.begin() + static_cast<std::ptrdiff_t>(n / 2), radii.end());
  const double large = 3.0 * radii[n / 2];
  double r_small = 0.0, x_lo = HUGE_VAL, x_hi = -HUGE_VAL, y_lo = HUGE_VAL, y_hi = -HUGE_VAL;
  for (std::size_t i = 0; i < n; ++i) {
    if (p.radius[i] <= large) r_small = std::max(r_small, p.radius[i]);
    x_lo = std::min(x_lo, p.x[i]), x_hi = std::max(x_hi, p.x[i]);
    y_lo = std::min(y_lo, p.y[i]), y_hi = std::max(y_hi, p.y[i]);
  }
  const auto check_pair = [&](std::size_t i, std::size_t j) {
    const double dx = box.wrap_dx(p.x[j] - p.x[i]), dy = p.y[j] - p.y[i];
    const double overlap = p.radius[i] + p.radius[j] - std::sqrt(dx * dx + dy * dy);
    const double smaller = 2.0 * std::min(p.radius[i], p.radius[j]);
    if (overlap > kMaxStoredOverlap * smaller)
      fail(path, "invalid value: particles id " + std::to_string(p.id[i]) + " and id " + std::to_string(p.id[j]) +
                     " overlap by " + std::to_string(overlap / smaller) + " of the smaller diameter (at x = " +
                     std::to_string(p.x[i]) + ", y = " + std::to_string(p.y[i]) + "; at most " +
                     std::to_string(kMaxStoredOverlap) + "): two particles at one place are no state to start from");
  };
  // The large particles against everything.
  for (std::size_t i = 0; i < n; ++i)
    if (p.radius[i] > large)
      for (std::size_t j = 0; j < n; ++j)
        if (j != i && (p.radius[j] <= large || j > i)) check_pair(i, j);
  if (!(r_small > 0.0)) return;
  const double cell = 2.0 * r_small;
  const double width = box.periodic_x ? box.width : x_hi - x_lo;
  const double x0 = box.periodic_x ? box.x_min : x_lo;
  // Counted in doubles until they are known to be small: a box or spread of
  // 1e300 (finite, so valid values) has no integer count of cells.
  const double columns_wide = std::max(1.0, std::floor(width / cell));
  const double rows_high = std::max(1.0, std::floor((y_hi - y_lo) / cell) + 1);
  if (!(columns_wide * rows_high <= 4.0 * static_cast<double>(n) + 1e6))
    return;  // grains spread far apart (a sparse test scene): no grid worth its memory, and nothing near
  const auto columns = static_cast<std::size_t>(columns_wide);
  const auto rows = static_cast<std::size_t>(rows_high);
  // A cell index from a coordinate in cells, clamped while still a double
  // (a grain far outside a periodic box wraps first, by fmod, which is exact;
  // a difference that overflowed to infinity or NaN lands in the first cell).
  const auto index_of = [](double u, double count) {
    const double k = std::floor(u);
    return static_cast<std::size_t>(k > 0.0 ? std::min(k, count - 1.0) : 0.0);
  };
  const auto column_of = [&](double x) {
    double u = (x - x0) / cell;
    if (box.periodic_x) {
      u = std::fmod(u, columns_wide);
      if (u < 0.0) u += columns_wide;
    }
    return index_of(u, columns_wide);
  };
  const auto row_of = [&](double y) { return index_of((y - y_lo) / cell, rows_high); };
  std::vector<std::uint32_t> start(columns * rows + 1, 0), items;
  std::vector<std::size_t> cell_of(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (p.radius[i] <= large) ++start[(cell_of[i] = row_of(p.y[i]) * columns + column_of(p.x[i])) + 1];
  for (std::size_t c = 0; c < columns * rows; ++c) start[c + 1] += start[c];
  items.resize(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    if (p.radius[i] <= large) items[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  for (std::size_t i = 0; i < n; ++i) {
    if (p.radius[i] > large) continue;
    const std::size_t ri = cell_of[i] / columns, ci = cell_of[i] % columns;
    for (long long dr = -1; dr <= 1; ++dr)
      for (long long dc = -1; dc <= 1; ++dc) {
        const long long r = static_cast<long long>(ri) + dr;
        long long c = static_cast<long long>(ci) + dc;
        if (r < 0 || r >= static_cast<long long>(rows)) continue;
        if (box.periodic_x)
          c = (c + static_cast<long long>(columns)) % static_cast<long long>(columns);
        else if (c < 0 || c >= static_cast<long long>(columns))
          continue;
        const std::size_t k = static_cast<std::size_t>(r) * columns + static_cast<std::size_t>(c);
        for (std::uint32_t m = start[k]; m < start[k + 1]; ++m)
          if (items[m] > i) check_pair(i, items[m]);
      }
  }
}

// World::restore looks springs up by binary search, so they must be sorted
// and unique, as World::state() produces them.
void check_springs(const std::string& path, const std::vector<SpringMemory>& springs,
                   std::size_t n) {
  for (std::size_t k = 0; k < springs.size(); ++k) {
    const SpringMemory& s = springs[k];
    const std::string which = "spring " + std::to_string(k) + " (ids " + std::to_string(s.id_a) +
                              ", " + std::to_string(s.id_b) + ")";
    if (s.id_a >= n || s.id_b >= n)
      fail(path,
           "invalid value: " + which + " refers to an id >= particle count " + std::to_string(n));
    if (s.id_a >= s.id_b) fail(path, "invalid value: " + which + " does not have id_a < id_b");
    if (!std::isfinite(s.xi)) fail(path, "invalid value: " + which + " has a non-finite xi");
    if (k > 0) {
      const SpringMemory& prev = springs[k - 1];
      if (prev.id_a > s.id_a || (prev.id_a == s.id_a && prev.id_b >= s.id_b))
        fail(path, "invalid value: " + which + " is out of order or repeated");
    }
  }
}

// Kind bytes are checked before they become enum values.
std::vector<Kind> decode_kinds(const std::string& path, Reader& r, std::size_t n) {
  std::vector<std::uint8_t> raw;
  r.get_array(raw, n);
  std::vector<Kind> kinds(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (raw[i] >= kNumKinds)
      fail(path, "invalid value: " + at_particle("kind", i) + " has kind byte " +
                     std::to_string(raw[i]) + ", valid kinds are 0.." +
                     std::to_string(kNumKinds - 1));
    kinds[i] = static_cast<Kind>(raw[i]);
  }
  return kinds;
}

BedFile decode_payload(const std::string& path, const Bytes& bytes, const Header& h) {
  const auto n = static_cast<std::size_t>(h.particles);
  BedFile bed;
  bed.box = Box{.periodic_x = h.periodic_x == 1, .x_min = h.x_min, .width = h.width};
  bed.state.time = h.time;
  bed.state.steps = h.steps;
  bed.state.builds_since_sort = h.builds_since_sort;
  Reader r(bytes, header_size_of(h.version));
  Particles& p = bed.state.particles;
  for (const DoubleArray& a : kDoubleArrays) r.get_array(p.*a.member, n);
  if (h.version >= 2) {
    r.get_array(bed.state.x_at_build, n);
    r.get_array(bed.state.y_at_build, n);
  } else {  // no clock stored: as if the lists had just been built
    bed.state.x_at_build = p.x;
    bed.state.y_at_build = p.y;
  }
  r.get_array(p.id, n);
  p.kind = decode_kinds(path, r, n);
  bed.state.springs.resize(static_cast<std::size_t>(h.springs));
  for (SpringMemory& s : bed.state.springs) {
    s.id_a = r.get<std::uint32_t>();
    s.id_b = r.get<std::uint32_t>();
    s.xi = r.get<double>();
  }
  bed.preparation = r.get_string(static_cast<std::size_t>(h.preparation_size));
  bed.summary = r.get_string(static_cast<std::size_t>(h.summary_size));
  check_particles(path, p);
  check_overlaps(path, p, bed.box);
  check_clock(path, bed.state);
  check_springs(path, bed.state.springs, n);
  return bed;
}

// Refuses to write what read_bed_file would refuse to read back.
void check_state(const std::string& path, const BedFile& bed) {
  check_writable(path, bed);
  try {
    check_header_values(path, header_of(bed));
    const Particles& p = bed.state.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (static_cast<int>(p.kind[i]) >= kNumKinds)
        fail(path, "invalid value: " + at_particle("kind", i) + " is out of range");
    check_particles(path, p);
    check_clock(path, bed.state);
    check_springs(path, bed.state.springs, p.size());
  } catch (const BedFileError& e) {
    throw BedFileError(std::string(e.what()) +
                       " (refusing to write a bed file that would not read back)");
  }
}

// The checks of read_bed_file, in the order the header comment gives.
BedFile parse_bytes(const std::string& path, const Bytes& bytes) {
  check_preamble(path, bytes);
  const Header header = parse_header(bytes);
  check_size(path, header, bytes.size());
  check_checksum(path, bytes);
  check_header_values(path, header);
  return decode_payload(path, bytes, header);
}

}  // namespace

void write_bed_file(const std::string& path, const BedFile& bed) {
  check_state(path, bed);
  const Bytes bytes = encode(bed);
  try {
    write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  } catch (const FileWriteError& e) {
    throw BedFileError(e.what());  // the same message, path first, as the other bed-file errors
  }
}

std::string bed_file_bytes(const BedFile& bed, const std::string& name) {
  check_state(name, bed);
  const Bytes bytes = encode(bed);
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

BedFile read_bed_file(const std::string& path) { return parse_bytes(path, read_whole_file(path)); }

BedFile parse_bed_file(std::string_view bytes, const std::string& name) {
  return parse_bytes(name, Bytes(bytes.begin(), bytes.end()));
}

std::uint64_t checksum64(std::string_view bytes) {
  return fnv1a(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
}

std::string content_hash(const std::string& text) {
  return hex16(fnv1a(reinterpret_cast<const unsigned char*>(text.data()), text.size()));
}

}  // namespace crater::sim
