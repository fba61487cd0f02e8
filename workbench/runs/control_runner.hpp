#pragma once
// Runs the ball-free control of an impact recipe (impact.control = true): the
// strike's settled bed under the strike's law with no ball, for run.max_time,
// and writes control.csv, its chart and summary.json with the verdict: does
// the bed, alone, move by more than the creep limit?
#include <filesystem>

#include "sim/protocols/bed_control.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

struct ControlRunResult {
  bool interrupted = false;
  sim::ControlResult control;
};

ControlRunResult run_control_recipe(const recipe::Recipe& r, const std::filesystem::path& run_dir,
                                    const std::filesystem::path& cache_dir);

}  // namespace crater::runs
