#include "workbench/runs/lammps_import.hpp"

#include <cstdio>
#include <filesystem>

#include "sim/io/bed_file.hpp"
#include "sim/io/lammps_bed.hpp"
#include "sim/io/lammps_data.hpp"
#include "workbench/files/output_folder.hpp"

namespace crater::runs {

void import_lammps(const LammpsImportArgs& args) {
  const sim::LammpsData data = sim::read_lammps_data(args.data_file);
  sim::LammpsImportOptions o;
  o.fixed_types = args.fixed_types;
  o.projectile_types = args.projectile_types;
  // A file crater wrote names its types in its title; anyone else's says
  // nothing, and every type is a free grain unless the options say otherwise.
  const bool crater_file = sim::crater_types_in(data);
  if (crater_file && o.fixed_types.empty() && o.projectile_types.empty()) {
    o.fixed_types = {sim::kLammpsFixedType};
    o.projectile_types = {sim::kLammpsProjectileType};
  }
  o.floor_y = args.floor_y;
  o.floor_diameter = args.floor_diameter;
  o.boundary = args.boundary;
  o.keep_velocities = !args.zero_velocities;
  const sim::LammpsImport imported = sim::bed_from_lammps(data, o, args.data_file);
  std::fprintf(stderr, "import: %s: %zu atoms, %d atom types, box x [%g, %g]%s\n", args.data_file.c_str(),
               data.atoms.size(), data.atom_types, data.xlo, data.xhi,
               crater_file ? " (written by crater: types 1 grain, 2 fixed, 3 projectile)" : "");
  for (const std::string& line : imported.report) std::fprintf(stderr, "import: %s\n", line.c_str());
  if (const auto folder = std::filesystem::path(args.out).parent_path(); !folder.empty())
    files::ensure_writable_dir(folder);
  sim::write_bed_file(args.out, imported.bed);
  std::fprintf(stderr, "import: wrote %s (%zu particles); strike it with impact.bed_file = \"%s\"\n",
               args.out.c_str(), imported.bed.state.particles.size(), args.out.c_str());
}

}  // namespace crater::runs
