#include "workbench/runs/run_checkpoint.hpp"

namespace crater::runs {

sim::Checkpoint run_checkpoint(const recipe::Recipe& r, const sim::World& world, sim::CheckpointStage stage) {
  sim::Checkpoint c;
  c.recipe = recipe::resolved_toml(r);
  c.recipe_path = r.path;
  c.stage = stage;
  c.world.state = world.state();
  c.world.box = world.config().box;
  c.ledger = world.ledger_state();
  return c;
}

sim::Checkpoint read_run_checkpoint(const std::filesystem::path& file, const recipe::Recipe& r,
                                    sim::CheckpointStage stage) {
  sim::Checkpoint c = sim::read_checkpoint(file.string());
  if (c.stage != stage)
    throw sim::CheckpointError(file.string() + (stage == sim::CheckpointStage::Impact
                                                    ? ": a bed preparation's checkpoint, not an impact's: not continued"
                                                    : ": an impact's checkpoint, not a bed preparation's: not continued"));
  if (c.recipe != recipe::resolved_toml(r))
    throw sim::CheckpointError(file.string() + ": written by another recipe than the run folder's "
                                               "recipe.resolved.toml: not continued");
  return c;
}

}  // namespace crater::runs
