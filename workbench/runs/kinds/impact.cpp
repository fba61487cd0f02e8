// An impact recipe: one strike (or its ball-free control) on a settled bed.
#include "workbench/runs/impact_runner.hpp"
#include "workbench/runs/kinds/kinds.hpp"

namespace crater::runs::kinds {

namespace {
RunOutcome run(const recipe::Recipe& r, const std::filesystem::path& run_dir, const std::filesystem::path& cache) {
  return {run_impact_recipe(r, run_dir, cache).interrupted};
}
}  // namespace

const Kind impact{recipe::RecipeKind::Impact, "impact", "impacts", &run, LivePlay::StrikeBed};

}  // namespace crater::runs::kinds
