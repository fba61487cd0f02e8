// A cross-check recipe: one impact in crater, then the same scene in LAMMPS.
#include "workbench/runs/crosscheck_runner.hpp"
#include "workbench/runs/kinds/kinds.hpp"

namespace crater::runs::kinds {

const Kind crosscheck{recipe::RecipeKind::Crosscheck, "lammps", "cross-checks", &run_with<&run_crosscheck_recipe>, LivePlay::NotLive};

}  // namespace crater::runs::kinds
