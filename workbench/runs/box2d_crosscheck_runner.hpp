#pragma once
// Runs a Box2D cross-check recipe (kind = "box2d_crosscheck"): every drop of
// box2d.drops on the recipe's bed, first in Box2D (sim/crosscheck, one core)
// and then in crater (run_impact with [material], [run], [effects]), and
// writes box2d_crosscheck.csv and .md (settled depth, settling time, final
// rotation of both engines and their differences), per drop both tracks
// (DROP_crater_track.csv, DROP_box2d_track.csv) and their chart (DROP.png).
#include <filesystem>
#include <vector>

#include "workbench/figures/box2d_crosscheck.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

struct Box2dCrosscheckResult {
  bool interrupted = false;
  std::vector<figures::DropComparison> drops;
};

Box2dCrosscheckResult run_box2d_crosscheck_recipe(const recipe::Recipe& r, const std::filesystem::path& run_dir,
                                                  const std::filesystem::path& cache_dir);

}  // namespace crater::runs
