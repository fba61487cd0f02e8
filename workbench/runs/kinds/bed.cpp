// A bed recipe: the preparation protocol, its bed cached, its folder
// (bed.bed, summary.json, the timeline, frames when asked).
#include "workbench/runs/bed_runner.hpp"
#include "workbench/runs/kinds/kinds.hpp"

namespace crater::runs::kinds {

const Kind bed{recipe::RecipeKind::Bed, "bed", "beds", &run_with<&run_bed_recipe>, LivePlay::PrepareBed};

}  // namespace crater::runs::kinds
