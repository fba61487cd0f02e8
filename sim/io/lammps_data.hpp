#pragma once
// LAMMPS data files (the text format of read_data / write_data) for 2D
// granular scenes: `atom_style sphere`, an orthogonal box, atoms and
// optionally their velocities. What crater needs to hand a bed to LAMMPS and
// take one back; nothing else of the format (bonds, other atom styles,
// triclinic boxes) is read, and a file that has it is refused, not skimmed.
//
//   TITLE LINE (free text; crater writes "crater scene: boundary p m p; ...")
//
//   N atoms
//   T atom types
//   xlo xhi xlo xhi
//   ylo yhi ylo yhi
//   zlo zhi zlo zhi           (2d: the atoms sit at z = 0 inside it)
//
//   Atoms # sphere
//
//   id type diameter density x y z [ix iy iz]      (N lines)
//
//   Velocities
//
//   id vx vy vz wx wy wz                           (N lines, optional)
//
// Density in 2d is mass per AREA (LAMMPS's documented 2d reading of the
// column): m = density · π r². See lammps_bed.hpp for what crater makes of it,
// and tests/bench/lammps/README.md for the LAMMPS version that reads it as a
// 3d density and the `set density/disc` the deck applies then.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace crater::sim {

struct LammpsAtom {
  std::int64_t id = 0;
  int type = 1;
  double diameter = 1.0;
  double density = 1.0;  // mass per area (2d)
  double x = 0.0, y = 0.0;
  int image_x = 0;        // periodic image in x (iy and iz must be 0: y and z are not periodic)
  double vx = 0.0, vy = 0.0, omega = 0.0;  // omega: the z component, the only one in 2d
};

struct LammpsData {
  std::string title;
  int atom_types = 1;
  double xlo = 0.0, xhi = 1.0, ylo = 0.0, yhi = 1.0, zlo = -0.5, zhi = 0.5;
  std::vector<LammpsAtom> atoms;  // in file order
  bool has_velocities = false;
  // Boundary flags as LAMMPS spells them ("p m p"): a data file does not
  // carry them (they belong to the input's `boundary` command), so the reader
  // takes them from a "boundary X Y Z" in the title (crater writes one) and
  // leaves this empty otherwise.
  std::string boundary;
};

// Every refusal of a data file. The message starts with "path:line: " (or
// "path: " for what concerns the whole file) and says what was expected.
struct LammpsDataError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads and checks a data file: every number parses in full and is finite,
// diameters and densities are positive, types are in 1..T, ids are unique,
// the Atoms section has exactly N lines of atom_style sphere, atoms sit at
// z = 0 with zero image flags in y and z, and a Velocities section (if any)
// lists every atom once, with no motion out of the plane.
LammpsData read_lammps_data(const std::string& path);
// The same from text already in memory; `name` stands for the file in messages.
LammpsData parse_lammps_data(std::string_view text, const std::string& name);

// The text of a data file (numbers with 17 significant digits, so every
// double reads back exactly), and its atomic write (sim/io/atomic_file.hpp).
std::string lammps_data_text(const LammpsData& data);
void write_lammps_data(const std::string& path, const LammpsData& data);

}  // namespace crater::sim
