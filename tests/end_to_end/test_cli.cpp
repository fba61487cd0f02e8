// The `crater` command as a user meets it: exit codes (0 ok, 2 bad input,
// 1 run failure), messages that name file, line and key, nothing written on
// bad input, a resolved recipe and summary in the run folder, and the bed
// cache reused on the second run.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/cli_helpers.hpp"
#include "workbench/files/csv_table.hpp"

namespace fs = std::filesystem;

using crater::test::contains;
using crater::test::run_crater;
using crater::test::scratch;
using Result = crater::test::CommandResult;

TEST(Cli, VersionAndHelp) {
  EXPECT_EQ(run_crater("--version").code, 0);
  EXPECT_TRUE(contains(run_crater("--version").output, "crater "));
  const Result help = run_crater("--help");
  EXPECT_EQ(help.code, 0);
  for (const char* sub : {"run", "check", "list", "merge"}) EXPECT_TRUE(contains(help.output, sub));
  const Result run_help = run_crater("run --help");
  for (const char* option : {"--out", "--set", "--jobs", "--shard", "--point"})
    EXPECT_TRUE(contains(run_help.output, option)) << option;
  EXPECT_EQ(run_crater("frobnicate").code, 2);
}

TEST(Cli, CheckAcceptsShippedRecipes) {
  for (const char* r : {"recipes/default.toml", "recipes/small_bed.toml", "recipes/bed_preparation.toml"}) {
    const Result res = run_crater(std::string("check ") + r);
    EXPECT_EQ(res.code, 0) << res.output;
  }
}

TEST(Cli, BadRecipesExitWithTwoAndNameFileLineKey) {
  struct Case {
    const char* file;
    const char* key;
    const char* says;
  };
  const Case cases[] = {
      {"unknown_key.toml", "bed.n_grain", "did you mean 'bed.n_grains'"},
      {"wrong_type.toml", "", "expected"},
      {"negative_diameter.toml", "bed.diameter_min", "must be > 0"},
      {"negative_mu.toml", "material.mu", "must be >= 0"},
      {"packing_above_one.toml", "bed.insertion_packing", "must be"},
      {"dt_too_large.toml", "preparation.dt", "t_c ="},
      {"missing_name_and_bed.toml", "name", "missing"},
      {"invalid_syntax.toml", "", "invalid TOML"},
  };
  for (const Case& c : cases) {
    const fs::path out = scratch(c.file);
    const Result res = run_crater(std::string("run tests/recipes/") + c.file + " --out " + out.string());
    EXPECT_EQ(res.code, 2) << c.file << "\n" << res.output;
    EXPECT_TRUE(contains(res.output, std::string("tests/recipes/") + c.file + ":")) << res.output;
    EXPECT_TRUE(contains(res.output, c.key)) << res.output;
    EXPECT_TRUE(contains(res.output, c.says)) << res.output;
    EXPECT_FALSE(fs::exists(out)) << "bad input must write nothing: " << c.file;
  }
}

TEST(Cli, BadOverrideAndUnwritableOutputAreBadInput) {
  const Result r = run_crater("check recipes/small_bed.toml --set bed.width=-1");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.output, "--set bed.width=-1")) << r.output;
  const fs::path file = scratch("a_file");
  std::ofstream(file.string()) << "x";
  const Result w = run_crater("run recipes/small_bed.toml --out " + (file / "run").string());
  EXPECT_EQ(w.code, 2);
  EXPECT_TRUE(contains(w.output, "cannot create output folder")) << w.output;
  EXPECT_EQ(run_crater("run no/such/recipe.toml").code, 2);
}

TEST(Cli, RunWritesRunFolderAndReusesTheCachedBed) {
  const fs::path out1 = scratch("run1"), out2 = scratch("run2"), cache = scratch("cache");
  const std::string env = "CRATER_CACHE=" + cache.string();
  const std::string tiny = " --set bed.n_grains=300 --set bed.width=15 --set preparation.taps=1";
  const Result first = run_crater("run recipes/small_bed.toml --out " + out1.string() + tiny, env);
  ASSERT_EQ(first.code, 0) << first.output;
  for (const char* f : {"recipe.resolved.toml", "summary.json", "bed.bed", "packing_profile.csv"})
    EXPECT_TRUE(fs::exists(out1 / f)) << f;
  EXPECT_TRUE(contains(first.output, "preparing 300 grains"));
  // The resolved recipe is itself a valid recipe with the overrides applied.
  const Result again = run_crater("check " + (out1 / "recipe.resolved.toml").string());
  EXPECT_EQ(again.code, 0) << again.output;
  std::stringstream resolved;
  resolved << std::ifstream(out1 / "recipe.resolved.toml").rdbuf();
  EXPECT_TRUE(contains(resolved.str(), "n_grains = 300"));
  // Second run: same bed parameters, so the cache answers.
  const Result second = run_crater("run recipes/small_bed.toml --out " + out2.string() + tiny, env);
  ASSERT_EQ(second.code, 0) << second.output;
  EXPECT_TRUE(contains(second.output, "reusing")) << second.output;
  std::stringstream summary;
  summary << std::ifstream(out2 / "summary.json").rdbuf();
  EXPECT_TRUE(contains(summary.str(), "\"from_cache\": true"));
  // Changing a key that shapes the bed misses the cache.
  const Result third = run_crater("run recipes/small_bed.toml --out " + scratch("run3").string() + tiny +
                                  " --set bed.seed=7",
                              env);
  EXPECT_TRUE(contains(third.output, "preparing")) << third.output;
}

// Ctrl-C stops a run within a second whatever its step: an impact stepped at
// dt = 1e-7 with one sample a time unit takes 10^7 steps between samples
// (minutes on the quick bed), and the stepping loop itself must notice the
// interrupt, not only the sampling around it.
TEST(Cli, InterruptStopsARunWithinASecondWhateverItsStep) {
  const fs::path dir = scratch("interrupt_fast");
  fs::create_directories(dir);
  const fs::path recipe = dir / "tiny_step.toml";
  std::ofstream(recipe) << "kind = \"impact\"\nname = \"tiny_step\"\n[impact]\nbed_file = \""
                        << CRATER_SOURCE_DIR << "/tests/data/quick_bed.bed\"\ndiameter = 6.0\ndensity_ratio = 2.0\n"
                        << "v0 = 1.0\n[run]\ndt = 1e-7\nsample_interval = 1.0\nmax_time = 30.0\n[settle]\nenabled = false\n";
  const fs::path out = dir / "run", times = dir / "times.txt";
  // The wall time from the SIGINT to the exit, written by the shell, polled
  // every 20 ms for at most 20 s (a run that ignores the interrupt is then killed).
  const std::string cmd = "(" CRATER_EXE " run " + recipe.string() + " --out " + out.string() +
                          " >" + (dir / "log.txt").string() + " 2>&1 & pid=$!; sleep 2; t0=$(date +%s.%N); "
                          "kill -INT $pid; for i in $(seq 1000); do kill -0 $pid 2>/dev/null || break; sleep 0.02; done; "
                          "t1=$(date +%s.%N); kill -KILL $pid 2>/dev/null; wait $pid; "
                          "echo $? $t0 $t1 > " + times.string() + ")";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(times);
  int code = -1;
  double t0 = 0, t1 = 0;
  in >> code >> t0 >> t1;
  EXPECT_EQ(code, 1) << std::ifstream(dir / "log.txt").rdbuf();
  EXPECT_LT(t1 - t0, 1.0) << "seconds from SIGINT to exit";
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

// A bed recipe with [frames] films its preparation: at least one
// frame in every phase, frames.csv naming the phases in protocol order, a
// montage of one panel per phase, the movie, and always the timeline
// preparation.csv with its chart; summary.json carries the structure.
TEST(Cli, BedRecipeWithFramesFilmsEveryPhaseInOrder) {
  const fs::path out = scratch("bed_film"), cache = scratch("cache_bed_film");
  const Result r = run_crater("run recipes/small_bed.toml --out " + out.string() +
                                  " --set bed.n_grains=300 --set bed.width=15 --set preparation.taps=2"
                                  " --set preparation.pour_time=3 --set frames.every=1.0 --set frames.width=160"
                                  " --set frames.height=200 --set frames.colour=packing",
                              "CRATER_CACHE=" + cache.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"frames.csv", "montage.png", "movie.mp4", "preparation.csv", "preparation.png",
                        "preparation.gp", "summary.json", "frames/frame_00000.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f << "\n" << r.output;
  const crater::files::CsvTable csv = crater::files::read_csv_table(out / "frames.csv");
  EXPECT_EQ(csv.header, (std::vector<std::string>{"file", "time", "phase"}));
  std::vector<std::string> phases;  // in order of first appearance
  double last_t = -1.0;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    const double t = csv.number(i, "time");
    EXPECT_GE(t, last_t) << csv.lines[i];
    last_t = t;
    EXPECT_TRUE(fs::exists(out / csv.text(i, "file"))) << csv.lines[i];
    const std::string& phase = csv.text(i, "phase");
    if (phases.empty() || phases.back() != phase) phases.push_back(phase);
  }
  const std::vector<std::string> expected = {"insertion", "pour",       "press", "shear", "tap 1/2",
                                             "tap 2/2",   "wall removed", "relax (drag)", "relax"};
  EXPECT_EQ(phases, expected) << "every phase filmed, once, in protocol order";
  std::stringstream summary;
  summary << std::ifstream(out / "summary.json").rdbuf();
  for (const char* key : {"\"structure\"", "\"crystalline_fraction\"", "\"largest_void\"", "\"rattler_fraction\"",
                          "\"packing_range\"", "\"warnings\""})
    EXPECT_TRUE(contains(summary.str(), key)) << key;
  // A second run without frames takes the bed from the cache and still has its timeline.
  const fs::path again = scratch("bed_film_again");
  const Result c = run_crater("run recipes/small_bed.toml --out " + again.string() +
                                  " --set bed.n_grains=300 --set bed.width=15 --set preparation.taps=2"
                                  " --set preparation.pour_time=3",
                              "CRATER_CACHE=" + cache.string());
  ASSERT_EQ(c.code, 0) << c.output;
  EXPECT_TRUE(contains(c.output, "reusing")) << c.output;
  EXPECT_TRUE(fs::exists(again / "preparation.png"));
  EXPECT_FALSE(fs::exists(again / "frames.csv"));
}

TEST(Cli, ListShowsEveryRecipeWithItsDescription) {
  const Result r = run_crater("list");
  EXPECT_EQ(r.code, 0);
  for (const char* f : {"default.toml", "small_bed.toml", "bed_preparation.toml"})
    EXPECT_TRUE(contains(r.output, f)) << r.output;
  EXPECT_TRUE(contains(r.output, "20,000 grains"));
  EXPECT_TRUE(contains(r.output, "impact sweep of 42")) << "a sweep says how many runs it makes\n" << r.output;
}

TEST(Cli, ImpactRunWritesTrackEnergyChartAndAskedForFrames) {
  const fs::path out = scratch("impact"), plain = scratch("impact_plain"), cache = scratch("cache_impact");
  const std::string env = "CRATER_CACHE=" + cache.string();
  const std::string small =
      " --set frames.width=160 --set frames.height=200 --set frames.every=0.5 --set run.max_time=6";
  const Result r = run_crater("run recipes/default.toml --out " + out.string() + small, env);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"recipe.resolved.toml", "summary.json", "track.csv", "energy.csv", "final.bed",
                        "energy_partition.png", "energy_partition.svg", "energy_partition.gp", "montage.png",
                        "movie.mp4", "frames/frame_00000.png", "frames/frame_00001.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f << "\n" << r.output;
  std::stringstream summary;
  summary << std::ifstream(out / "summary.json").rdbuf();
  EXPECT_TRUE(contains(summary.str(), "\"depth\": "));
  EXPECT_TRUE(contains(summary.str(), "\"final_shares\": "));
  // Frame capture is attached only when the recipe asks for it.
  const Result p = run_crater("run recipes/default.toml --out " + plain.string() +
                              " --set frames.every=0 --set frames.snapshot_early=-1 --set frames.snapshot_late=-1"
                              " --set run.max_time=6",
                          env);
  ASSERT_EQ(p.code, 0) << p.output;
  EXPECT_TRUE(contains(p.output, "reusing")) << "the bed comes from the cache the first run filled";
  EXPECT_FALSE(fs::exists(plain / "frames"));
  EXPECT_FALSE(fs::exists(plain / "movie.mp4"));
  EXPECT_TRUE(fs::exists(plain / "energy_partition.png"));
}

// Any thread count gives the same run: --threads 1 and --threads 3 (more
// than this machine's cores) write the same track, energy and final bed,
// byte for byte, and each summary says how many threads it had.
TEST(Cli, ThreadCountChangesNoResult) {
  const fs::path one = scratch("threads1"), three = scratch("threads3"), cache = scratch("cache_threads");
  // Every loop shared out even on this 1,000-grain bed (64 items a thread at least).
  const std::string env = "CRATER_CACHE=" + cache.string() + " CRATER_ITEMS_PER_THREAD=64";
  const std::string args = " --set frames.every=0 --set frames.snapshot_early=-1 --set frames.snapshot_late=-1"
                           " --set run.max_time=1";
  const Result a = run_crater("run recipes/default.toml --threads 1 --out " + one.string() + args, env);
  ASSERT_EQ(a.code, 0) << a.output;
  const Result b = run_crater("run recipes/default.toml --threads 3 --out " + three.string() + args, env);
  ASSERT_EQ(b.code, 0) << b.output;
  const auto text = [](const fs::path& f) {
    std::stringstream ss;
    ss << std::ifstream(f, std::ios::binary).rdbuf();
    return ss.str();
  };
  for (const char* f : {"track.csv", "energy.csv", "final.bed", "recipe.resolved.toml"})
    EXPECT_TRUE(text(one / f) == text(three / f)) << f << " differs between 1 and 3 threads";
  EXPECT_TRUE(contains(text(one / "summary.json"), "\"threads\": 1")) << text(one / "summary.json");
  EXPECT_TRUE(contains(text(three / "summary.json"), "\"threads\": 3"));
  EXPECT_TRUE(contains(text(three / "summary.json"), "\"vector_unit\": "));
}

TEST(Cli, PonceletRecipeWritesCurvesAndCharts) {
  const fs::path out = scratch("fig3");
  const Result r = run_crater("run recipes/fig3_poncelet.toml --out " + out.string() + " --set model.points=8");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"poncelet_curves.csv", "poncelet_3d.png", "poncelet_3d.gp", "poncelet_2d.svg"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::stringstream in;
  in << std::ifstream(out / "poncelet_curves.csv").rdbuf();
  const std::string csv = in.str();
  EXPECT_EQ(csv.rfind("# crater output schema 1 (docs/output_schema.md)\nshape,rho_g_over_rho_b,v0,H,d,t_stop\n", 0), 0u);
  // The schema line, the header, and 2 shapes × 3 ratios × (8 speeds + v0 = 0) rows.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2 + 2 * 3 * 9);
}

// Odd inputs are refused where they enter, with what would be valid: a folder
// given as a recipe, no sweep runs at a time, more threads than the cores can use.
TEST(Cli, OddInputsAreRefusedWhereTheyEnter) {
  const Result folder = run_crater("check recipes");
  EXPECT_EQ(folder.code, 2) << folder.output;
  EXPECT_TRUE(contains(folder.output, "recipes: is a folder, not a recipe file")) << folder.output;
  const Result jobs = run_crater("run recipes/small_impact.toml -j 0");
  EXPECT_EQ(jobs.code, 2) << jobs.output;
  EXPECT_TRUE(contains(jobs.output, "--jobs: Value 0 not in range 1 to 4096")) << jobs.output;
  const Result threads = run_crater("run recipes/small_impact.toml --threads 100000");
  EXPECT_EQ(threads.code, 2) << threads.output;
  EXPECT_TRUE(contains(threads.output, "100000 threads: give 0 (every core) to")) << threads.output;
  EXPECT_TRUE(contains(threads.output, "4 a core on this machine's")) << threads.output;
}

// Recipes are found from any working directory: as given if they are there,
// else in $CRATER_RECIPES, then in this build's recipe folder (a leading
// "recipes/" naming that folder).
TEST(Cli, RecipesAreFoundFromAnyWorkingDirectory) {
  const fs::path elsewhere = scratch("elsewhere");
  fs::create_directories(elsewhere);
  const std::string there = "cd " + elsewhere.string() + " &&";
  const Result list = run_crater("list", there);
  EXPECT_EQ(list.code, 0) << list.output;
  EXPECT_TRUE(contains(list.output, "fig2_energy_partition.toml")) << list.output;
  const Result check = run_crater("check recipes/small_impact.toml", there);
  EXPECT_EQ(check.code, 0) << check.output;
  EXPECT_TRUE(contains(check.output, "recipes/small_impact.toml: ok (impact recipe 'small_impact')")) << check.output;
  // $CRATER_RECIPES first: a recipe of its own, by its bare name.
  const fs::path mine = elsewhere / "mine";
  fs::create_directories(mine);
  std::ofstream(mine / "probe.toml") << "kind = \"poncelet\"\nname = \"probe\"\n";
  const Result own = run_crater("check probe.toml", there + " CRATER_RECIPES=" + mine.string());
  EXPECT_EQ(own.code, 0) << own.output;
  EXPECT_TRUE(contains(own.output, (mine / "probe.toml").string() + ": ok (poncelet recipe 'probe')")) << own.output;
  // Nowhere: the message names what was given.
  const Result none = run_crater("check no_such_recipe.toml", there);
  EXPECT_EQ(none.code, 2) << none.output;
  EXPECT_TRUE(contains(none.output, "no_such_recipe.toml: cannot open the recipe file")) << none.output;
}
