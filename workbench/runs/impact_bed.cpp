#include "workbench/runs/impact_bed.hpp"

#include <fmt/format.h>

#include <cstdio>

#include "sim/protocols/impact.hpp"
#include "workbench/runs/bed_runner.hpp"
#include "workbench/runs/settled_bed.hpp"
#include "workbench/runs/run_log.hpp"

namespace crater::runs {

namespace {

void report_removed_balls(std::size_t removed, files::JsonObject& info) {
  if (removed == 0) return;
  runs::say("bed: removed the ball%s of an earlier run from the bed; the new ball strikes its crater\n",
               removed > 1 ? "s" : "");
  info.add("removed_projectiles", static_cast<unsigned long long>(removed));
}

// The bed as stored: its file (read and checksummed when the recipe loaded)
// or its recipe's, from the cache or prepared now.
ImpactBed stored_bed(const recipe::Recipe& r, const std::filesystem::path& cache_dir) {
  ImpactBed out;
  if (!r.bed_file.empty()) {
    recipe::bed_file_of(r);  // rethrows what stopped it from loading
    out.bed = r.loaded_bed.file;
    runs::say("bed: the bed file %s (%zu particles)\n", r.bed_file.c_str(),
                 out.bed->state.particles.size());
    out.info.add("file", r.bed_file);
    return out;
  }
  const recipe::Recipe& bed_recipe = recipe::bed_of(r);
  out.bed = std::make_shared<const sim::BedFile>(obtain_bed(bed_recipe, cache_dir, &out.from_cache, &out.interrupted));
  out.info.add("recipe", r.bed_recipe).add("cache_key", bed_cache_key(bed_recipe)).add("from_cache", out.from_cache);
  return out;
}

}  // namespace

ImpactBed impact_bed(const recipe::Recipe& r, const std::filesystem::path& cache_dir) {
  ImpactBed out = stored_bed(r, cache_dir);
  if (out.interrupted || !r.settle_enabled) {
    if (!out.interrupted)
      runs::say("bed: settle.enabled = false: struck as stored (it creeps if it was made with more "
                           "friction than the strike's)\n");
    out.info.add("settled", false);
    return out;
  }
  const SettledBed settled = settle_for_strike(r, out.bed, struck_bed_key(r), cache_dir);
  if (settled.interrupted) {
    out.interrupted = true;
    return out;
  }
  out.bed = settled.bed;
  out.settled = true;
  report_removed_balls(settled.removed_projectiles, out.info);
  out.settling = settled.record;
  const CreepVerdict v = creep_verdict(r, settled.record, settled.record.bed_density);
  runs::say("bed: %s%s\n", v.creeps ? "warning: " : "", v.text.c_str());
  files::JsonObject settling = settle_json(settled.record);
  settling.add("from_cache", settled.from_cache)
      .add("creep_estimate", v.estimate)
      .add("creep_limit_before_run", v.limit)
      .add("creeps_before_run", v.creeps);
  out.info.add("settled", true).add("settling", settling);
  return out;
}

sim::World impact_world_on(ImpactBed& bed, const recipe::Recipe& r) {
  sim::World world = sim::impact_world(bed.bed->state, bed.bed->box, r.material, r.effects, r.run);
  report_removed_balls(world.remove_kind(sim::Kind::Projectile), bed.info);  // none left if it was settled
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

}  // namespace crater::runs
