// A model recipe: the curves of Eq. (10), no simulation (the paper's Fig. 3).
#include "workbench/runs/kinds/kinds.hpp"
#include "workbench/runs/poncelet_runner.hpp"

namespace crater::runs::kinds {

namespace {
RunOutcome run(const recipe::Recipe& r, const std::filesystem::path& run_dir, const std::filesystem::path&) {
  run_poncelet_recipe(r, run_dir);
  return {};
}
}  // namespace

const Kind poncelet{recipe::RecipeKind::Poncelet, "model", "models", &run, LivePlay::ModelCurves};

}  // namespace crater::runs::kinds
