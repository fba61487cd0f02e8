#include "workbench/runs/run_recipe.hpp"

#include <fmt/core.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "sim/core/health_check.hpp"
#include "sim/io/atomic_file.hpp"
#include "workbench/files/run_folder.hpp"
#include "workbench/files/staged_folder.hpp"
#include "workbench/runs/kind.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

namespace {
std::string timestamp() {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&now));
  return buf;
}
}  // namespace

fs::path default_cache_dir() {
  if (const char* env = std::getenv("CRATER_CACHE")) return env;
  return "out/cache";
}

fs::path default_run_folder(const recipe::Recipe& r) {
  return fs::path("out") / fmt::format("{}-{}", r.name, timestamp());
}

fs::path default_sweep_folder(const recipe::Recipe& r) { return fs::path("out") / r.name; }

RecipeRunOutcome run_recipe(const recipe::Recipe& r, const RecipeRunRequest& req) {
  const fs::path& run_dir = req.out;
  // Refused before anything is made: an out folder that holds a run, without overwrite.
  files::StagedFolder stage(run_dir, req.overwrite);
  // A resumed run starts from a copy of the stopped one's folder: its
  // frames so far and its checkpoint, which the runner continues from.
  if (!req.resume_from.empty()) {
    fs::copy(req.resume_from, stage.dir(), fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    // What a killed run was writing when it died is no part of it.
    sim::remove_temporaries(stage.dir());
  }
  const std::string before = stage.target_existed() ? fmt::format("{} is as it was", run_dir.string())
                                                    : fmt::format("{} was not made", run_dir.string());
  const std::string label = req.recipe_label.empty() ? r.path : req.recipe_label;
  std::fprintf(stderr, "run: %s -> %s\n", label.c_str(), run_dir.c_str());
  RecipeRunOutcome out;
  bool interrupted = false;
  try {
    interrupted = kind_of(r.kind).run(r, stage.dir(), req.cache_dir).interrupted;
  } catch (const sim::HealthError& e) {
    // The run went wrong: no result is kept, only what happened.
    sim::write_file_atomic(files::run_folder::health_failure(stage.dir()), e.report);
    out.end = RunEnd::Failed;
    out.folder = stage.keep_as("failed");
    out.message = e.what();
    std::fprintf(stderr, "run: %s\nrun: stopped; %s; the particle, its neighbours and contacts are in %s\n",
                 e.what(), before.c_str(), files::run_folder::health_failure(out.folder).c_str());
    return out;
  } catch (const std::exception&) {
    std::fprintf(stderr, "run: failed; %s, and nothing of this run is kept\n", before.c_str());
    throw;
  }
  if (interrupted) {
    out.end = RunEnd::Interrupted;
    out.folder = stage.keep_as("interrupted");
    std::fprintf(stderr, "run: interrupted; %s; what this run made is in %s: %s\n", before.c_str(),
                 out.folder.c_str(), files::folder_listing(out.folder).c_str());
    if (fs::exists(files::run_folder::checkpoint(out.folder)))
      std::fprintf(stderr, "run: continue it with: crater run --resume %s%s\n", out.folder.c_str(),
                   stage.target_existed() ? " --overwrite" : "");
    return out;
  }
  stage.publish();
  out.folder = run_dir;
  // The stopped run's folder has become this one.
  if (!req.resume_from.empty() && fs::exists(req.resume_from) && !fs::equivalent(req.resume_from, run_dir))
    fs::remove_all(req.resume_from);
  std::fprintf(stderr, "run: done, outputs in %s%s\n", run_dir.c_str(),
               stage.target_existed() ? " (the previous run there replaced)" : "");
  return out;
}

}  // namespace crater::runs
