#include "workbench/runs/box2d_crosscheck_runner.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cstdio>

#include "render/render_error.hpp"
#include "sim/crosscheck/box2d_settling.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/protocols/ball_placement.hpp"
#include "sim/protocols/impact.hpp"
#include "workbench/files/run_folder.hpp"
#include "workbench/runs/bed_runner.hpp"
#include "workbench/runs/impact_bed.hpp"
#include "workbench/runs/progress.hpp"
#include "workbench/files/json_writer.hpp"
#include "workbench/files/output_schema.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

figures::EngineRun engine_run(const std::string& name, const std::vector<sim::TrackSample>& track, double depth,
                              double wall, std::uint64_t steps, std::size_t particles) {
  figures::EngineRun e;
  e.engine = name;
  for (const sim::TrackSample& s : track) {
    e.t.push_back(s.t);
    e.s.push_back(s.s);
    e.s_dot.push_back(s.s_dot);
    e.grain_kinetic.push_back(NAN);
  }
  e.depth = depth;
  e.wall_seconds = wall;
  e.steps = steps;
  e.particles = particles;
  return e;
}

std::string track_csv(const figures::EngineRun& e) {
  std::string out = "t,s,s_dot\n";
  for (std::size_t k = 0; k < e.t.size(); ++k) out += fmt::format("{},{},{}\n", e.t[k], e.s[k], e.s_dot[k]);
  return out;
}

files::JsonObject run_json(const figures::SettlingRun& r) {
  files::JsonObject o;
  o.add("depth", r.track.depth)
      .add("settling_time", r.settling_time)
      .add("final_angle", r.final_angle)
      .add("at_rest", r.at_rest)
      .add("steps", static_cast<unsigned long long>(r.track.steps))
      .add("wall_seconds", r.track.wall_seconds);
  return o;
}

}  // namespace

Box2dCrosscheckResult run_box2d_crosscheck_recipe(const recipe::Recipe& r, const fs::path& run_dir,
                                                  const fs::path& cache_dir) {
  Box2dCrosscheckResult out;
  const std::vector<recipe::Box2dDropSpec> drops = recipe::parse_box2d_drops(r.box2d.drops);
  open_run_folder(run_dir, r);
  ImpactBed bed = impact_bed(r, cache_dir);
  if ((out.interrupted = bed.interrupted)) return out;
  sim::crosscheck::Box2dSettings settings;
  settings.steps_per_time = r.box2d.steps_per_time;
  settings.velocity_iterations = r.box2d.velocity_iterations;
  settings.position_iterations = r.box2d.position_iterations;
  settings.allow_sleep = r.box2d.allow_sleep;
  settings.edge_copy_width = r.box2d.edge_copy_width;

  std::string physics_text;
  for (const recipe::Box2dDropSpec& spec_of_drop : drops) {
    figures::DropComparison d;
    d.diameter = spec_of_drop.diameter;
    d.density_ratio = spec_of_drop.density_ratio;
    d.v0 = spec_of_drop.v0;
    sim::ImpactSpec spec = r.impact;
    spec.diameter = d.diameter;
    spec.density_ratio = d.density_ratio;
    spec.v0 = d.v0;
    sim::World world = impact_world_on(bed, r);
    const sim::BallPlacement ball = sim::place_ball(world, spec);
    const std::string label = figures::drop_label(d);

    // Box2D first, from the bed before crater's run changes it.
    sim::crosscheck::Box2dDrop drop;
    drop.ball = ball;
    drop.mu_grain = r.material.grain.mu;
    drop.mu_ball = r.material.projectile.mu;
    drop.gravity = world.config().gravity;
    std::fprintf(stderr, "box2d_crosscheck: %s: Box2D (h = 1/%g, %d velocity and %d position iterations, sleep %s)\n",
                 label.c_str(), settings.steps_per_time, settings.velocity_iterations, settings.position_iterations,
                 settings.allow_sleep ? "on" : "off");
    Progress box2d_progress(r.run.max_time, r.progress_interval);
    const sim::crosscheck::Box2dResult b = sim::crosscheck::run_box2d_settling(
        world.particles(), world.config().box, drop, r.run, settings, [&](double t, double s, double v) {
          return box2d_progress.update(fmt::format("box2d s={:.2f} v={:.2f}", s, v), t,
                                       static_cast<std::uint64_t>(t * settings.steps_per_time));
        });
    box2d_progress.finish();
    if ((out.interrupted = b.interrupted)) return out;
    d.box2d.track = engine_run("Box2D", b.track, b.depth, b.wall_seconds, b.steps, b.dynamic_bodies + b.static_bodies);
    d.box2d.settling_time = b.stopping_time;
    d.box2d.final_angle = b.final_angle;
    d.box2d.at_rest = b.at_rest;

    const RunPhysics physics = run_physics(r, world);
    physics_text = describe(physics);
    std::fprintf(stderr, "box2d_crosscheck: %s: crater (%s)\n", label.c_str(), physics_text.c_str());
    Progress progress(r.run.max_time, r.progress_interval);
    const auto start = Clock::now();
    const sim::ImpactResult c = sim::run_impact(world, spec, r.run, [&](const sim::World& w, double t, double s, double v) {
      return progress.update(fmt::format("crater s={:.2f} v={:.2f}", s, v), t, w.steps());
    });
    progress.finish();
    if ((out.interrupted = c.interrupted)) return out;
    const double wall = seconds_since(start);
    const sim::Particles& p = world.particles();
    double angle = NAN;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == sim::Kind::Projectile) angle = p.theta[i];
    d.crater.track = engine_run("crater", c.track, c.depth, wall, c.steps, p.size());
    d.crater.settling_time = c.stopping_time;
    d.crater.final_angle = angle;
    d.crater.at_rest = c.at_rest;
    std::fprintf(stderr,
                 "box2d_crosscheck: %s: d crater %.4f, Box2D %.4f; settling time %.2f, %.2f; angle %+.4f, %+.4f; "
                 "wall %.1f s, %.1f s\n",
                 label.c_str(), c.depth, b.depth, c.stopping_time, b.stopping_time, angle, b.final_angle, wall,
                 b.wall_seconds);
    files::write_csv_file(run_dir / (label + "_crater_track.csv"), track_csv(d.crater.track));
    files::write_csv_file(run_dir / (label + "_box2d_track.csv"), track_csv(d.box2d.track));
    try {
      figures::settling_chart(d, (run_dir / label).string());
    } catch (const render::RenderError& e) {
      std::fprintf(stderr, "chart: not drawn (%s); the track CSVs are complete\n", e.what());
    }
    out.drops.push_back(std::move(d));
  }

  const std::string title = fmt::format("crater and Box2D: ball settling, μ = {:g} (ball {:g})", r.material.grain.mu,
                                        r.material.projectile.mu);
  const std::string notes = fmt::format(
      "\nBox2D: h = 1/{:g} of sqrt(d_g/g), {} velocity and {} position iterations, sleeping {}, static copies of the "
      "grains within {:g} d_g of each side beyond the other; crater: {}.\n",
      settings.steps_per_time, settings.velocity_iterations, settings.position_iterations,
      settings.allow_sleep ? "on" : "off", settings.edge_copy_width, physics_text);
  files::write_csv_file(run_dir / "box2d_crosscheck.csv", figures::box2d_crosscheck_csv(out.drops));
  sim::write_file_atomic(run_dir / "box2d_crosscheck.md", figures::box2d_crosscheck_markdown(out.drops, title) + notes);
  files::JsonObject summary = files::versioned_json();
  summary.add("recipe", r.name).add("kind", to_string(r.kind)).add("status", "completed");
  std::string rows;
  for (const figures::DropComparison& d : out.drops) {
    files::JsonObject o;
    o.add("diameter", d.diameter).add("density_ratio", d.density_ratio).add("v0", d.v0);
    o.add("crater", run_json(d.crater)).add("box2d", run_json(d.box2d));
    summary.add(figures::drop_label(d), o);
  }
  summary.add("bed", bed.info);
  sim::write_file_atomic(files::run_folder::summary(run_dir), summary.str() + "\n");
  return out;
}

}  // namespace crater::runs
