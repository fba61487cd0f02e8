// A Box2D cross-check recipe: several drops on one bed, in Box2D and in crater.
#include "workbench/runs/box2d_crosscheck_runner.hpp"
#include "workbench/runs/kinds/kinds.hpp"

namespace crater::runs::kinds {

const Kind box2d_crosscheck{recipe::RecipeKind::Box2dCrosscheck, "box2d", "cross-checks", &run_with<&run_box2d_crosscheck_recipe>, LivePlay::NotLive};

}  // namespace crater::runs::kinds
