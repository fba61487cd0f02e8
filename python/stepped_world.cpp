#include "python/stepped_world.hpp"

#include <stdexcept>
#include <string>

#include "python/stop_on_sigint.hpp"
#include "workbench/runs/bed_runner.hpp"
#include "workbench/runs/impact_bed.hpp"

namespace crater::python {

SteppedWorld::SteppedWorld(sim::World world) : world_(std::make_unique<sim::World>(std::move(world))) {}

std::unique_ptr<SteppedWorld> SteppedWorld::from_recipe(const recipe::Recipe& r,
                                                        const std::filesystem::path& cache_dir) {
  const auto stopped = [&] { return StopRequested(r.path + ": stopped while its bed was being made"); };
  if (r.kind == recipe::RecipeKind::Bed) {
    bool from_cache = false, interrupted = false;
    const sim::BedFile bed = runs::obtain_bed(r, cache_dir, &from_cache, &interrupted);
    if (interrupted) throw stopped();
    return std::unique_ptr<SteppedWorld>(
        new SteppedWorld(runs::world_from_bed(bed, r.material, r.effects, r.preparation.step.dt)));
  }
  if (r.kind != recipe::RecipeKind::Impact || r.impact_control)
    throw std::invalid_argument(r.path + ": a '" + recipe::to_string(r.kind) + "' recipe" +
                                (r.impact_control ? " with impact.control = true" : "") +
                                " has no world to step; give an impact or a bed recipe (or a bed file)");
  runs::ImpactBed bed = runs::impact_bed(r, cache_dir);
  if (bed.interrupted) throw stopped();
  std::unique_ptr<SteppedWorld> w(new SteppedWorld(runs::impact_world_on(bed, r)));
  w->release_ = std::make_unique<sim::ImpactRun>(*w->world_, r.impact, r.run);
  return w;
}

std::unique_ptr<SteppedWorld> SteppedWorld::from_bed(const sim::BedFile& bed, const recipe::Recipe* law) {
  if (!law) return std::unique_ptr<SteppedWorld>(new SteppedWorld(runs::world_under_default_law(bed)));
  if (law->kind == recipe::RecipeKind::Bed)
    return std::unique_ptr<SteppedWorld>(
        new SteppedWorld(runs::world_from_bed(bed, law->material, law->effects, law->preparation.step.dt)));
  if (law->kind == recipe::RecipeKind::Impact)
    return std::unique_ptr<SteppedWorld>(
        new SteppedWorld(sim::impact_world(bed.state, bed.box, law->material, law->effects, law->run)));
  throw std::invalid_argument(law->path + ": a '" + recipe::to_string(law->kind) +
                              "' recipe carries no contact law for a bed; give an impact or a bed recipe");
}

std::optional<std::uint32_t> SteppedWorld::ball_id() const {
  if (!release_) return std::nullopt;
  return release_->progress().ball_id;
}

std::optional<double> SteppedWorld::release_time() const {
  if (!release_) return std::nullopt;
  return release_->progress().t_release;
}

}  // namespace crater::python
