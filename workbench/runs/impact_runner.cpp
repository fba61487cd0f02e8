#include "workbench/runs/impact_runner.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "sim/core/parallel/pair_sweep.hpp"
#include "sim/io/atomic_file.hpp"
#include "workbench/files/run_folder.hpp"
#include "workbench/runs/bed_runner.hpp"
#include "workbench/runs/control_runner.hpp"
#include "workbench/runs/frame_capture.hpp"
#include "workbench/runs/impact_bed.hpp"
#include "workbench/runs/impact_checkpoints.hpp"
#include "workbench/runs/progress.hpp"
#include "workbench/runs/settled_bed.hpp"
#include "workbench/runs/result_row.hpp"
#include "workbench/runs/state_captures.hpp"
#include "workbench/figures/energy_partition.hpp"
#include "workbench/files/json_writer.hpp"
#include "workbench/files/output_schema.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

std::string track_csv(const sim::ImpactResult& r) {
  std::string s = "t,s,s_dot,s_ddot\n";
  for (const auto& k : r.track) s += fmt::format("{},{},{},{}\n", k.t, k.s, k.s_dot, k.s_ddot);
  return s;
}

namespace {
// The energy sample at time t (the first at or after it): the shares when the
// ball stops, which the paper's chart shows, beside those at rest.
const sim::EnergySample& sample_at(const std::vector<sim::EnergySample>& samples, double t) {
  for (const sim::EnergySample& e : samples)
    if (e.t >= t) return e;
  return samples.back();
}
}  // namespace

ImpactRunResult run_impact_recipe(const recipe::Recipe& r, const fs::path& run_dir,
                                  const fs::path& cache_dir) {
  ImpactRunResult out;
  if (r.impact_control) {  // the ball-free control of this strike
    out.interrupted = run_control_recipe(r, run_dir, cache_dir).interrupted;
    return out;
  }
  open_run_folder(run_dir, r);
  ImpactCheckpoints checkpoints(r, run_dir);  // its clock times the run from here

  ImpactBed bed = impact_bed(r, cache_dir);
  out.interrupted = bed.interrupted;
  if (out.interrupted) {
    std::fprintf(stderr, "impact: no checkpoint: stopped while its bed was being made, which a rerun makes afresh "
                         "(its bed recipe, run by itself, can be continued)\n");
    return out;
  }

  sim::World world = impact_world_on(bed, r);
  const RunPhysics physics = run_physics(r, world);
  std::fprintf(stderr, "impact: D_b = %g, rho_b/rho_g = %g, v0 = %g at %g degrees from straight down, mu = %g "
               "(ball-grain %g); %s\n",
               r.impact.diameter, r.impact.density_ratio, r.impact.v0, r.impact.angle, r.material.grain.mu,
               r.material.projectile.mu, describe(physics).c_str());
  // Frame capture is attached only if the recipe asks for frames or snapshots.
  std::unique_ptr<FrameCapture> capture;
  if (r.frames.every > 0.0 || r.frames.snapshot_early >= 0.0 || r.frames.snapshot_late >= 0.0)
    capture = std::make_unique<FrameCapture>(r, run_dir);
  std::unique_ptr<StateCaptures> captures;
  if (StateCaptures::wanted(r)) captures = std::make_unique<StateCaptures>(r, run_dir);
  // A dump's time step counts from the release, as the exported LAMMPS deck's does.
  const auto step_of = [](const sim::World& w, double t) { return static_cast<std::uint64_t>(std::llround(t / w.dt())); };
  const sim::SampleHook on_sample =
      capture || captures ? sim::SampleHook([&](const sim::World& w, double t) {
        if (capture) capture->on_sample(w, t);
        if (captures) captures->on_sample(w, t, step_of(w, t));
      })
                          : sim::SampleHook{};
  const ImpactProbes probes{capture.get(), captures.get()};
  std::unique_ptr<sim::ImpactRun> run = checkpoints.start(world, on_sample, probes);
  Progress progress(r.run.max_time, r.progress_interval);
  out.impact = run->run(
      [&](const sim::World& w, double t, double s, double v) {
        return progress.update(fmt::format("s={:.2f} v={:.2f}", s, v), t, w.steps());
      },
      on_sample, [&](const sim::ImpactRun& at) { checkpoints.when_due(at, probes); });
  progress.finish();
  if (out.impact.interrupted) {
    out.interrupted = true;
    std::fprintf(stderr, "%s\n", checkpoints.on_interrupt(*run, probes).c_str());
    return out;
  }
  checkpoints.finished();
  if (captures) {
    const double t_end = world.time() - run->progress().t_release;
    captures->on_end(world, t_end, step_of(world, t_end));
  }
  const sim::ImpactResult& res = out.impact;
  // From the run's start (the bed's loading included), and of the runs it continues.
  const double wall = checkpoints.wall_seconds();

  files::JsonObject crater;
  crater.add("rim_height", res.crater.rim_height)
      .add("width", res.crater.width)
      .add("rim_left_x", res.crater.rim_left_x)
      .add("rim_right_x", res.crater.rim_right_x);
  files::JsonObject& bed_info = bed.info;
  bed_info.add("bulk_density", res.bed_density);

  // What the active region saved: the mean share of grains out of the step loop.
  const sim::ActiveRegionStats& region = world.active_region();
  files::JsonObject active;
  active.add("enabled", r.effects.freeze_at_rest)
      .add("mean_frozen_fraction",
           res.steps > 0 ? region.frozen_particle_steps /
                               (static_cast<double>(res.steps) * static_cast<double>(world.particles().size()))
                         : 0.0)
      .add("frozen_at_end", static_cast<unsigned long long>(region.frozen))
      .add("freezes", static_cast<unsigned long long>(region.freezes))
      .add("thaws", static_cast<unsigned long long>(region.thaws))
      .add("rebuilds", static_cast<unsigned long long>(region.rebuilds));

  files::JsonObject summary = files::versioned_json();
  summary.add("recipe", r.name).add("kind", to_string(r.kind)).add("status", "completed");
  summary.add("ended", res.at_rest ? "at_rest" : "max_time")
      .add("depth", res.depth)
      .add("H", res.H)
      .add("E0", res.E0)
      // d, H, s(t) and E0 = m_b g H share one reference (sim::BallPlacement::release_level).
      .add("depth_reference", "the ball's lowest point at release (the local surface it touches)")
      .add("release_level", res.release_level)
      .add("stopping_time", res.stopping_time)
      .add("peak_deceleration", res.peak_deceleration)
      .add("penetration_deceleration", res.penetration_deceleration)
      .add("penetration_fit_r2", res.penetration_fit_r2)
      .add("deceleration_cv", res.deceleration_cv)
      .add("crater", crater)
      .add("surface_height", res.surface0)
      .add("ball_mass", res.ball_mass)
      .add("placement_overlap", res.placement_overlap)
      .add("max_overlap", res.max_overlap)  // over every sample, any contact [d_g]
      .add("max_overlap_class", sim::to_string(res.max_overlap_class))
      .add("max_overlap_time", res.max_overlap_time);
  // The energy partition, if the recipe asks for it (output.energy).
  const bool energy = r.output_energy && res.energy_ledger;
  const sim::EnergySample& first = res.energy.front();
  const sim::EnergySample& last = res.energy.back();
  summary.add("energy", energy ? "on" : "off");
  if (energy) {
    // Highlights: the initial split, the peak of K_g, the worst residual.
    double kg_peak = 0.0, kg_peak_t = 0.0, worst_residual = 0.0;
    for (const auto& e : res.energy) {
      const double kg = e.grain_kinetic_trans + e.grain_kinetic_rot;
      if (kg > kg_peak) kg_peak = kg, kg_peak_t = e.t;
      worst_residual = std::max(worst_residual, std::fabs(e.residual));
    }
    files::JsonObject split;
    split.add("potential", first.ball_potential / res.E0).add("kinetic", first.ball_kinetic / res.E0);
    files::JsonObject peak;
    peak.add("value", kg_peak / res.E0).add("time", kg_peak_t);
    summary.add("initial_split", split)
        .add("grain_kinetic_peak", peak)
        .add("shares_at_stop", figures::energy_shares_json(sample_at(res.energy, res.stopping_time), res.E0))
        .add("final_shares", figures::energy_shares_json(last, res.E0))
        .add("closure_residual_over_E0", last.residual / res.E0)
        .add("max_abs_residual_over_E0", worst_residual / res.E0);
  }
  add_run_physics(summary, physics);
  if (bed.settled) {
    // Whether the bed alone would have moved by more than 1 % of this strike's E0.
    const CreepVerdict v = creep_verdict(r, bed.settling, bed.settling.bed_density, res.E0);
    files::JsonObject creep;
    creep.add("estimate", v.estimate).add("limit", v.limit).add("creeps", v.creeps);
    summary.add("bed_creep", creep);
    if (v.creeps) std::fprintf(stderr, "bed: warning: %s\n", v.text.c_str());
  }
  summary.add("bed", bed_info)
      .add("active_region", active)
      .add("simulated_time", res.duration)
      .add("steps", static_cast<unsigned long long>(res.steps))
      .add("particles", static_cast<unsigned long long>(world.particles().size()))
      .add("wall_seconds", wall)
      .add("steps_per_second", static_cast<double>(res.steps) / wall)
      .add("particle_steps_per_second",
           static_cast<double>(res.steps) * static_cast<double>(world.particles().size()) / wall)
      .add("threads", world.threads())
      .add("vector_unit", sim::pair_sweep_target());
  // The final state, so the crater can be measured or drawn again without a rerun.
  sim::write_bed_file((files::run_folder::final_bed(run_dir)).string(),
                      sim::BedFile{world.state(), world.config().box, recipe::resolved_toml(r), ""});
  files::write_csv_file(files::run_folder::track(run_dir), track_csv(res));
  if (energy) {
    files::write_csv_file(files::run_folder::energy(run_dir), figures::energy_csv(res));
    // The Fig. 2 chart, with its gnuplot script beside it for restyling.
    try {
      figures::energy_partition_chart(
          (files::run_folder::energy(run_dir)).string(), (files::run_folder::energy_chart(run_dir)).string(),
          fmt::format("Energy partition: D_b = {:g}, ρ_b/ρ_g = {:g}, v_0 = {:g}, μ = {:g}", r.impact.diameter,
                      r.impact.density_ratio, r.impact.v0, r.material.grain.mu));
      std::fprintf(stderr, "chart: energy_partition.png\n");
    } catch (const render::RenderError& e) {
      std::fprintf(stderr, "chart: not drawn (%s); energy.csv is complete\n", e.what());
    }
  }
  if (capture) std::fprintf(stderr, "%s\n", capture->finish(res.depth).c_str());
  if (captures) std::fprintf(stderr, "%s\n", captures->finish().c_str());
  // Written last: a run folder with result.csv and summary.json is complete
  // (a sweep that resumes relies on it).
  files::write_csv_file(files::run_folder::result_row(run_dir),
                         result_header() + "\n" + result_row(r, res, wall, energy) + "\n");
  sim::write_file_atomic(files::run_folder::summary(run_dir), summary.str() + "\n");
  const std::string shares =
      energy ? fmt::format("residual {:.2e} E0; shares: D_gg^t {:.3f}, D_gg^n {:.3f}, dU_g {:.3f}, D_bg {:.3f}",
                           last.residual / res.E0, last.gg_tangential / res.E0, last.gg_normal / res.E0,
                           last.grain_potential / res.E0, (last.bg_normal + last.bg_tangential) / res.E0)
             : std::string("energy off (output.energy = false)");
  std::fprintf(stderr, "impact: d = %.3f, H = %.3f, stopped at t = %.2f, %s; %s\n", res.depth, res.H,
               res.stopping_time, res.at_rest ? "at rest" : "NOT at rest (max_time reached)", shares.c_str());
  return out;
}

}  // namespace crater::runs
