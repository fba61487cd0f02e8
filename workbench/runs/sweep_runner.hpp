#pragma once
// Runs a sweep (an impact recipe with a [sweep] section): every point in its
// own run folder, N at a time as child processes of this executable, sharing
// the cached bed; then gathers results.csv. The sweep folder holds
//   points.csv         index, run folder, swept values (the sweep's definition);
//                      with sweep.ensemble > 1 also ensemble_point, ensemble_member
//   sweep.toml         the recipe it came from and the chart to draw
//   runs/<label>/      one impact run each (result.csv and summary.json last)
//   results.csv        points.csv's columns + result.csv's, one row per finished run
//   results-shard-i-of-N.csv   instead, for `--shard i/N`
//   ensemble.csv       one row per point (its runs' mean, standard error, sd), once the sweep is whole
// A run folder whose result is complete and whose resolved recipe equals the
// point's is reused, so a stopped sweep resumes where it was.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

struct SweepOptions {
  std::string recipe_path;        // the sweep recipe (children re-read it)
  std::vector<std::string> sets;  // the user's --set, applied to every point
  int jobs = 1;                   // runs at a time
  bool force = false;             // crater run --force, passed to every run
  int threads = 1;                // each run's threads (crater run --threads)
  int shard = 1, shards = 1;      // --shard i/N: the points with index % N == i - 1
  std::filesystem::path cache_dir;
};

struct SweepOutcome {
  std::size_t points = 0;    // in the whole sweep
  std::size_t in_shard = 0;  // this process's share
  std::size_t reused = 0, ran = 0, failed = 0;
  bool interrupted = false;
  bool complete = false;     // every point of the share has a result
  double wall_seconds = 0.0;
};

// "2/8" -> {2, 8}; throws std::invalid_argument unless 1 <= i <= N.
std::pair<int, int> parse_shard(const std::string& text);

// The recipe of one point: the sweep file, then the user's --set, then the
// point's own values. Throws RecipeError naming the point.
recipe::Recipe load_sweep_point(const recipe::Recipe& sweep, const std::vector<std::string>& sets,
                                std::size_t index);

SweepOutcome run_sweep(const recipe::Recipe& sweep, const std::filesystem::path& dir, const SweepOptions& options);

// The threads of each run when none are asked for: the recipe's, else each
// run's share of the cores with `jobs` at a time.
int default_sweep_threads(const recipe::Recipe& sweep, int jobs);

// A finished run in `run` that a sweep takes as it is: it ran exactly this
// point's recipe and wrote the columns this version writes.
bool run_reusable(const std::filesystem::path& run, const recipe::Recipe& point);

// results.csv as it would be written now from the runs finished so far in
// the sweep folder `dir` (points.csv's columns + result.csv's), so a figure
// can fill in while the sweep runs. Throws files::OutputError without points.csv.
std::string gathered_results(const std::filesystem::path& dir);

// `crater merge`: gathers the runs of the same sweep from several folders
// (shards run on other machines, or in one shared folder) into `out`, which
// then holds a whole sweep folder: points.csv, runs/, results.csv, charts.
// Throws files::OutputError if the folders are not of one sweep, or (unless
// `partial`) if a point has no finished run in any of them.
struct MergeOutcome {
  std::size_t points = 0, found = 0;
  std::vector<std::string> missing;
};
MergeOutcome merge_sweeps(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out,
                          bool partial);

}  // namespace crater::runs
