#pragma once
// Bed files: a prepared granular bed (the evolving WorldState, the box, the
// recipe that prepared it and its diagnostics) stored in a versioned binary
// file, so a bed prepared once can be reused bit for bit by many impacts.
//
// Layout, format version 2. All integers are little-endian, doubles are
// IEEE-754 binary64 stored as their raw bytes (a round trip is bit-exact).
// n = particle count, m = spring count, P and S = lengths of the two texts.
//
//   offset  size  field
//   0       8     magic "CRATRBED" (no terminator)
//   8       4     u32 format version (= 2)
//   12      4     u32 header size in bytes (= 96, the offset of the payload)
//   16      8     u64 particle count n
//   24      8     u64 spring count m
//   32      1     u8  box.periodic_x (0 or 1)
//   33      7     zero padding
//   40      8     f64 box.x_min
//   48      8     f64 box.width
//   56      8     f64 time
//   64      8     u64 steps
//   72      8     u64 P, length of the preparation text
//   80      8     u64 S, length of the summary text
//   88      8     u64 list builds since the last spatial sort
//   96            payload:
//                   15 blocks of n f64, in this order: x, y, vx, vy, theta,
//                     omega, fx, fy, torque, radius, mass, inv_mass, inertia,
//                     inv_inertia, x_initial
//                   2 blocks of n f64: x_at_build, y_at_build (the positions
//                     the neighbour lists were last built at)
//                   n u32 id
//                   n u8  kind
//                   m springs of 16 bytes: u32 id_a, u32 id_b, f64 xi
//                   P bytes preparation text (UTF-8, no terminator)
//                   S bytes summary text (UTF-8, no terminator)
//   end-8   8     u64 FNV-1a 64 checksum of every preceding byte
//
// Total size = 96 + 141 n + 16 m + P + S + 8.
//
// Version 1 (still read) lacks the neighbour-list clock (WorldState's
// x_at_build, y_at_build, builds_since_sort): its header is 88 bytes, ending
// at S, and it has no position blocks of the lists (125 n). It reads as if
// the lists had just been built, so World::resume continues it to rounding,
// not bit for bit.
//
// The reader checks, in this order: the magic, the version, the header size,
// that the file size equals the size the header implies, the checksum, and
// then every value (kinds in range, finite numbers, positive radius, mass and
// inertia, ids a permutation of 0..n-1, springs sorted with id_a < id_b < n).
// The version is checked before the checksum because a later version may
// checksum differently. A file that fails any check is refused as a whole.
#include <stdexcept>
#include <string>
#include <string_view>

#include "sim/core/box.hpp"
#include "sim/core/world.hpp"

namespace crater::sim {

inline constexpr std::uint32_t kBedFileVersion = 2;

struct BedFile {
  WorldState state;
  Box box;
  std::string preparation;  // the resolved TOML text of the recipe that prepared the bed
  std::string summary;      // JSON text of its diagnostics, may be empty
};

// Every failure to write or read a bed file. The message starts with the path.
struct BedFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Writes atomically (sim/io/atomic_file.hpp: a temporary beside `path`,
// fsync, rename), so a reader never sees a half-written file and a failed
// write leaves any previous file at `path` intact (and no temporary behind).
void write_bed_file(const std::string& path, const BedFile& bed);

// Reads and verifies a bed file (see the layout above); throws BedFileError
// saying exactly what is wrong.
BedFile read_bed_file(const std::string& path);
// The same checks on a file's bytes already in memory (a checkpoint's world,
// a fuzzer's input); `name` stands for the file in messages.
BedFile parse_bed_file(std::string_view bytes, const std::string& name);
// A bed file's bytes, checked as write_bed_file checks a state: a checkpoint
// carries its world as a bed file inside it.
std::string bed_file_bytes(const BedFile& bed, const std::string& name);

// The FNV-1a 64 hash bed files and checkpoints end with: any change of a
// single byte changes it.
std::uint64_t checksum64(std::string_view bytes);

// 16 lowercase hex digits of the FNV-1a 64 hash of `text` (the checksum of the
// bed files): names cached beds by the text of the recipe that prepared them.
std::string content_hash(const std::string& text);

}  // namespace crater::sim
