#pragma once
// `crater export lammps BED_OR_RECIPE [--out DIR]`: the same scene for
// LAMMPS (sim/io/lammps_deck.hpp): DIR/scene.data and DIR/in.scene.
//   a bed file          its particles, with the schema's default physics and run.dt
//   a bed recipe        its bed (from the cache, prepared if needed), its
//                       [material] and [effects], at its preparation.dt
//   an impact recipe    its bed plus the ball exactly where run_impact
//                       releases it (sim::place_ball), moving down at v0, with
//                       the impact's physics, run.dt and a run of run.max_time
#include <filesystem>
#include <string>
#include <vector>

#include "sim/core/world.hpp"
#include "sim/io/lammps_deck.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

// The scene of an impact on `bed_world` (the bed in the impact's world, as
// impact_world_on makes it): the bed at rest and the ball placed as
// run_impact places it; a run of run.max_time, a track row every
// run.sample_interval.
sim::LammpsScene impact_scene(const sim::World& bed_world, const recipe::Recipe& r, const std::string& source);

struct LammpsExportArgs {
  std::string input;              // a bed file, or a bed or impact recipe
  std::string out;                // default out/lammps/<name>
  std::vector<std::string> sets;  // --set overrides of a recipe
  std::filesystem::path cache_dir;
};

// Writes the scene and prints what is and is not the same; returns the folder.
std::filesystem::path export_lammps(const LammpsExportArgs& args);

}  // namespace crater::runs
