#pragma once
// A world's particles as a LAMMPS text dump, the trajectory format OVITO
// reads (and LAMMPS writes with `dump custom`): one capture per file,
//
//   ITEM: TIME / ITEM: TIMESTEP / ITEM: NUMBER OF ATOMS /
//   ITEM: BOX BOUNDS pp mm pp (x periodic; an open x is "mm") /
//   ITEM: ATOMS id type x y z vx vy vz radius omegaz
//
// in the columns the deck of `crater export lammps` dumps too (lammps_deck.hpp),
// so a crater run and the same scene in LAMMPS open side by side. Atoms are
// sorted by id (crater's stable id + 1) and typed as in lammps_bed.hpp (1
// free grain, 2 fixed, 3 the projectile), plus 4 for a wall grain, which
// only a bed preparation has and the deck never carries. Numbers are written
// with the shortest text that reads back to the same double, so a dump
// parses back to the state bit for bit. The box is the exported data
// file's (lammps_bounds).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sim/core/world.hpp"

namespace crater::sim {

inline constexpr const char* kLammpsDumpColumns = "id type x y z vx vy vz radius omegaz";
inline constexpr int kLammpsWallType = 4;

std::string lammps_dump_text(const World& world, std::uint64_t step, double time);
// Written atomically (sim/io/atomic_file.hpp).
void write_lammps_dump(const std::string& path, const World& world, std::uint64_t step, double time);

// One frame of a dump, as read.
struct LammpsDumpFrame {
  bool has_time = false;  // an ITEM: TIME (LAMMPS writes one with dump_modify time yes)
  double time = 0.0;
  std::uint64_t step = 0;
  std::string bounds;     // the flags after BOX BOUNDS, "pp mm pp"
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0, zlo = 0, zhi = 0;
  std::vector<std::string> columns;          // after ITEM: ATOMS
  std::vector<std::vector<double>> atoms;    // one row per atom, in file order

  // The index of a column; LammpsDataError naming it when the dump has none.
  std::size_t column(std::string_view name) const;
  // One column over every atom.
  std::vector<double> values(std::string_view name) const;
};

// Every frame of a dump file (LAMMPS may put several in one file; crater
// writes one). Refused with LammpsDataError ("path:line: ..."): an item out
// of order or missing, a number that does not parse in full, a row whose
// field count differs from the ATOMS header's, fewer rows than NUMBER OF ATOMS.
std::vector<LammpsDumpFrame> read_lammps_dump(const std::string& path);
std::vector<LammpsDumpFrame> parse_lammps_dump(std::string_view text, const std::string& name);

}  // namespace crater::sim
