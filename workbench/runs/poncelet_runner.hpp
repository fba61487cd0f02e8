#pragma once
// Runs a model recipe (kind = "poncelet"): the curves d(H) of Eq. (10) for
// each density ratio and shape, as CSV and as log-log charts (the paper's Fig. 3).
#include <filesystem>

#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

void run_poncelet_recipe(const recipe::Recipe& r, const std::filesystem::path& run_dir);

}  // namespace crater::runs
