#pragma once
// Runs an impact recipe: takes its bed from the cache (preparing it once if
// needed), drops the ball, and writes track.csv, energy.csv and summary.json.
#include <filesystem>

#include "sim/protocols/impact.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

struct ImpactRunResult {
  bool interrupted = false;
  sim::ImpactResult impact;
};

ImpactRunResult run_impact_recipe(const recipe::Recipe& r, const std::filesystem::path& run_dir,
                                  const std::filesystem::path& cache_dir);

// The ball's track as CSV: t, s, ṡ, s̈ (energy.csv: figures/energy_partition.hpp).
std::string track_csv(const sim::ImpactResult& r);

}  // namespace crater::runs
