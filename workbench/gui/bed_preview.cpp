#include "workbench/gui/bed_preview.hpp"

#include <fmt/format.h>

#include <memory>

#include "sim/io/bed_file.hpp"
#include "sim/protocols/ball_placement.hpp"
#include "sim/protocols/impact.hpp"
#include "workbench/runs/bed_runner.hpp"
#include "workbench/runs/settled_bed.hpp"

namespace crater::gui {

namespace fs = std::filesystem;

BedCacheState impact_cache_state(const recipe::Recipe& r, const fs::path& cache_dir) {
  BedCacheState s;
  s.bed = !r.bed_file.empty() || fs::exists(runs::bed_cache_path(cache_dir, recipe::bed_of(r)));
  s.settled = !r.settle_enabled || fs::exists(runs::settled_bed_path(cache_dir, r, runs::struck_bed_key(r)));
  return s;
}

std::optional<runs::ImpactBed> cached_impact_bed(const recipe::Recipe& r, const fs::path& cache_dir) {
  const BedCacheState s = impact_cache_state(r, cache_dir);
  if (!s.bed || !s.settled) return std::nullopt;
  // Everything is on disk, so this only reads (a damaged entry would be
  // recomputed, as `crater run` does; that is the rare case).
  return runs::impact_bed(r, cache_dir);
}

std::optional<sim::World> cached_bed_world(const recipe::Recipe& r, const fs::path& cache_dir) {
  const fs::path cached = runs::bed_cache_path(cache_dir, r);
  if (!fs::exists(cached)) return std::nullopt;
  try {
    const sim::BedFile bed = sim::read_bed_file(cached.string());
    // Drawn only: the preparation's own step, so the world is a valid one.
    sim::ImpactControl control;
    control.step = r.preparation.step;
    return sim::impact_world(bed.state, bed.box, r.material, r.effects, control);
  } catch (const sim::BedFileError&) {
    return std::nullopt;  // Play prepares it afresh, as `crater run` would
  }
}

sim::World with_ball_at_release(const sim::World& bed, const sim::ImpactSpec& spec) {
  sim::World world = bed;
  sim::add_ball(world, sim::place_ball(world, spec));
  return world;
}

std::string bed_work_note(const recipe::Recipe& r, const BedCacheState& cached) {
  if (cached.bed && cached.settled) return "";
  if (cached.bed)
    return "the bed is cached but not yet settled under the strike's law: Play settles it first "
           "(until no grain moves), then releases the ball";
  const recipe::Recipe& bed = recipe::bed_of(r);
  return fmt::format("the bed is not in the cache: Play prepares it first ({} grains, {:g} (d_g/g)^1/2 of "
                     "preparation on the run's clock{}), then releases the ball",
                     bed.bed.n_grains, sim::planned_duration(bed.preparation),
                     r.settle_enabled ? ", then settling under the strike's law" : "");
}

}  // namespace crater::gui
