// A bed recipe: the preparation protocol, its bed cached, its folder
// (bed.bed, summary.json, the timeline, frames when asked).
#include "workbench/runs/bed_runner.hpp"
#include "workbench/runs/kinds/kinds.hpp"

namespace crater::runs::kinds {

namespace {
RunOutcome run(const recipe::Recipe& r, const std::filesystem::path& run_dir, const std::filesystem::path& cache) {
  return {run_bed_recipe(r, run_dir, cache).interrupted};
}
}  // namespace

const Kind bed{recipe::RecipeKind::Bed, "bed", "beds", &run, LivePlay::PrepareBed};

}  // namespace crater::runs::kinds
