#pragma once
// One recipe run into its run folder, as `crater run` does it and as the
// Python module's crater.run does it (one function, so both write the same
// folder the same way): the staged folder (files/staged_folder.hpp), the
// kind's runner from the registry, and what becomes of the folder at the
// end (published, or kept as NAME.interrupted or NAME.failed), with the
// messages on stderr. The caller decides how a stop is asked for
// (install_interrupt_handler on the command line) and parses its arguments.
#include <filesystem>
#include <string>

#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

// The bed cache: $CRATER_CACHE, else out/cache (relative to the working folder).
std::filesystem::path default_cache_dir();
// Where a run goes when no folder is given: out/NAME-YYYYMMDD-HHMMSS.
std::filesystem::path default_run_folder(const recipe::Recipe& r);
// Where a sweep goes when no folder is given: out/NAME, no timestamp, so the
// same command (or the workbench, playing the same recipe) resumes it.
std::filesystem::path default_sweep_folder(const recipe::Recipe& r);

struct RecipeRunRequest {
  std::filesystem::path out;        // the run folder
  bool overwrite = false;           // replace a run in `out` once this one has finished
  std::filesystem::path cache_dir;  // the bed cache
  // A stopped run's folder (NAME.interrupted) this run continues: copied
  // into the staging folder first, removed once this run is published.
  std::filesystem::path resume_from;
  std::string recipe_label;  // how the log names the recipe ("run: LABEL -> OUT"); empty: r.path
};

enum class RunEnd {
  Finished,     // published as `out`
  Interrupted,  // a stop was requested: kept as `out`.interrupted
  Failed,       // a health check stopped it: kept as `out`.failed with its report
};

struct RecipeRunOutcome {
  RunEnd end = RunEnd::Finished;
  std::filesystem::path folder;  // where the run's files are now
  std::string message;           // Failed: what the health check found
};

// Runs one recipe (not a sweep) into req.out. Refuses, before anything is
// made, an `out` that holds a run unless req.overwrite (files::OutputError).
// Any other failure leaves nothing of this run, says so on stderr and is
// rethrown.
RecipeRunOutcome run_recipe(const recipe::Recipe& r, const RecipeRunRequest& req);

}  // namespace crater::runs
