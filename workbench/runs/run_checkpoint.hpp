#pragma once
// What the checkpoints of every run stage share (sim/io/checkpoint_file.hpp):
// the recipe and world they carry, and the checks before one is continued.
#include <filesystem>

#include "sim/io/checkpoint_file.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

// A checkpoint of the run of `r` at `world` as it is now; the stage's own
// progress and the runner's state are the caller's to fill.
sim::Checkpoint run_checkpoint(const recipe::Recipe& r, const sim::World& world, sim::CheckpointStage stage);

// The checkpoint in `file`, refused (sim::CheckpointError) unless it is of
// `stage` and of exactly the recipe `r` (its resolved text).
sim::Checkpoint read_run_checkpoint(const std::filesystem::path& file, const recipe::Recipe& r,
                                    sim::CheckpointStage stage);

}  // namespace crater::runs
