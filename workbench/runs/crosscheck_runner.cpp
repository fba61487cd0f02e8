#include "workbench/runs/crosscheck_runner.hpp"

#include <fmt/core.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "render/process.hpp"
#include "render/render_error.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/io/lammps_deck.hpp"
#include "sim/protocols/impact.hpp"
#include "workbench/files/run_folder.hpp"
#include "workbench/runs/bed_runner.hpp"
#include "workbench/runs/impact_bed.hpp"
#include "workbench/runs/lammps_export.hpp"
#include "workbench/runs/progress.hpp"
#include "workbench/figures/energy_partition.hpp"
#include "workbench/files/json_writer.hpp"
#include "workbench/files/output_folder.hpp"
#include "workbench/files/output_schema.hpp"

extern char** environ;

namespace crater::runs {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

figures::EngineRun crater_run(const sim::ImpactResult& res, std::size_t particles, double wall) {
  figures::EngineRun e;
  e.engine = "crater";
  for (std::size_t k = 0; k < res.track.size(); ++k) {
    e.t.push_back(res.track[k].t);
    e.s.push_back(res.track[k].s);
    e.s_dot.push_back(res.track[k].s_dot);
    e.grain_kinetic.push_back(res.energy[k].grain_kinetic_trans + res.energy[k].grain_kinetic_rot);
  }
  e.depth = res.depth;
  e.stopping_time = res.stopping_time;
  e.wall_seconds = wall;
  e.steps = res.steps;
  e.particles = particles;
  return e;
}

figures::EngineRun lammps_run(const std::vector<sim::LammpsTrackRow>& rows, const recipe::Recipe& r,
                              std::uint64_t steps, std::size_t particles, double wall) {
  figures::EngineRun e;
  e.engine = "LAMMPS";
  std::vector<sim::TrackSample> track;
  for (const sim::LammpsTrackRow& row : rows) {
    e.t.push_back(row.t);
    e.s.push_back(row.s);
    e.s_dot.push_back(row.s_dot);
    e.grain_kinetic.push_back(row.grain_kinetic_trans + row.grain_kinetic_rot);
    track.push_back({row.t, row.s, row.s_dot, row.s_ddot});
  }
  e.depth = rows.empty() ? 0.0 : rows.back().s;  // it ran as long as crater did: s where crater stopped
  e.stopping_time = sim::stopping_time(track, r.run.rest_speed);
  e.wall_seconds = wall;
  e.steps = steps;
  e.particles = particles;
  return e;
}

// The time of the last row of LAMMPS's track so far (for the progress line).
double track_time(const fs::path& track) {
  std::ifstream in(track);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != 't') last = line;
  return last.empty() ? 0.0 : std::atof(last.c_str());
}

// "ERROR: ..." and what follows in a LAMMPS log, or its last lines.
std::string log_error(const fs::path& log) {
  std::ifstream in(log);
  if (!in) return "it wrote no log (is it LAMMPS?)";
  std::string line, out;
  std::vector<std::string> tail;
  while (std::getline(in, line)) {
    if (line.rfind("ERROR", 0) == 0) out = line;
    tail.push_back(line);
  }
  if (!out.empty()) return out;
  for (std::size_t i = tail.size() > 3 ? tail.size() - 3 : 0; i < tail.size(); ++i) out += tail[i] + "\n";
  return out;
}

struct LammpsOutcome {
  bool interrupted = false;
  double wall = 0.0;
};

// Runs `lmp -in in.scene -var steps N` in `dir`, one rank, one thread, in a
// process group of its own so a Ctrl-C reaches crater, which stops it.
// LAMMPS writes its track and log under temporary names that are published
// as track.txt and log.lammps once it has ended (the log also when it
// failed, for the message), so a stopped run leaves neither half-written.
LammpsOutcome run_lammps(const std::string& lmp, const fs::path& dir, std::uint64_t steps, double duration,
                         double progress_interval) {
  ::setenv("OMP_NUM_THREADS", "1", 1);
  const fs::path track = sim::temporary_for(dir / "track.txt"), log = sim::temporary_for(dir / "log.lammps");
  std::vector<std::string> args = {lmp,     "-in",  "in.scene", "-var", "steps", std::to_string(steps),
                                   "-var",  "track", track.filename().string(),
                                   "-log",  log.filename().string(), "-screen", "none"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addchdir_np(&files, dir.c_str());
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = -1;
  const auto start = Clock::now();
  const int err = posix_spawn(&pid, lmp.c_str(), &files, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  if (err != 0) throw std::runtime_error(fmt::format("cannot start {}: {}", lmp, std::strerror(err)));
  LammpsOutcome out;
  Progress progress(duration, progress_interval);
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (interrupt_requested() && !out.interrupted) {
      out.interrupted = true;
      ::kill(-pid, SIGTERM);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const double t = track_time(track);
    progress.update("lammps", t, static_cast<std::uint64_t>(t / duration * static_cast<double>(steps)));
  }
  progress.finish();
  out.wall = seconds_since(start);
  std::error_code ignored;
  if (out.interrupted) {
    fs::remove(track, ignored);
    fs::remove(log, ignored);
    return out;
  }
  if (fs::exists(log)) sim::publish(log, dir / "log.lammps");
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (ok && fs::exists(track)) sim::publish(track, dir / "track.txt");
  fs::remove(track, ignored);
  if (!ok)
    throw std::runtime_error(fmt::format("LAMMPS failed ({}); {}: {}",
                                         WIFEXITED(status) ? fmt::format("exit {}", WEXITSTATUS(status))
                                                           : fmt::format("signal {}", WTERMSIG(status)),
                                         (dir / "log.lammps").string(), log_error(dir / "log.lammps")));
  return out;
}

files::JsonObject engine_json(const figures::EngineRun& e) {
  files::JsonObject o;
  o.add("depth", e.depth)
      .add("stopping_time", e.stopping_time)
      .add("steps", static_cast<unsigned long long>(e.steps))
      .add("wall_seconds", e.wall_seconds);
  return o;
}

}  // namespace

CrosscheckRunResult run_crosscheck_recipe(const recipe::Recipe& r, const fs::path& run_dir, const fs::path& cache_dir) {
  CrosscheckRunResult out;
  // Before anything runs (crater's half may take many minutes).
  const std::string lmp = render::find_program(r.lammps.executable);
  if (lmp.empty())
    throw std::runtime_error("lammps.executable = \"" + r.lammps.executable +
                             "\": not found on PATH; setup.sh installs Debian's lammps (apt-get install lammps), "
                             "or name the program with --set lammps.executable=PATH");
  open_run_folder(run_dir, r);
  ImpactBed bed = impact_bed(r, cache_dir);
  if ((out.interrupted = bed.interrupted)) return out;
  if (r.lammps.zero_springs) {
    auto unsprung = std::make_shared<sim::BedFile>(*bed.bed);
    std::fprintf(stderr, "crosscheck: crater starts with its %zu springs at zero, as LAMMPS does\n",
                 unsprung->state.springs.size());
    unsprung->state.springs.clear();
    bed.bed = std::move(unsprung);
    bed.info.add("springs_zeroed", true);
  }
  sim::World world = impact_world_on(bed, r);

  // LAMMPS's scene first: run_impact changes the world.
  const sim::LammpsScene scene = impact_scene(world, r, "the cross-check " + r.path);
  const fs::path lammps_dir = run_dir / "lammps";
  files::ensure_writable_dir(lammps_dir);
  sim::write_lammps_scene(lammps_dir.string(), scene);

  const RunPhysics physics = run_physics(r, world);
  std::fprintf(stderr, "crosscheck: crater: D_b = %g, rho_b/rho_g = %g, v0 = %g, mu = %g (ball-grain %g); %s\n",
               r.impact.diameter, r.impact.density_ratio, r.impact.v0, r.material.grain.mu, r.material.projectile.mu,
               describe(physics).c_str());
  Progress progress(r.run.max_time, r.progress_interval);
  const auto start = Clock::now();
  const sim::ImpactResult res = sim::run_impact(world, r.impact, r.run, [&](const sim::World& w, double t, double s, double v) {
    return progress.update(fmt::format("crater s={:.2f} v={:.2f}", s, v), t, w.steps());
  });
  progress.finish();
  // A stopped run keeps only its resolved recipe, as every crater run does.
  const auto stopped = [&] {
    fs::remove_all(lammps_dir);
    out.interrupted = true;
    return out;
  };
  if (res.interrupted) return stopped();
  out.runs.push_back(crater_run(res, world.particles().size(), seconds_since(start)));

  std::fprintf(stderr, "crosscheck: LAMMPS (%s): %llu steps on %zu atoms, one core; log in %s\n", lmp.c_str(),
               static_cast<unsigned long long>(res.steps), scene.data.atoms.size(), (lammps_dir / "log.lammps").c_str());
  const LammpsOutcome ran = run_lammps(lmp, lammps_dir, res.steps, res.duration, r.progress_interval);
  if (ran.interrupted) return stopped();
  out.runs.push_back(lammps_run(sim::read_lammps_track((lammps_dir / "track.txt").string()), r, res.steps,
                                scene.data.atoms.size(), ran.wall));

  // The outputs: both tracks, the charts, the table.
  const std::string title = fmt::format("crater and LAMMPS: D_b = {:g}, ρ_b/ρ_g = {:g}, v_0 = {:g}, μ = {:g}",
                                        r.impact.diameter, r.impact.density_ratio, r.impact.v0, r.material.grain.mu);
  files::write_csv_file(run_dir / "crater_track.csv", figures::engine_track_csv(out.runs[0]));
  if (r.output_energy && res.energy_ledger)
    files::write_csv_file(run_dir / "crater_energy.csv", figures::energy_csv(res));
  files::write_csv_file(run_dir / "lammps_track.csv", figures::engine_track_csv(out.runs[1]));
  try {
    figures::track_chart(out.runs, (run_dir / "tracks").string(), title);
    figures::kinetic_chart(out.runs, (run_dir / "kinetic").string(), title);
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "chart: not drawn (%s); the track CSVs are complete\n", e.what());
  }
  std::string notes = "\n## What is and is not the same\n\n";
  for (const std::string& n : scene.notes) notes += "- " + n + "\n";
  files::write_csv_file(run_dir / "comparison.csv", figures::comparison_csv(out.runs));
  sim::write_file_atomic(run_dir / "comparison.md", figures::comparison_markdown(out.runs, title) + notes);
  files::JsonObject summary = files::versioned_json();
  summary.add("recipe", r.name).add("kind", to_string(r.kind)).add("status", "completed");
  summary.add("crater", engine_json(out.runs[0]))
      .add("lammps", engine_json(out.runs[1]))
      .add("depth_difference", out.runs[1].depth - out.runs[0].depth)
      .add("crater_ended", res.at_rest ? "at_rest" : "max_time");
  add_run_physics(summary, physics);
  summary.add("bed", bed.info)
      .add("particles", static_cast<unsigned long long>(scene.data.atoms.size()));
  sim::write_file_atomic(files::run_folder::summary(run_dir), summary.str() + "\n");
  std::fprintf(stderr, "crosscheck: depth d: crater %.4f, LAMMPS %.4f; stopping time: crater %.3f, LAMMPS %.3f; "
               "wall: crater %.1f s, LAMMPS %.1f s\n",
               out.runs[0].depth, out.runs[1].depth, out.runs[0].stopping_time, out.runs[1].stopping_time,
               out.runs[0].wall_seconds, out.runs[1].wall_seconds);
  return out;
}

}  // namespace crater::runs
