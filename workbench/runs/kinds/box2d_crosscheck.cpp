// A Box2D cross-check recipe: several drops on one bed, in Box2D and in crater.
#include "workbench/runs/box2d_crosscheck_runner.hpp"
#include "workbench/runs/kinds/kinds.hpp"

namespace crater::runs::kinds {

namespace {
RunOutcome run(const recipe::Recipe& r, const std::filesystem::path& run_dir, const std::filesystem::path& cache) {
  return {run_box2d_crosscheck_recipe(r, run_dir, cache).interrupted};
}
}  // namespace

const Kind box2d_crosscheck{recipe::RecipeKind::Box2dCrosscheck, "box2d", "cross-checks", &run, LivePlay::NotLive};

}  // namespace crater::runs::kinds
