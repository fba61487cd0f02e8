// crater: the command line. Exit codes: 0 success, 2 bad input, 1 run failure.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "sim/io/atomic_file.hpp"
#include "sim/core/parallel/thread_pool.hpp"
#include "sim/core/parallel/threads.hpp"
#include "sim/io/bed_file.hpp"
#include "sim/io/checkpoint_file.hpp"
#include "sim/io/lammps_data.hpp"
#include "workbench/runs/redraw_chart.hpp"
#include "workbench/runs/settled_bed.hpp"
#include "workbench/files/run_folder.hpp"
#include "workbench/runs/lammps_export.hpp"
#include "workbench/runs/lammps_import.hpp"
#include "workbench/runs/progress.hpp"
#include "workbench/runs/recipe_list.hpp"
#include "workbench/runs/run_recipe.hpp"
#include "workbench/runs/sweep_runner.hpp"
#include "workbench/files/output_folder.hpp"
#include "workbench/gui/workbench_app.hpp"
#include "workbench/recipe/recipe.hpp"

namespace fs = std::filesystem;
using namespace crater;

namespace {

constexpr int kOk = 0, kRunFailure = 1, kBadInput = 2;

// A recipe (or recipe folder) named relative to a folder other than the
// working directory: as given if it is there; else in $CRATER_RECIPES, then
// in the recipe folder of this build's sources (CRATER_RECIPE_DIR), with a
// leading "recipes/" taken as that folder. So `crater run`, `check`, `list`
// and `workbench` work from any directory.
std::string find_recipe(const std::string& given) {
  std::error_code ec;
  const fs::path p(given);
  if (given.empty() || p.is_absolute() || fs::exists(p, ec)) return given;
  std::vector<fs::path> bases;
  if (const char* env = std::getenv("CRATER_RECIPES"); env && *env) bases.emplace_back(env);
  bases.emplace_back(CRATER_RECIPE_DIR);
  const auto first = p.begin();
  fs::path rest;  // the path without a leading "recipes/"
  if (first != p.end() && *first == "recipes")
    for (auto it = std::next(first); it != p.end(); ++it) rest /= *it;
  for (const fs::path& base : bases) {
    if (fs::exists(base / p, ec)) return (base / p).string();
    if (first != p.end() && *first == "recipes" && fs::exists(base / rest, ec))
      return (rest.empty() ? base : base / rest).string();
  }
  return given;
}

struct RunOptions {
  std::string out;
  std::vector<std::string> sets;
  int jobs = 1;
  long point = -1;        // one point of a sweep (how a sweep starts its runs)
  std::string shard;      // "i/N"
  int threads = -1;       // --threads (0: every core); -1: the recipe's threads
  bool overwrite = false; // --overwrite: a finished run replaces the run in --out
  std::string resume;     // --resume DIR: continue the run stopped in DIR from its checkpoint
  bool force = false;     // --force: past the wall-time estimate (a sweep passes it to its runs)
};



int run_sweep(const recipe::Recipe& r, const std::string& path, const RunOptions& o) {
  runs::SweepOptions so;
  so.recipe_path = path;
  so.sets = o.sets;
  so.jobs = o.jobs;
  so.force = o.force;
  // Each run of the sweep gets its share of the cores unless told otherwise.
  so.threads = o.threads >= 0 ? o.threads : runs::default_sweep_threads(r, o.jobs);
  so.cache_dir = runs::default_cache_dir();
  if (!o.shard.empty()) std::tie(so.shard, so.shards) = runs::parse_shard(o.shard);
  const fs::path dir = o.out.empty() ? runs::default_sweep_folder(r) : fs::path(o.out);
  runs::install_interrupt_handler();
  const runs::SweepOutcome s = runs::run_sweep(r, dir, so);
  if (s.interrupted) {
    std::fprintf(stderr, "sweep: interrupted; finished runs are kept, run the same command to resume\n");
    return kRunFailure;
  }
  return s.failed == 0 && s.complete ? kOk : kRunFailure;
}

// The run a --resume continues: the recipe of the stopped run's folder, into
// the folder that run was going to (DIR without ".interrupted") or --out.
struct Resumed {
  std::string recipe;       // the stopped run's recipe.resolved.toml
  std::string recipe_path;  // the recipe that run was started from, which its resolved text names
  fs::path out;
};
Resumed resumed_run(const RunOptions& o) {
  const fs::path dir = fs::path(o.resume).lexically_normal();
  const std::string given = dir.string();
  const auto refuse = [&](const std::string& why) {
    throw recipe::RecipeError({fmt::format("--resume {}: {}", given, why)});
  };
  if (!o.sets.empty()) refuse("--set is not taken: a resumed run is the run that stopped, with its recipe");
  if (o.point >= 0 || !o.shard.empty()) refuse("--point and --shard are not taken: the folder names its run");
  if (!fs::is_directory(dir)) refuse("no such folder");
  if (!fs::exists(files::run_folder::checkpoint(dir)))
    refuse(fmt::format("holds no checkpoint ({}): an impact or a bed preparation writes one when it is interrupted and every "
                       "checkpoint_every", files::run_folder::checkpoint(dir).filename().string()));
  const std::string suffix = ".interrupted";
  fs::path out = o.out;
  if (out.empty()) {
    if (given.size() <= suffix.size() || given.compare(given.size() - suffix.size(), suffix.size(), suffix) != 0)
      refuse("give --out: the folder's name does not end in \".interrupted\", so it names no run folder to make");
    out = given.substr(0, given.size() - suffix.size());
  }
  // Read (and so checked) before anything is made: a damaged checkpoint is refused here.
  const sim::Checkpoint c = sim::read_checkpoint(files::run_folder::checkpoint(dir).string());
  return {files::run_folder::resolved_recipe(dir).string(), c.recipe_path, out};
}

int run(const std::string& given_path, const RunOptions& given) {
  RunOptions o = given;
  std::string path = given_path;
  fs::path resume_from;
  std::string started_from;
  if (!o.resume.empty()) {
    const Resumed resumed = resumed_run(o);
    path = resumed.recipe;
    started_from = resumed.recipe_path;
    o.out = resumed.out.string();
    resume_from = fs::path(o.resume);
  }
  recipe::Recipe r = recipe::load_recipe(path, o.sets);
  // Its paths are resolved already; the name is the one the run was started with.
  if (!resume_from.empty()) r.path = started_from;
  if (!r.sweep.points.empty() && o.point < 0) return run_sweep(r, path, o);
  if (o.point >= 0 && r.sweep.points.empty())
    throw recipe::RecipeError({path + ": --point: the recipe has no [sweep]"});
  if (!o.shard.empty()) throw recipe::RecipeError({path + ": --shard: the recipe has no [sweep]"});
  if (o.point >= 0) r = runs::load_sweep_point(r, o.sets, static_cast<std::size_t>(o.point));
  if (o.threads >= 0) recipe::set_threads(r, o.threads);  // --threads wins over the recipe's
  runs::RecipeRunRequest request;
  request.out = o.out.empty() ? runs::default_run_folder(r) : fs::path(o.out);
  request.overwrite = o.overwrite;
  request.cache_dir = runs::default_cache_dir();
  request.resume_from = resume_from;
  request.recipe_label = path;
  runs::install_interrupt_handler();
  return runs::run_recipe(r, request).end == runs::RunEnd::Finished ? kOk : kRunFailure;
}

}  // namespace

int main(int argc, char** argv) {
  // The smallest share of a loop worth a thread (sim/core/parallel/thread_pool.hpp):
  // CRATER_ITEMS_PER_THREAD lowers it to share out small scenes too (tests).
  if (const char* items = std::getenv("CRATER_ITEMS_PER_THREAD"))
    sim::set_items_per_thread(static_cast<std::size_t>(std::max(1L, std::strtol(items, nullptr, 10))));
  CLI::App app{"crater: 2D DEM of low-speed impact cratering in granular media"};
  app.set_version_flag("--version", std::string("crater ") + CRATER_VERSION);
  app.require_subcommand(1);

  auto* run_cmd = app.add_subcommand("run", "run a recipe (default: recipes/default.toml)");
  std::string recipe_path = "recipes/default.toml";
  RunOptions run_options;
  auto* recipe_opt = run_cmd->add_option("recipe", recipe_path, "recipe file")->capture_default_str();
  run_cmd->add_option("--out", run_options.out,
                      "run folder (default out/NAME-TIMESTAMP; a sweep: out/NAME, so rerunning resumes)");
  run_cmd->add_flag("--overwrite", run_options.overwrite,
                    "replace the run in --out, once the new run has finished (a sweep folder is resumed instead)");
  bool force = false;
  run_cmd->add_flag("--force", force,
                    "run even if the estimated wall time is over a week of one core (never past the memory check)");
  run_cmd->add_option("--resume", run_options.resume,
                      "continue the run stopped in this folder (NAME.interrupted) from its checkpoint, bit for bit, "
                      "into NAME (or --out)");
  run_cmd->add_option("--set", run_options.sets, "override a key: --set bed.n_grains=500 (repeatable)");
  // More threads than cores only wait for each other: at most kThreadsPerCore a core.
  constexpr int kThreadsPerCore = 4;
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const CLI::Validator thread_count(
      [&](std::string& text) -> std::string {
        const long n = std::strtol(text.c_str(), nullptr, 10);
        if (n >= 0 && n <= static_cast<long>(kThreadsPerCore) * cores) return {};
        return fmt::format("{} threads: give 0 (every core) to {} ({} a core on this machine's {} cores)", text,
                           kThreadsPerCore * cores, kThreadsPerCore, cores);
      },
      "0..4 per core");
  run_cmd->add_option("-j,--jobs", run_options.jobs, "sweep runs at a time")
      ->check(CLI::Range(1, 4096).description("1 to 4096"));
  run_cmd->add_option("--threads", run_options.threads,
                      "threads a run steps on, 0: every core (default: the recipe's threads; a sweep: cores / -j per run)")
      ->check(CLI::Number & thread_count);
  run_cmd->add_option("--shard", run_options.shard, "run only share i of N of a sweep: --shard 2/8");
  run_cmd->add_option("--point", run_options.point, "run only point K of a sweep (0-based), as a single run")
      ->check(CLI::NonNegativeNumber);

  auto* merge_cmd = app.add_subcommand("merge", "gather the runs of a sweep's shards into one results.csv");
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  bool merge_partial = false;
  merge_cmd->add_option("folders", merge_dirs, "sweep folders (shards)")->required();
  merge_cmd->add_option("--out", merge_out, "merged sweep folder (default: the first folder)");
  merge_cmd->add_flag("--partial", merge_partial, "merge even if some runs are missing");

  auto* redraw_cmd = app.add_subcommand("redraw", "draw a chart again from the table a finished run left");
  std::string redraw_chart_name, redraw_table, redraw_out = ".", redraw_title;
  redraw_cmd->add_option("chart", redraw_chart_name, runs::kRedrawCharts)->required();
  redraw_cmd->add_option("table", redraw_table, "the CSV to draw from")->required()->check(CLI::ExistingFile);
  redraw_cmd->add_option("--out", redraw_out, "folder for the chart's files")->capture_default_str();
  redraw_cmd->add_option("--title", redraw_title, "the chart's title (preparation)");

  auto* check_cmd = app.add_subcommand("check", "validate a recipe without running it");
  std::string check_path;
  std::vector<std::string> check_sets;
  check_cmd->add_option("recipe", check_path, "recipe file")->required();
  check_cmd->add_option("--set", check_sets, "override a key (repeatable)");
  check_cmd->add_flag("--force", force, "pass a run whose estimated wall time is over a week (as run --force)");

  auto* list_cmd = app.add_subcommand("list", "the named experiments in recipes/");
  std::string list_dir = "recipes";
  list_cmd->add_option("--dir", list_dir, "folder of recipes")->capture_default_str();

  auto* gui_cmd = app.add_subcommand("workbench", "the interactive workbench (a window, or --headless with a script)");
  gui::AppOptions gui_options;
  gui_cmd->add_option("recipe", gui_options.recipe, "recipe to open");
  gui_cmd->add_flag("--headless", gui_options.headless, "render offscreen (OSMesa), no display needed");
  gui_cmd->add_option("--script", gui_options.script, "headless: UI actions to replay, one a line");
  gui_cmd->add_option("--screenshot", gui_options.screenshot, "headless: PNG of the whole UI at the end");
  gui_cmd->add_option("--frames", gui_options.frames, "window: exit after N frames")->check(CLI::NonNegativeNumber);
  gui_cmd->add_option("--width", gui_options.width, "window width [px]")->check(CLI::Range(640, 4096));
  gui_cmd->add_option("--height", gui_options.height, "window height [px]")->check(CLI::Range(480, 4096));
  gui_cmd->add_option("--recipes", gui_options.recipes_dir, "folder the browser lists")->capture_default_str();
  gui_cmd->add_option("--steps-per-frame", gui_options.steps_per_frame, "steps granted per UI frame at start")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  gui_cmd->add_option("--max-fps", gui_options.max_fps, "window: frames per second at most, 0 unlimited")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  gui_cmd->add_option("--history-mb", gui_options.history_mb, "memory for the impact's states to scrub and branch from [MB]")
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str();

  auto* keys_cmd = app.add_subcommand("keys", "print the reference of every recipe key (Markdown)");

  auto* import_cmd = app.add_subcommand("import", "make a crater bed file from another engine's file");
  import_cmd->require_subcommand(1);
  auto* import_lammps = import_cmd->add_subcommand(
      "lammps", "a LAMMPS data file (atom_style sphere, 2d, periodic in x) as a crater bed file");
  runs::LammpsImportArgs import_args;
  double floor_y = 0.0;
  import_lammps->add_option("datafile", import_args.data_file, "LAMMPS data file")->required();
  import_lammps->add_option("--out", import_args.out, "the bed file to write")->required();
  auto* floor_y_opt = import_lammps->add_option(
      "--floor-y", floor_y, "a flat granular wall (fix wall/gran ... yplane Y) becomes a row of fixed grains below Y");
  import_lammps->add_option("--floor-diameter", import_args.floor_diameter, "diameter of those fixed grains")
      ->capture_default_str();
  import_lammps->add_option("--fixed-types", import_args.fixed_types, "atom types that become fixed grains (the floor)")
      ->delimiter(',');
  import_lammps->add_option("--projectile-types", import_args.projectile_types, "atom types that become the projectile")
      ->delimiter(',');
  import_lammps->add_option("--boundary", import_args.boundary,
                            "the boundary of the input that ran the file, e.g. \"p m p\" (a data file does not record it)");
  import_lammps->add_flag("--zero-velocities", import_args.zero_velocities, "ignore a Velocities section");

  auto* export_cmd = app.add_subcommand("export", "write a crater scene for another engine");
  export_cmd->require_subcommand(1);
  auto* export_lammps = export_cmd->add_subcommand(
      "lammps", "a bed file, bed recipe or impact recipe as a LAMMPS data file and input deck");
  runs::LammpsExportArgs export_args;
  export_lammps->add_option("input", export_args.input, "bed file, or bed or impact recipe (.toml)")->required();
  export_lammps->add_option("--out", export_args.out, "folder for scene.data and in.scene (default out/lammps/NAME)");
  export_lammps->add_option("--set", export_args.sets, "override a recipe key (repeatable)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }

  try {
    recipe::allow_long_runs(force);
    run_options.force = force;
    recipe_path = find_recipe(recipe_path);
    check_path = find_recipe(check_path);
    list_dir = find_recipe(list_dir);
    gui_options.recipe = find_recipe(gui_options.recipe);
    gui_options.recipes_dir = find_recipe(gui_options.recipes_dir);
    if (*run_cmd && *recipe_opt && !run_options.resume.empty())
      throw recipe::RecipeError({"--resume " + run_options.resume +
                                 ": a recipe is not taken as well; the folder's recipe.resolved.toml is the run's"});
    if (*run_cmd) return run(recipe_path, run_options);
    if (*merge_cmd) {
      std::vector<fs::path> dirs(merge_dirs.begin(), merge_dirs.end());
      const auto m = runs::merge_sweeps(dirs, merge_out.empty() ? dirs.front() : fs::path(merge_out), merge_partial);
      return m.missing.empty() ? kOk : kRunFailure;
    }
    if (*redraw_cmd) {
      runs::redraw_chart(redraw_chart_name, redraw_table, redraw_out, redraw_title);
      return kOk;
    }
    if (*check_cmd) {
      const recipe::Recipe r = recipe::load_recipe(check_path, check_sets);
      std::printf("%s: ok (%s recipe '%s')\n", check_path.c_str(), to_string(r.kind).c_str(), r.name.c_str());
      if (recipe::strikes_a_bed(r.kind))
        std::printf("bed: %s\n", runs::settle_check_line(r, runs::default_cache_dir()).c_str());
      return kOk;
    }
    if (*gui_cmd) {
      gui_options.cache_dir = runs::default_cache_dir();
      return gui_options.headless ? gui::run_headless(gui_options) : gui::run_window(gui_options);
    }
    if (*list_cmd) return runs::print_recipe_list(list_dir) ? kOk : kBadInput;
    if (*import_lammps) {
      if (*floor_y_opt) import_args.floor_y = floor_y;
      runs::import_lammps(import_args);
      return kOk;
    }
    if (*export_lammps) {
      export_args.cache_dir = runs::default_cache_dir();
      runs::install_interrupt_handler();
      runs::export_lammps(export_args);
      return kOk;
    }
    if (*keys_cmd) {
      std::printf("%s\nThe keys of [sweep] itself (every other key of [sweep] is one of the above, swept):\n\n%s",
                  recipe::key_reference_markdown().c_str(), recipe::sweep_key_reference_markdown().c_str());
      return kOk;
    }
  } catch (const recipe::RecipeError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  } catch (const files::OutputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  } catch (const sim::FileWriteError& e) {  // an output file that cannot be written, like its folder
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  } catch (const sim::LammpsDataError& e) {  // a data file refused, like a bad recipe
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  } catch (const sim::CheckpointError& e) {  // a checkpoint refused, like a bad bed file given to resume
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  } catch (const sim::BedFileError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kRunFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kRunFailure;
  }
  return kOk;
}
