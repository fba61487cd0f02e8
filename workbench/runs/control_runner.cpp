#include "workbench/runs/control_runner.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "render/render_error.hpp"
#include "sim/io/atomic_file.hpp"
#include "workbench/files/run_folder.hpp"
#include "workbench/runs/bed_runner.hpp"
#include "workbench/runs/impact_bed.hpp"
#include "workbench/runs/progress.hpp"
#include "workbench/runs/settled_bed.hpp"
#include "workbench/figures/bed_control.hpp"
#include "workbench/files/json_writer.hpp"
#include "workbench/files/output_schema.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

namespace {
// The release's own jolt (the bed's first step from rest) is not creep.
constexpr double kJoltTime = 1.0;  // [sqrt(d_g/g)]
}  // namespace

ControlRunResult run_control_recipe(const recipe::Recipe& r, const fs::path& run_dir, const fs::path& cache_dir) {
  ControlRunResult out;
  open_run_folder(run_dir, r);
  const auto start = std::chrono::steady_clock::now();
  ImpactBed bed = impact_bed(r, cache_dir);
  if (bed.interrupted) {
    out.interrupted = true;
    return out;
  }
  sim::World world = impact_world_on(bed, r);
  const RunPhysics physics = run_physics(r, world);
  std::fprintf(stderr, "control: no ball, the strike's bed and law (mu = %g) for %g; %s\n", r.material.grain.mu,
               r.run.max_time, describe(physics).c_str());
  Progress progress(r.run.max_time, r.progress_interval);
  out.control = sim::run_control(world, r.run, [&](const sim::World& w, double t, double, double) {
    return progress.update("control", t, w.steps());
  });
  progress.finish();
  if (out.control.interrupted) {
    out.interrupted = true;
    return out;
  }
  const sim::ControlResult& c = out.control;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const sim::ControlSample& last = c.samples.back();
  const double worst = c.max_abs_delta_potential();
  const double fastest = c.max_speed_after(kJoltTime);
  // The limit the strike's own check applies (settled_bed.hpp), here on the
  // measured |ΔU_g| instead of the probe's estimate.
  const CreepVerdict before = creep_verdict(r, bed.settling, bed.settling.bed_density);
  const bool creeps = worst > before.limit || fastest >= r.run.rest_speed;

  files::write_csv_file(files::run_folder::control(run_dir), figures::control_csv(c));
  try {
    figures::bed_control_chart((files::run_folder::control(run_dir)).string(), (files::run_folder::control_chart(run_dir)).string(),
                               fmt::format("Ball-free control: the strike's bed at μ = {:g}, no ball", r.material.grain.mu),
                               before.limit, r.run.rest_speed);
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "chart: not drawn (%s); control.csv is complete\n", e.what());
  }
  files::JsonObject control;
  control.add("duration", last.t)
      .add("delta_potential_final", last.delta_potential)
      .add("max_abs_delta_potential", worst)
      .add("grain_kinetic_final", last.grain_kinetic)
      .add("max_speed_after_first_time_unit", fastest)
      .add("rest_speed", r.run.rest_speed)
      .add("creep_limit", before.limit)
      .add("creeps", creeps);
  if (std::isfinite(last.dissipated))
    control.add("dissipated_final", last.dissipated)
        .add("elastic_change_final", last.elastic_change)
        .add("closure_residual_final", last.residual);
  files::JsonObject summary = files::versioned_json();
  summary.add("recipe", r.name).add("kind", "impact control").add("status", "completed");
  summary.add("control", control);
  add_run_physics(summary, physics);
  summary.add("bed", bed.info)
      .add("steps", static_cast<unsigned long long>(c.steps))
      .add("particles", static_cast<unsigned long long>(world.particles().size()))
      .add("wall_seconds", wall)
      .add("threads", world.threads());
  sim::write_file_atomic(files::run_folder::summary(run_dir), summary.str() + "\n");
  std::fprintf(stderr,
               "control: over %.1f the bed alone: Delta U_g = %+.4g (largest |Delta U_g| %.4g, limit %.3g), "
               "dissipated %.4g, fastest grain after t = %g %.3g (rest speed %g): %s\n",
               last.t, last.delta_potential, worst, before.limit, last.dissipated, kJoltTime, fastest,
               r.run.rest_speed, creeps ? "the bed CREEPS" : "the bed is at rest");
  return out;
}

}  // namespace crater::runs
