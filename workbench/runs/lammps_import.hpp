#pragma once
// `crater import lammps DATAFILE --out BED`: a LAMMPS data file (atom_style
// sphere, 2d, periodic in x) becomes a crater bed file, which an impact
// recipe can strike (impact.bed_file). What the data file cannot say (which
// types are the floor, a granular wall, the boundary) comes from options;
// every decision is printed.
#include <optional>
#include <string>
#include <vector>

namespace crater::runs {

struct LammpsImportArgs {
  std::string data_file;
  std::string out;                      // the bed file to write
  std::vector<int> fixed_types;         // --fixed-types
  std::vector<int> projectile_types;    // --projectile-types
  std::optional<double> floor_y;        // --floor-y: a fix wall/gran yplane at this height
  double floor_diameter = 1.0;          // --floor-diameter
  std::string boundary;                 // --boundary "p m p": the input's, over the title's
  bool zero_velocities = false;         // --zero-velocities: ignore a Velocities section
};

// Reads, converts, writes; throws sim::LammpsDataError for a file (or
// options) it refuses, sim::FileWriteError when the bed cannot be written.
void import_lammps(const LammpsImportArgs& args);

}  // namespace crater::runs
