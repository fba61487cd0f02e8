// An impact recipe: one strike (or its ball-free control) on a settled bed.
#include "workbench/runs/impact_runner.hpp"
#include "workbench/runs/kinds/kinds.hpp"

namespace crater::runs::kinds {

const Kind impact{recipe::RecipeKind::Impact, "impact", "impacts", &run_with<&run_impact_recipe>, LivePlay::StrikeBed};

}  // namespace crater::runs::kinds
