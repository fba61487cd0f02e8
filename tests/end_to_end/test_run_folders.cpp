// A run folder holds one run: a run writes into a staging folder and its
// folder appears whole when it ends. An --out that holds a run is refused
// unless --overwrite, which replaces it only once the new run has finished;
// a run that stops early leaves the old folder as it was and keeps its own
// work in "<out>.interrupted" (or "<out>.failed"), and says which.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "tests/support/cli_helpers.hpp"

namespace fs = std::filesystem;

using crater::test::contains;
using crater::test::run_crater;
using crater::test::scratch;
using Result = crater::test::CommandResult;

namespace {

std::size_t files_in(const fs::path& dir) {
  std::size_t n = 0;
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); it != fs::directory_iterator(); ++it) ++n;
  return n;
}

// The frames of a movie, as ffprobe counts them by decoding it.
std::size_t movie_frames(const fs::path& movie) {
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
                          "-of csv=p=0 " + movie.string();
  FILE* pipe = popen(cmd.c_str(), "r");
  std::size_t n = 0;
  if (pipe && std::fscanf(pipe, "%zu", &n) != 1) n = 0;
  if (pipe) pclose(pipe);
  return n;
}

// Every file under `dir` with a hash of its bytes, to tell whether a folder was touched.
std::string fingerprint(const fs::path& dir) {
  std::string all;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      all += e.path().string() + " " + std::to_string(std::hash<std::string>{}(crater::test::file_text(e.path()))) + "\n";
  return all;
}

// A small impact, a second or two.
fs::path quick_impact_recipe(const fs::path& dir) {
  return crater::test::quick_impact_recipe(dir, "quick_impact", 2.0, "width = 120\nheight = 100\n");
}

// `crater run ARGS`, SIGINT once `when` exists.
Result interrupted_run(const std::string& args, const std::string& when, const fs::path& log,
                       const std::string& env = "") {
  return crater::test::run_and_signal("run " + args, when, "INT", log, env);
}

}  // namespace

// A second run into a folder that holds one is refused before it starts,
// naming --overwrite, and the folder is left as it was.
TEST(RunFolders, AnOutThatHoldsARunIsRefusedWithoutOverwrite) {
  const fs::path dir = scratch("folders_refused"), out = dir / "run";
  const fs::path recipe = quick_impact_recipe(dir);
  ASSERT_EQ(run_crater("run " + recipe.string() + " --out " + out.string()).code, 0);
  const std::string before = fingerprint(out);
  const Result again = run_crater("run " + recipe.string() + " --out " + out.string() + " --set impact.v0=2");
  EXPECT_EQ(again.code, 2) << again.output;
  EXPECT_TRUE(contains(again.output, "already holds a run")) << again.output;
  EXPECT_TRUE(contains(again.output, "--overwrite")) << again.output;
  EXPECT_EQ(fingerprint(out), before) << "the refused run touched the folder";
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_FALSE(contains(e.path().string(), ".part")) << e.path();
}

// --overwrite with fewer frames: the folder holds only the new run's
// frames, and its movie and frames.csv count those; a rerun without frames
// leaves no movie, montage or frame of the first.
TEST(RunFolders, OverwriteReplacesTheWholeFolder) {
  const fs::path dir = scratch("folders_overwrite"), out = dir / "run";
  const fs::path recipe = quick_impact_recipe(dir);
  const Result many = run_crater("run " + recipe.string() + " --out " + out.string() + " --set frames.every=0.1");
  ASSERT_EQ(many.code, 0) << many.output;
  const std::size_t first_frames = files_in(out / "frames");
  ASSERT_GE(first_frames, 15u);
  const Result few = run_crater("run " + recipe.string() + " --out " + out.string() +
                                " --set frames.every=0.5 --overwrite");
  ASSERT_EQ(few.code, 0) << few.output;
  EXPECT_TRUE(contains(few.output, "replaced")) << few.output;
  const std::size_t frames = files_in(out / "frames");
  EXPECT_LT(frames, first_frames / 2);
  EXPECT_EQ(frames, 5u) << "a frame each 0.5 over 2 time units, and the first";
  EXPECT_EQ(movie_frames(out / "movie.mp4"), frames) << "the movie is made of this run's frames only";
  EXPECT_TRUE(contains(crater::test::file_text(out / "recipe.resolved.toml"), "every = 0.5"));
  const Result none = run_crater("run " + recipe.string() + " --out " + out.string() +
                                 " --set frames.every=0 --overwrite");
  ASSERT_EQ(none.code, 0) << none.output;
  for (const char* f : {"frames", "frames.csv", "movie.mp4", "montage.png"})
    EXPECT_FALSE(fs::exists(out / f)) << f << " of the earlier run is still there";
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

// A Poncelet recipe run over an impact's folder: the recipe in the folder is
// the model's, and nothing of the impact stays (its summary.json once stayed
// beside the new recipe and disagreed with it).
TEST(RunFolders, AnotherKindOverAnImpactLeavesOnlyItsOwnFiles) {
  const fs::path dir = scratch("folders_kind"), out = dir / "run";
  ASSERT_EQ(run_crater("run " + quick_impact_recipe(dir).string() + " --out " + out.string()).code, 0);
  const Result p = run_crater("run recipes/fig3_poncelet.toml --set model.points=4 --out " + out.string() +
                              " --overwrite");
  ASSERT_EQ(p.code, 0) << p.output;
  EXPECT_TRUE(contains(crater::test::file_text(out / "recipe.resolved.toml"), "kind = \"poncelet\"")) << crater::test::file_text(out / "recipe.resolved.toml");
  EXPECT_TRUE(fs::exists(out / "poncelet_curves.csv"));
  EXPECT_TRUE(contains(crater::test::file_text(out / "summary.json"), "\"kind\": \"poncelet\""))
      << "the summary is the model's";
  for (const char* f : {"track.csv", "energy.csv", "final.bed"})
    EXPECT_FALSE(fs::exists(out / f)) << f << " of the impact is still there";
}

// An --overwrite run interrupted half way: the old run is untouched, the new
// one's partial work is in run.interrupted, and the message lists what is there.
TEST(RunFolders, AnInterruptedOverwriteLeavesTheOldRunAndSaysWhereItsWorkIs) {
  const fs::path dir = scratch("folders_interrupted"), out = dir / "run";
  const fs::path recipe = quick_impact_recipe(dir);
  ASSERT_EQ(run_crater("run " + recipe.string() + " --out " + out.string()).code, 0);
  const std::string before = fingerprint(out);
  const Result r = interrupted_run(recipe.string() + " --out " + out.string() +
                                       " --set run.max_time=200 --set run.rest_speed=1e-9 --set frames.every=0.05 --overwrite",
                                   out.string() + ".*.part/frames/frame_00005.png", dir / "log.txt");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_EQ(fingerprint(out), before) << "the interrupted run changed the old folder";
  const fs::path kept = dir / "run.interrupted";
  ASSERT_TRUE(fs::is_directory(kept)) << r.output;
  EXPECT_TRUE(contains(r.output, out.string() + " is as it was")) << r.output;
  EXPECT_TRUE(contains(r.output, kept.string())) << r.output;
  EXPECT_TRUE(contains(crater::test::file_text(kept / "recipe.resolved.toml"), "max_time = 200"));
  EXPECT_FALSE(fs::exists(kept / "summary.json"));
  // The message lists the frames the folder holds, as many as there are.
  const std::size_t frames = files_in(kept / "frames");
  EXPECT_GT(frames, 0u);
  EXPECT_TRUE(contains(r.output, "frames/ (" + std::to_string(frames) + " file")) << r.output;
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_FALSE(contains(e.path().string(), ".part")) << e.path();
}

// A bed preparation with frames, interrupted: no run folder is made, the
// frames so far are in run.interrupted, and the message counts them.
TEST(RunFolders, AnInterruptedFilmedBedSaysWhatItKept) {
  const fs::path dir = scratch("folders_bed"), out = dir / "bed", cache = scratch("cache_folders_bed");
  fs::create_directories(dir);
  const Result r = interrupted_run("recipes/small_bed.toml --out " + out.string() +
                                       " --set frames.every=0.2 --set frames.width=100 --set frames.height=100",
                                   out.string() + ".*.part/frames/frame_00002.png", dir / "log.txt",
                                   "CRATER_CACHE=" + cache.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(contains(r.output, out.string() + " was not made")) << r.output;
  const fs::path kept = dir / "bed.interrupted";
  ASSERT_TRUE(fs::is_directory(kept)) << r.output;
  const std::size_t frames = files_in(kept / "frames");
  EXPECT_GT(frames, 0u) << r.output;
  EXPECT_TRUE(contains(r.output, "frames/ (" + std::to_string(frames) + " file")) << r.output;
  EXPECT_FALSE(fs::exists(kept / "bed.bed"));
  EXPECT_FALSE(fs::exists(kept / "summary.json"));
}

// A run that breaks a health limit (here an overlap limit far below what a
// pour reaches) stops with exit 1, says why, and keeps the diagnostic in
// <out>.failed with no result: no summary, no bed, nothing cached.
TEST(RunFolders, AHealthFailureKeepsItsDiagnosticInAFailedFolder) {
  const fs::path dir = scratch("folders_health"), out = dir / "run", cache = scratch("cache_health");
  const Result r = run_crater("run recipes/small_bed.toml --out " + out.string() +
                                  " --set bed.n_grains=300 --set bed.width=15 --set health.max_overlap=0.001",
                              "CRATER_CACHE=" + cache.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "health check failed at step")) << r.output;
  EXPECT_TRUE(contains(r.output, "past health.max_overlap = 0.001")) << r.output;
  EXPECT_FALSE(fs::exists(out));
  const fs::path failed = dir / "run.failed";
  const std::string report = crater::test::file_text(failed / "health_failure.txt");
  for (const char* part : {"step: ", "time: ", "fault: overlap", "particle grain ", "position (", "velocity (",
                           "(in contact)"})
    EXPECT_TRUE(contains(report, part)) << part << "\n" << report;
  EXPECT_TRUE(contains(r.output, (failed / "health_failure.txt").string())) << r.output;
  EXPECT_FALSE(fs::exists(failed / "summary.json"));
  EXPECT_FALSE(fs::exists(failed / "bed.bed"));
  EXPECT_FALSE(fs::exists(cache / "beds")) << "a failed preparation is not cached";
  for (const auto& e : fs::recursive_directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".part") << e.path();
}
