#include "workbench/runs/lammps_export.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/io/bed_file.hpp"
#include "sim/protocols/ball_placement.hpp"
#include "workbench/runs/bed_runner.hpp"
#include "workbench/runs/impact_bed.hpp"
#include "workbench/files/output_folder.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

namespace {

std::uint64_t steps_for(double duration, double dt) {
  return static_cast<std::uint64_t>(std::llround(duration / dt));
}

struct Made {
  sim::LammpsScene scene;
  std::string name;  // names the default folder
};

// A bed alone: its particles as they are, one time unit of running.
Made bed_scene(const sim::World& world, const std::string& source, const std::string& name) {
  sim::LammpsDeckOptions o;
  o.steps = steps_for(1.0, world.dt());
  o.trajectory_interval = 0.1;
  o.source = source;
  return {sim::lammps_scene(world, o), name};
}

Made from_recipe(const LammpsExportArgs& args) {
  const recipe::Recipe r = recipe::load_recipe(args.input, args.sets);
  switch (r.kind) {
    case recipe::RecipeKind::Impact:
    case recipe::RecipeKind::Crosscheck: {  // the impact it describes
      ImpactBed bed = impact_bed(r, args.cache_dir);
      if (bed.interrupted) throw std::runtime_error("export: interrupted while preparing the bed");
      return {impact_scene(impact_world_on(bed, r), r, "the impact recipe " + args.input), r.name};
    }
    case recipe::RecipeKind::Bed: {
      bool from_cache = false, interrupted = false;
      const sim::BedFile bed = obtain_bed(r, args.cache_dir, &from_cache, &interrupted);
      if (interrupted) throw std::runtime_error("export: interrupted while preparing the bed");
      return bed_scene(world_from_bed(bed, r.material, r.effects, r.preparation.step.dt), "the bed of " + args.input,
                       r.name);
    }
    case recipe::RecipeKind::Poncelet:
    case recipe::RecipeKind::Box2dCrosscheck:  // several balls: no one scene
      break;
  }
  throw recipe::RecipeError({args.input + ": a '" + to_string(r.kind) +
                             "' recipe has no scene to export; export a bed or impact recipe or a bed file"});
}

Made from_bed_file(const LammpsExportArgs& args) {
  if (!args.sets.empty())
    throw recipe::RecipeError({args.input + ": --set applies to a recipe, not to a bed file"});
  const sim::BedFile bed = sim::read_bed_file(args.input);
  std::fprintf(stderr, "export: a bed file carries no physics; the deck uses the defaults (recipes/README.md) "
                       "and run.dt; export an impact recipe with impact.bed_file to choose them\n");
  const sim::World world = world_under_default_law(bed);
  return bed_scene(world, "the bed file " + args.input, fs::path(args.input).stem().string());
}

}  // namespace

sim::LammpsScene impact_scene(const sim::World& bed_world, const recipe::Recipe& r, const std::string& source) {
  sim::World w = bed_world;
  // As run_impact releases it: the bed at rest, the ball of place_ball.
  for (auto* v : {&w.particles().vx, &w.particles().vy, &w.particles().omega}) std::fill(v->begin(), v->end(), 0.0);
  const sim::BallPlacement ball = sim::place_ball(w, r.impact);
  sim::add_ball(w, ball);
  sim::LammpsDeckOptions o;
  o.steps = steps_for(r.run.max_time, r.run.step.dt);
  o.sample_interval = r.run.sample_interval;
  // The trajectory at the recipe's own dump interval, so it matches crater's dumps of the run.
  if (r.dump_every > 0.0) o.trajectory_interval = r.dump_every;
  o.surface = ball.release_level();  // s, as crater's track.csv measures it
  o.source = source;
  sim::LammpsScene scene = sim::lammps_scene(w, o);
  scene.notes.push_back(fmt::format(
      "the ball: D_b = {:g}, density {:.6g} (rho_b/rho_g = {:g} of the bed's {:.6g}), released touching the surface "
      "at x = {:.6g}, y = {:.6g}, moving at v0 = {:g} at {:g} degrees from straight down (vx = {:.6g}, vy = {:.6g}, "
      "in scene.data's Velocities); the deck runs {} steps (run.max_time / run.dt) unless told otherwise: LAMMPS has "
      "no rest test",
      r.impact.diameter, ball.density, r.impact.density_ratio, ball.bed_density, ball.x, ball.y, r.impact.v0,
      r.impact.angle, ball.vx, ball.vy, o.steps));
  return scene;
}

fs::path export_lammps(const LammpsExportArgs& args) {
  const bool recipe = fs::path(args.input).extension() == ".toml";
  const Made made = recipe ? from_recipe(args) : from_bed_file(args);
  const fs::path dir = args.out.empty() ? fs::path("out") / "lammps" / made.name : fs::path(args.out);
  files::ensure_writable_dir(dir);
  sim::write_lammps_scene(dir.string(), made.scene);
  for (const std::string& note : made.scene.notes) std::fprintf(stderr, "export: %s\n", note.c_str());
  std::fprintf(stderr,
               "export: wrote %s and %s (%zu atoms)\n"
               "export: run it: cd %s && lmp -in in.scene   (under MPI: mpirun -np N lmp -in in.scene);"
               " the ball's track goes to track.txt, its trajectory to dump/\n",
               (dir / "scene.data").c_str(), (dir / "in.scene").c_str(), made.scene.data.atoms.size(), dir.c_str());
  return dir;
}

}  // namespace crater::runs
