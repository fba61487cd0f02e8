#pragma once
// Runs a model recipe (kind = "poncelet"): the curves d(H) of Eq. (10) for
// each density ratio and shape, as CSV and as log-log charts (the paper's Fig. 3).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "render/chart.hpp"
#include "workbench/files/json_writer.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

// The model's curves, computed once for the run folder and for the
// workbench, which redraws them as the model's keys are edited.
struct PonceletFigure {
  std::vector<std::pair<std::string, render::LineChart>> charts;  // by shape: "3d", "2d"
  std::string csv;             // poncelet_curves.csv (without the schema line)
  files::JsonObject curves;    // summary.json's "curves"
};

PonceletFigure poncelet_figure(const recipe::PonceletRecipe& model);

void run_poncelet_recipe(const recipe::Recipe& r, const std::filesystem::path& run_dir);

}  // namespace crater::runs
