#pragma once
// A model recipe (kind "poncelet", the paper's Fig. 3) in the workbench: its
// curves d(H) of Eq. (10), computed by runs::poncelet_figure (what `crater
// run` charts) and drawn at once; recomputed the first frame after a model
// key (model.A, model.B, the density ratios, the shape, ...) changes, since
// they are cheap and nothing has been simulated that an edit could contradict.
#include <string>

#include "workbench/recipe/recipe.hpp"
#include "workbench/runs/poncelet_runner.hpp"

namespace crater::gui {

class ModelCurves {
 public:
  // The curves of `model`, recomputed only when its keys differ from the last.
  const runs::PonceletFigure& figure(const recipe::PonceletRecipe& model);

 private:
  std::string keys_;  // the model's keys the figure was made from
  runs::PonceletFigure figure_;
};

// The model's charts, one a shape, filling the current window: the scene of a model recipe.
void draw_model_scene(ModelCurves& curves, const recipe::Recipe& r);

}  // namespace crater::gui
