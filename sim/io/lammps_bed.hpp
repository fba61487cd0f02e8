#pragma once
// A crater scene as a LAMMPS data file (lammps_data.hpp), and a data file as
// a crater bed file (bed_file.hpp): the two directions of
// `crater export lammps` and `crater import lammps`.
//
// Atom types. crater writes one type per kind LAMMPS must treat apart: 1 free
// grain, 2 fixed (the floor, frozen by the deck), 3 the projectile. Atom id =
// crater's stable particle id + 1, so a LAMMPS dump finds its particle.
//
// Mass. The density column is mass per area: m = ρ π r². crater's grains have
// ρ = 4/π (kGrainDensity: a grain of diameter 1 has mass 1, crater's unit of
// mass), and a particle's mass is stored per particle, so the import keeps
// whatever the file gives; a bed of another density is reported as such.
//
// What a data file cannot carry: the boundary (periodic x is taken from the
// title crater writes, or assumed and said), the tangential spring history
// (an imported bed starts with none, as LAMMPS starts every spring at zero),
// the grains' orientation θ and their initial x (both start fresh), and a
// granular wall (`fix wall/gran ... yplane`), which the import can replace
// by a row of fixed grains (LammpsImportOptions::floor_y).
#include <optional>
#include <string>
#include <vector>

#include "sim/core/box.hpp"
#include "sim/core/particles.hpp"
#include "sim/io/bed_file.hpp"
#include "sim/io/lammps_data.hpp"

namespace crater::sim {

inline constexpr int kLammpsGrainType = 1;
inline constexpr int kLammpsFixedType = 2;
inline constexpr int kLammpsProjectileType = 3;
inline constexpr int kLammpsTypes = 3;

// The atom type of a kind; a wall grain has none in the deck (std::invalid_argument).
int lammps_type(Kind k);

// The title crater writes; the reader takes the boundary from it, and the
// import the meaning of the types (crater_types_in).
std::string crater_lammps_title(const Box& box);
// Whether a data file's title says it was written by crater (so its types
// are crater's: 2 fixed, 3 projectile).
bool crater_types_in(const LammpsData& data);

// The box LAMMPS is given for these particles: in x the period (or, in an
// open box, the particles' extent and a grain beyond), in y their extent
// and a grain beyond (the deck's y boundary is shrink-wrapped anyway).
struct LammpsBounds {
  double xlo, xhi, ylo, yhi;
};
LammpsBounds lammps_bounds(const Particles& p, const Box& box);

// Particles (with their velocities) and box as a data file. y bounds enclose
// every particle with a margin of one grain (the deck's y boundary is
// shrink-wrapped anyway). Wall grains are refused (std::invalid_argument):
// they are driven, and the deck has nothing to drive them with.
LammpsData lammps_data_of(const Particles& p, const Box& box);

struct LammpsImportOptions {
  std::vector<int> fixed_types;       // atoms of these types become fixed grains
  std::vector<int> projectile_types;  // and of these the projectile
  // A flat wall at y = floor_y (LAMMPS `fix wall/gran ... yplane floor_y`)
  // becomes a row of fixed grains of floor_diameter spanning the box, their
  // tops at floor_y, so a grain resting on the wall rests on the row.
  std::optional<double> floor_y;
  double floor_diameter = 1.0;
  // Boundary flags ("p m p") of the input that ran the file: they override
  // the ones crater's title carries; with neither, x is taken as periodic.
  std::string boundary;
  bool keep_velocities = true;  // from the Velocities section, if there is one
};

struct LammpsImport {
  BedFile bed;
  std::vector<std::string> report;  // what was done, one line each, for the command's output
};

// The bed of a data file. `source` names the file in messages and in the
// bed's preparation text. Refused (LammpsDataError, the message starting with
// `source`): an x boundary that is not periodic, a type list naming a type
// outside 1..T or naming one type twice, a grain whose centre lies below the
// floor wall, or a floor diameter that is not positive.
LammpsImport bed_from_lammps(const LammpsData& data, const LammpsImportOptions& options,
                             const std::string& source);

}  // namespace crater::sim
