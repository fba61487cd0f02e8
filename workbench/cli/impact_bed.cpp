#include "workbench/cli/impact_bed.hpp"

#include <fmt/format.h>

#include <cstdio>

#include "sim/protocols/impact.hpp"
#include "workbench/cli/bed_runner.hpp"

namespace crater::cli {

ImpactBed impact_bed(const recipe::Recipe& r, const std::filesystem::path& cache_dir) {
  ImpactBed out;
  if (!r.bed_file.empty()) {
    // Read and checksummed when the recipe loaded; a corrupt file was refused then.
    recipe::bed_file_of(r);  // rethrows what stopped it from loading
    out.bed = r.loaded_bed.file;
    std::fprintf(stderr, "bed: the bed file %s (%zu particles)\n", r.bed_file.c_str(),
                 out.bed->state.particles.size());
    out.info.add("file", r.bed_file);
    return out;
  }
  const recipe::Recipe& bed_recipe = recipe::bed_of(r);
  out.bed = std::make_shared<const sim::BedFile>(obtain_bed(bed_recipe, cache_dir, &out.from_cache, &out.interrupted));
  out.info.add("recipe", r.bed_recipe).add("cache_key", bed_cache_key(bed_recipe)).add("from_cache", out.from_cache);
  return out;
}

sim::World impact_world_on(ImpactBed& bed, const recipe::Recipe& r) {
  sim::World world = sim::impact_world(bed.bed->state, bed.bed->box, r.material, r.effects, r.run);
  const std::size_t removed = world.remove_kind(sim::Kind::Projectile);
  if (removed > 0) {
    std::fprintf(stderr, "bed: removed the ball%s of an earlier run from the bed; the new ball strikes its crater\n",
                 removed > 1 ? "s" : "");
    bed.info.add("removed_projectiles", static_cast<unsigned long long>(removed));
  }
  return world;
}

RunPhysics run_physics(const recipe::Recipe& r, const sim::World& world) {
  RunPhysics p;
  p.dt = world.dt();
  p.dt_over_tc = p.dt / recipe::lightest_contact_time(r);
  p.dt_mode = r.dt_auto ? "auto" : "explicit";
  p.kernel = world.kernel_name();
  return p;
}

std::string describe(const RunPhysics& p) {
  return fmt::format("dt = {:.6g} = t_c/{:.1f} ({}), kernel {}", p.dt, 1.0 / p.dt_over_tc, p.dt_mode, p.kernel);
}

void add_run_physics(files::JsonObject& summary, const RunPhysics& p) {
  summary.add("dt", p.dt).add("dt_over_tc", p.dt_over_tc).add("dt_mode", p.dt_mode).add("kernel", p.kernel);
}

}  // namespace crater::cli
