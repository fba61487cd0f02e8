#include "workbench/runs/bed_runner.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "sim/core/parallel/pair_sweep.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/protocols/bed_structure.hpp"
#include "workbench/files/run_folder.hpp"
#include "workbench/runs/preparation_checkpoints.hpp"
#include "workbench/runs/preparation_film.hpp"
#include "workbench/runs/progress.hpp"
#include "workbench/runs/state_captures.hpp"
#include "workbench/figures/preparation_timeline.hpp"
#include "workbench/files/json_writer.hpp"
#include "workbench/files/output_folder.hpp"
#include "workbench/files/output_schema.hpp"
#include "workbench/runs/run_log.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

namespace {

files::JsonObject diagnostics_json(const sim::BedDiagnostics& d) {
  files::JsonObject o;
  o.add("n_grains", d.n_grains)
      .add("packing_fraction_bulk", d.packing_bulk)
      .add("coordination_mean", d.coordination)
      .add("coordination_nonrattlers", d.coordination_nonrattlers)
      .add("surface_height", d.surface_height)
      .add("surface_roughness", d.surface_roughness)
      .add("kinetic_energy_per_grain", d.kinetic_per_grain)
      .add("max_overlap", d.max_overlap)
      .add("reached_rest", d.reached_rest)
      .add("packing_profile_height", d.packing_height)
      .add("packing_profile", d.packing_profile);
  return o;
}

// How close the preparation came to preparation.target_packing, and where
// its compaction stopped.
files::JsonObject compaction_json(const sim::CompactionRecord& c) {
  files::JsonObject o;
  o.add("target_packing", c.target)
      .add("packing_after_pour", c.after_pour)
      .add("packing_at_stop", c.at_stop)
      .add("stopped_after", c.stopped_after)
      .add("target_reached", c.reached);
  if (c.target > 0.0) {
    runs::say("bed: target packing %.4f: %.4f after the pour, %.4f when the compaction stopped (after %s)%s\n",
                 c.target, c.after_pour, c.at_stop, c.stopped_after.c_str(),
                 c.reached ? "" : c.stopped_after == "pour" ? "" : " (NOT reached: more or stronger taps?)");
    if (c.stopped_after == "pour")
      runs::say("bed: the pour alone is at or above the target; no compaction (raise preparation.pour_mu "
                           "for a looser pour)\n");
  }
  return o;
}

std::string profile_csv(const sim::BedDiagnostics& d) {
  std::string s = "height,packing_fraction\n";
  for (std::size_t b = 0; b < d.packing_profile.size(); ++b)
    s += fmt::format("{},{}\n", d.packing_height[b], d.packing_profile[b]);
  return s;
}

}  // namespace

// The keys that shape a prepared bed: every key of [bed], [material] and
// [preparation], and the contact effects. Not the name or the description,
// nor the effects bed preparation sets itself (gravity on; ledger and the
// active region off), nor a key of another kind of recipe: adding such a key
// to the schema must not orphan every cached bed.
namespace {
bool shapes_the_bed(const recipe::KeySpec& key) {
  const std::string section = key.section();
  if (section == "bed" || section == "material" || section == "preparation") return true;
  return key.path == "effects.normal_damping" || key.path == "effects.friction" ||
         key.path == "effects.tangential_damping";
}
}  // namespace

std::string bed_cache_key(const recipe::Recipe& r) {
  std::string shape;
  for (const recipe::KeySpec& key : recipe::schema())
    if (shapes_the_bed(key)) shape += key.path + " = " + recipe::format_value(key.get(r)) + "\n";
  return sim::content_hash(shape);
}

fs::path bed_cache_path(const fs::path& cache_dir, const recipe::Recipe& r) {
  return cache_dir / "beds" / (bed_cache_key(r) + ".bed");
}

fs::path bed_timeline_path(const fs::path& cache_dir, const recipe::Recipe& r) {
  return cache_dir / "beds" / (bed_cache_key(r) + ".preparation.csv");
}

sim::BedFile obtain_bed(const recipe::Recipe& r, const fs::path& cache_dir, bool* from_cache,
                        bool* interrupted, const PreparationWatch& watch) {
  *from_cache = false;
  *interrupted = false;
  // A filmed preparation's frames are not part of a checkpoint yet.
  PreparationCheckpoints checkpoints(r, watch.checkpoint,
                                     watch.film ? "a filmed preparation ([frames]) cannot be continued yet" : "",
                                     watch.captures);
  const fs::path cached = bed_cache_path(cache_dir, r);
  const bool afresh = watch.film || watch.captures;
  if (!afresh && fs::exists(cached)) {
    try {
      sim::BedFile bed = sim::read_bed_file(cached.string());
      *from_cache = true;
      runs::say("bed: reusing %s\n", cached.c_str());
      checkpoints.finished();  // the stopped preparation's bed is the one in the cache, bit for bit
      return bed;
    } catch (const sim::BedFileError& e) {
      // A damaged cache entry is not fatal: say so and prepare afresh.
      runs::say("bed: ignoring damaged cache entry (%s)\n", e.what());
    }
  }
  runs::say("bed: preparing %d grains in a container %g wide\n", r.bed.n_grains,
               r.bed.width);
  Progress progress(sim::planned_duration(r.preparation), r.progress_interval);
  // The timeline: a row every timeline_every, and one at each phase's end.
  TimelineSoFar timeline;
  const std::optional<sim::PreparationResume> resume = checkpoints.start(timeline);
  const auto record = [&](const std::string& phase, bool phase_end, const sim::World& w) {
    if (r.timeline_every > 0.0 && (phase_end || w.time() + 1e-9 >= timeline.next_row)) {
      timeline.rows.push_back(figures::timeline_row(phase, w));
      // The schedule goes on from here.
      while (timeline.next_row <= w.time() + 1e-9) timeline.next_row += r.timeline_every;
    }
    if (watch.film) watch.film->on_step(phase, phase_end, w);
    if (watch.captures) watch.captures->on_sample(w, w.time(), w.steps());
  };
  sim::PreparedBed prepared = sim::prepare_bed(
      r.bed, r.preparation, r.material, r.effects,
      [&](const std::string& phase, const sim::World& w) {
        return progress.update(phase, w.time(), w.steps());
      },
      record, resume ? &*resume : nullptr,
      [&](const sim::World& w, const sim::PreparationProgress& at) { checkpoints.when_due(w, at, timeline); });
  progress.finish();
  const double wall = checkpoints.wall_seconds();
  sim::BedFile bed{prepared.world.state(), prepared.world.config().box, recipe::resolved_toml(r), ""};
  if (prepared.interrupted) {
    *interrupted = true;
    runs::say("%s\n", checkpoints.on_interrupt(prepared.world, prepared.progress, timeline).c_str());
    return bed;
  }
  if (watch.captures) watch.captures->on_end(prepared.world, prepared.world.time(), prepared.world.steps());
  files::JsonObject summary = diagnostics_json(prepared.diagnostics);
  summary.add("compaction", compaction_json(prepared.compaction));
  summary.add("simulated_time", prepared.world.time())
      .add("steps", static_cast<unsigned long long>(prepared.world.steps()))
      .add("wall_seconds", wall)
      .add("steps_per_second", static_cast<double>(prepared.world.steps()) / wall)
      .add("particle_steps_per_second", static_cast<double>(prepared.world.steps()) *
                                            static_cast<double>(prepared.world.particles().size()) / wall)
      .add("threads", prepared.world.threads())
      .add("vector_unit", sim::pair_sweep_target());
  bed.summary = summary.str();
  files::ensure_writable_dir(cached.parent_path());
  // The timeline first: a bed in the cache always has the timeline it was made with.
  const fs::path timeline_file = bed_timeline_path(cache_dir, r);
  if (!timeline.rows.empty())
    files::write_csv_file(timeline_file, figures::timeline_csv(timeline.rows));
  else
    fs::remove(timeline_file);
  sim::write_bed_file(cached.string(), bed);
  checkpoints.finished();
  return bed;
}

void open_run_folder(const fs::path& run_dir, const recipe::Recipe& r) {
  files::ensure_writable_dir(run_dir);
  sim::write_file_atomic(files::run_folder::resolved_recipe(run_dir), recipe::resolved_toml(r));
}

sim::World world_from_bed(const sim::BedFile& bed, const sim::Material& material,
                          const sim::Effects& effects, double dt) {
  sim::WorldConfig cfg;
  cfg.box = bed.box;
  cfg.material = material;
  cfg.effects = effects;
  cfg.step.dt = dt;
  sim::World world(cfg);
  world.restore(bed.state);
  return world;
}

sim::World world_under_default_law(const sim::BedFile& bed) {
  const recipe::Recipe defaults;
  sim::World world = world_from_bed(bed, defaults.material, defaults.effects, defaults.run.step.dt);
  if (defaults.dt_auto) {
    double m_min = HUGE_VAL;
    for (std::size_t i = 0; i < world.particles().size(); ++i)
      if (world.particles().kind[i] == sim::Kind::Grain) m_min = std::min(m_min, world.particles().mass[i]);
    world.set_time_step(sim::auto_time_step(defaults.material, m_min, defaults.dt_fraction));
  }
  return world;
}

namespace {
files::JsonObject structure_json(const sim::StructureDiagnostics& d) {
  files::JsonObject v;
  v.add("diameter", d.largest_void.diameter).add("x", d.largest_void.x).add("y", d.largest_void.y);
  files::JsonObject o;
  o.add("crystalline_fraction", d.crystalline_fraction)
      .add("rattler_fraction", d.rattler_fraction)
      .add("mean_psi6", d.mean_psi6)
      .add("largest_void", v)
      .add("packing_spread", d.packing_spread)
      .add("packing_range", d.packing_range)
      .add("packing_slabs", d.packing_slabs)
      .add("warnings", d.warnings);
  return o;
}

// preparation.csv and its chart in the run folder, from the cache's timeline
// (written through write_csv_file, so a timeline cached by a build older than
// the schema line gets this version's line too).
void write_timeline(const recipe::Recipe& r, const fs::path& run_dir, const fs::path& cache_dir) {
  if (!(r.timeline_every > 0.0)) return;
  const fs::path cached = bed_timeline_path(cache_dir, r);
  if (!fs::exists(cached)) {
    runs::say("bed: no timeline: the cached bed %s was prepared without one (delete it to prepare "
                         "afresh)\n", bed_cache_path(cache_dir, r).c_str());
    return;
  }
  std::ifstream in(cached, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  files::write_csv_file(files::run_folder::timeline(run_dir), text.str());
  figures::preparation_chart((files::run_folder::timeline(run_dir)).string(), (files::run_folder::timeline_chart(run_dir)).string(),
                             r.name + ": the preparation, phase by phase");
}
}  // namespace

BedRunResult run_bed_recipe(const recipe::Recipe& r, const fs::path& run_dir,
                            const fs::path& cache_dir) {
  BedRunResult result;
  open_run_folder(run_dir, r);
  const auto start = std::chrono::steady_clock::now();
  // Filming and capturing need the preparation itself: a cached bed is made
  // again (and the cache refreshed).
  std::unique_ptr<PreparationFilm> film;
  if (r.frames.every > 0.0) {
    film = std::make_unique<PreparationFilm>(r, run_dir);
    runs::say("bed: [frames] films the preparation, so the bed is prepared afresh\n");
  }
  std::unique_ptr<StateCaptures> captures;
  if (StateCaptures::wanted(r)) {
    captures = std::make_unique<StateCaptures>(r, run_dir);
    runs::say("bed: output.vtk_every / output.dump_every capture the preparation, so the bed is "
                         "prepared afresh\n");
  }
  sim::BedFile bed = obtain_bed(r, cache_dir, &result.from_cache, &result.interrupted,
                                {film.get(), captures.get(), files::run_folder::checkpoint(run_dir)});
  if (result.interrupted) return result;  // nothing half-made is left behind
  if (film) runs::say("%s\n", film->finish().c_str());
  if (captures) runs::say("%s\n", captures->finish().c_str());
  result.bed_file = files::run_folder::bed(run_dir);
  sim::write_bed_file(result.bed_file.string(), bed);

  // Re-measure from the stored state, so a cached bed reports the same numbers.
  sim::World world = world_from_bed(bed, r.material, r.effects, r.preparation.step.dt);
  sim::BedDiagnostics d = sim::measure_bed(world);
  d.reached_rest = d.kinetic_per_grain < r.preparation.ke_threshold;
  const sim::StructureDiagnostics structure =
      sim::structure_diagnostics(world.particles(), world.config().box,
                                 sim::grain_structure(world.particles(), world.config().box));
  write_timeline(r, run_dir, cache_dir);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  files::JsonObject summary = files::versioned_json();
  summary.add("recipe", r.name).add("kind", to_string(r.kind)).add("status", "completed");
  summary.add("bed", diagnostics_json(d));
  summary.add("structure", structure_json(structure));
  summary.add("from_cache", result.from_cache)
      .add("bed_cache_key", bed_cache_key(r))
      .add("simulated_time", bed.state.time)
      .add("steps", static_cast<unsigned long long>(bed.state.steps))
      .add("wall_seconds", wall)
      .add_json("preparation", bed.summary);
  files::write_csv_file(files::run_folder::packing_profile(run_dir), profile_csv(d));
  sim::write_file_atomic(files::run_folder::summary(run_dir), summary.str() + "\n");
  runs::say(
               "bed: %d grains, packing %.4f (bulk), coordination %.2f, surface %.2f ± %.2f, "
               "kinetic energy %.2e per grain%s\n",
               d.n_grains, d.packing_bulk, d.coordination, d.surface_height, d.surface_roughness,
               d.kinetic_per_grain, d.reached_rest ? "" : " (NOT at rest: max_relax_time reached)");
  runs::say(
               "bed: structure: %.1f %% crystalline, %.2f %% rattlers, mean |psi6| %.3f, largest void %.2f d_g at "
               "(%.1f, %.1f), packing spread %.4f (range %.4f) over %d slabs\n",
               100 * structure.crystalline_fraction, 100 * structure.rattler_fraction, structure.mean_psi6,
               structure.largest_void.diameter, structure.largest_void.x, structure.largest_void.y,
               structure.packing_spread, structure.packing_range, structure.packing_slabs);
  for (const std::string& w : structure.warnings) runs::say("bed: warning: %s\n", w.c_str());
  return result;
}

}  // namespace crater::runs
