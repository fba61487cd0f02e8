#pragma once
// Every file of a run folder and of a sweep folder, by name, with who writes
// it and who reads it. Runners, figures, the GUI and the sweep machinery take
// a file's path from here, so a name is spelled once; the tests spell the
// names themselves, as a user would.
#include <filesystem>
#include <string>

namespace crater::files::run_folder {

using Path = std::filesystem::path;

// ---- every run folder (runs/*_runner.cpp)
// The recipe with every default filled in: written first (runs::open_run_folder),
// so every folder says what made it; read by a sweep to decide whether a run
// can be reused (runs/sweep_runner.cpp).
inline Path resolved_recipe(const Path& dir) { return dir / "recipe.resolved.toml"; }
// What the run measured: written last by each runner, so its presence marks a
// finished run; read by the sweeps (runs/sweep_folder.cpp), figures/accuracy
// and the tests.
inline Path summary(const Path& dir) { return dir / "summary.json"; }
// The state of an impact stopped at a whole step (sim/io/checkpoint_file.hpp):
// written every checkpoint_every and at an interrupt by
// runs/impact_runner.cpp, which continues from it when a run folder it is
// given holds one (`crater run --resume`); removed when the run finishes.
inline Path checkpoint(const Path& dir) { return dir / "checkpoint.bin"; }
// Only when a health check stopped the run (workbench/main.cpp), instead of any result.
inline Path health_failure(const Path& dir) { return dir / "health_failure.txt"; }
// Frames, their list, movie and montage (runs/frame_capture.cpp for impacts,
// runs/preparation_film.cpp for beds; the GUI's recorder writes its movie the same way).
inline Path frames_dir(const Path& dir) { return dir / "frames"; }
inline Path frames_list(const Path& dir) { return dir / "frames.csv"; }
inline Path movie(const Path& dir) { return dir / "movie.mp4"; }
inline Path montage(const Path& dir) { return dir / "montage.png"; }

// State captures (runs/state_captures.hpp) of impacts and bed preparations:
// with output.vtk_every the .vtp files and the two collections ParaView
// opens as time series; with output.dump_every the LAMMPS text dumps
// (particles_NNNNN.lammpstrj), the file sequence OVITO opens as a trajectory.
inline Path vtk_dir(const Path& dir) { return dir / "vtk"; }
inline Path particles_series(const Path& dir) { return dir / "particles.pvd"; }
inline Path contacts_series(const Path& dir) { return dir / "contacts.pvd"; }
inline Path dump_dir(const Path& dir) { return dir / "dump"; }

// ---- a bed run (runs/bed_runner.cpp)
inline Path bed(const Path& dir) { return dir / "bed.bed"; }  // sim/io/bed_file.hpp's format
inline Path packing_profile(const Path& dir) { return dir / "packing_profile.csv"; }
// The preparation timeline (figures/preparation_timeline.hpp writes and charts it).
inline Path timeline(const Path& dir) { return dir / "preparation.csv"; }
inline Path timeline_chart(const Path& dir) { return dir / "preparation"; }  // .png/.svg/.gp/.dat

// ---- an impact run (runs/impact_runner.cpp)
// The ball's track: t, s, ds/dt, d2s/dt2 (runs::track_csv); read by
// figures/penetration and figures/accuracy.
inline Path track(const Path& dir) { return dir / "track.csv"; }
// The Fig. 2 channels over time (figures/energy_partition.hpp writes, reads and charts it).
inline Path energy(const Path& dir) { return dir / "energy.csv"; }
inline Path energy_chart(const Path& dir) { return dir / "energy_partition"; }  // .png/.svg/.gp/.dat
// The state at the end, a bed file another impact can strike.
inline Path final_bed(const Path& dir) { return dir / "final.bed"; }
// The run's row of its sweep's results.csv (runs/result_row.hpp), read by runs/sweep_folder.cpp.
inline Path result_row(const Path& dir) { return dir / "result.csv"; }
// The ball-free control (runs/control_runner.cpp; figures/bed_control.hpp writes and charts it).
inline Path control(const Path& dir) { return dir / "control.csv"; }
inline Path control_chart(const Path& dir) { return dir / "control"; }  // .png/.svg/.gp/.dat

// ---- a sweep folder (runs/sweep_runner.cpp, runs/sweep_folder.cpp)
// Its points, one row each with the swept values and the run's folder name.
inline Path points(const Path& dir) { return dir / "points.csv"; }
// Which recipe (and overrides) the sweep ran: `crater merge` and the charts read it.
inline Path sweep_record(const Path& dir) { return dir / "sweep.toml"; }
// Every finished run's result row, in point order; the charts read it.
inline Path results(const Path& dir) { return dir / "results.csv"; }
// A shard's own results (`crater run --shard i/N`), merged by `crater merge`.
inline Path shard_results(const Path& dir, int shard, int shards) {
  return dir / ("results-shard-" + std::to_string(shard) + "-of-" + std::to_string(shards) + ".csv");
}
// With sweep.ensemble > 1: each point's mean and standard error over its runs (figures/ensemble.hpp).
inline Path ensemble(const Path& dir) { return dir / "ensemble.csv"; }
// The folder of every run, and one run's folder by its label.
inline Path runs_dir(const Path& dir) { return dir / "runs"; }
inline Path run_of(const Path& dir, const std::string& label) { return dir / "runs" / label; }
// A run's output (stdout and stderr) while it runs, beside its folder because
// the run's folder appears only when it ends (files/staged_folder.hpp); then
// moved into whichever folder the run left (log_in).
inline Path run_log_while_running(const Path& dir, const std::string& label) {
  return dir / "runs" / (label + ".log.txt");
}
inline Path log_in(const Path& run) { return run / "log.txt"; }

}  // namespace crater::files::run_folder
