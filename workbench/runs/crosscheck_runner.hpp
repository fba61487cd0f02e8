#pragma once
// Runs a cross-check recipe (kind = "crosscheck"): the impact its [impact],
// [material], [run] describe, first in crater (run_impact, to rest or
// run.max_time) and then in LAMMPS (the exported scene, for as many steps as
// crater took, `lmp` as a child process on one core), and writes both tracks
// on one chart, K_g(t) of both, and a table of depth, stopping time, kinetic
// energy and wall time (comparison.csv, comparison.md).
#include <filesystem>
#include <vector>

#include "workbench/figures/crosscheck.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

struct CrosscheckRunResult {
  bool interrupted = false;
  std::vector<figures::EngineRun> runs;  // crater, then LAMMPS
};

CrosscheckRunResult run_crosscheck_recipe(const recipe::Recipe& r, const std::filesystem::path& run_dir,
                                          const std::filesystem::path& cache_dir);

}  // namespace crater::runs
