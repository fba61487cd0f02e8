// A cross-check recipe: one impact in crater, then the same scene in LAMMPS.
#include "workbench/runs/crosscheck_runner.hpp"
#include "workbench/runs/kinds/kinds.hpp"

namespace crater::runs::kinds {

namespace {
RunOutcome run(const recipe::Recipe& r, const std::filesystem::path& run_dir, const std::filesystem::path& cache) {
  return {run_crosscheck_recipe(r, run_dir, cache).interrupted};
}
}  // namespace

const Kind crosscheck{recipe::RecipeKind::Crosscheck, "lammps", "cross-checks", &run, LivePlay::NotLive};

}  // namespace crater::runs::kinds
