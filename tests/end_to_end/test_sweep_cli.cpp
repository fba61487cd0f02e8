// Sweeps from the command line: `crater run SWEEP -j N` runs every point in
// its own folder and gathers results.csv; a sweep stopped with Ctrl-C resumes
// without redoing finished runs and ends with the same results.csv as one
// never stopped; shards run apart and merged equal the whole sweep.
// "The same" means every column but wall_seconds, the one column that
// differs between two runs of the same recipe (the simulation is
// bit-deterministic, test_determinism).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/cli_helpers.hpp"
#include "workbench/files/csv_table.hpp"

namespace fs = std::filesystem;
namespace files = crater::files;
using crater::test::contains;
using crater::test::run_crater;
using crater::test::scratch;

namespace {

const std::string kSweep = "tests/recipes/small_sweep.toml";
constexpr std::size_t kPoints = 4;  // 2 balls x 2 speeds

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A CSV's header and rows (its schema line left out).
std::vector<std::string> lines_of(const std::string& text) { return crater::files::csv_lines(text); }

// results.csv without its last column (wall_seconds).
std::vector<std::string> without_wall_time(const fs::path& csv) {
  std::vector<std::string> out;
  for (const std::string& line : lines_of(read_text(csv))) out.push_back(line.substr(0, line.rfind(',')));
  return out;
}

std::size_t finished_runs(const fs::path& dir) {
  std::size_t n = 0;
  if (!fs::exists(dir / "runs")) return 0;
  for (const auto& e : fs::directory_iterator(dir / "runs")) n += fs::exists(e.path() / "result.csv") ? 1 : 0;
  return n;
}

std::string cache_env() { return "CRATER_CACHE=" + (fs::temp_directory_path() / "crater_runs_test_sweep_cache").string(); }

// The uninterrupted sweep every other result is compared with, in a folder
// of the calling test's own (ctest runs the tests of a suite in parallel).
fs::path reference_sweep(const std::string& test) {
  const fs::path dir = scratch("sweep_reference_" + test);
  const auto r = run_crater("run " + kSweep + " -j 2 --out " + dir.string(), cache_env());
  EXPECT_EQ(r.code, 0) << r.output;
  return dir;
}

}  // namespace

TEST(SweepCli, RunsEveryPointInItsFolderAndGathersResults) {
  const fs::path dir = reference_sweep("runs");
  const auto rows = lines_of(read_text(dir / "results.csv"));
  ASSERT_EQ(rows.size(), 1 + kPoints);
  EXPECT_EQ(rows[0].rfind("index,run,impact.diameter,impact.density_ratio,impact.v0,diameter,", 0), 0u) << rows[0];
  EXPECT_TRUE(contains(rows[0], ",depth,H,scaled_energy,"));
  EXPECT_EQ(rows[1].rfind("0,diameter=6.0_density_ratio=2.0_v0=0.0,6.0,2.0,0.0,", 0), 0u) << rows[1];
  EXPECT_EQ(rows[4].rfind("3,diameter=8.0_density_ratio=3.0_v0=3.0,8.0,3.0,3.0,", 0), 0u) << rows[4];
  for (const char* f : {"points.csv", "sweep.toml", "depth_scaling.png", "depth_scaling_fit.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  for (const auto& e : fs::directory_iterator(dir / "runs"))
    for (const char* f : {"recipe.resolved.toml", "log.txt", "track.csv", "result.csv", "summary.json"})
      EXPECT_TRUE(fs::exists(e.path() / f)) << e.path() / f;

  // Again: every run is reused, so results.csv is byte-identical.
  const std::string before = read_text(dir / "results.csv");
  const auto again = run_crater("run " + kSweep + " -j 2 --out " + dir.string(), cache_env());
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_TRUE(contains(again.output, "4 finished before, 0 to run")) << again.output;
  EXPECT_EQ(read_text(dir / "results.csv"), before);

  // A changed recipe is a different run: nothing is reused.
  const auto changed = run_crater("run " + kSweep + " --set run.max_time=1.5 --out " + dir.string(), cache_env());
  EXPECT_EQ(changed.code, 0) << changed.output;
  EXPECT_TRUE(contains(changed.output, "0 finished before, 4 to run")) << changed.output;
}

TEST(SweepCli, InterruptedSweepResumesToTheSameResults) {
  const fs::path reference = reference_sweep("interrupted");
  const fs::path dir = scratch("sweep_interrupted");
  // One run at a time; Ctrl-C (SIGINT) as soon as the first has finished.
  const std::string cmd = "cd " CRATER_SOURCE_DIR " && (" + cache_env() + " " CRATER_EXE " run " + kSweep +
                          " -j 1 --out " + dir.string() + " >" + (dir.string() + ".log") +
                          " 2>&1 & pid=$!; until ls " + dir.string() +
                          "/runs/*/result.csv >/dev/null 2>&1; do sleep 0.05; done; kill -INT $pid; wait $pid)";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 1) << "an interrupted sweep is a run failure";
  const std::size_t done = finished_runs(dir);
  ASSERT_GE(done, 1u);
  ASSERT_LT(done, kPoints) << "the interrupt came after the whole sweep; the test proves nothing";
  // The stopped run left no result that could pass for a finished one.
  for (const auto& e : fs::recursive_directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".part") << e.path();

  // A run stopped in its impact kept a checkpoint beside its folder.
  std::size_t checkpoints = 0;
  for (const auto& e : fs::directory_iterator(dir / "runs"))
    if (e.path().extension() == ".interrupted" && fs::exists(e.path() / "checkpoint.bin")) ++checkpoints;

  const auto resumed = run_crater("run " + kSweep + " -j 2 --out " + dir.string(), cache_env());
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_TRUE(contains(resumed.output, std::to_string(done) + " finished before, " +
                                           std::to_string(kPoints - done) + " to run"))
      << resumed.output;
  // Continued from its checkpoint, bit for bit: the results are the uninterrupted sweep's.
  if (checkpoints > 0) {
    EXPECT_TRUE(contains(resumed.output, "continues from its checkpoint")) << resumed.output;
  }
  EXPECT_EQ(without_wall_time(dir / "results.csv"), without_wall_time(reference / "results.csv"));
  for (const auto& e : fs::directory_iterator(dir / "runs"))
    EXPECT_NE(e.path().extension(), ".interrupted") << "a finished sweep keeps no stopped run: " << e.path();
}

TEST(SweepCli, ShardsMergedEqualTheWhole) {
  const fs::path reference = reference_sweep("shards");
  std::vector<fs::path> shards;
  std::string folders;
  for (int i = 1; i <= 3; ++i) {
    shards.push_back(scratch("sweep_shard" + std::to_string(i)));
    folders.append(" ").append(shards.back().string());  // not " " + ...: GCC 12 -Wrestrict false alarm
    const auto r = run_crater("run " + kSweep + " --shard " + std::to_string(i) + "/3 --out " + shards.back().string(),
                          cache_env());
    ASSERT_EQ(r.code, 0) << r.output;
    // Points 0 and 3 in shard 1, 1 in shard 2, 2 in shard 3 (index % N).
    const auto rows = lines_of(read_text(shards.back() / ("results-shard-" + std::to_string(i) + "-of-3.csv")));
    EXPECT_EQ(rows.size(), 1u + (i == 1 ? 2u : 1u));
    EXPECT_EQ(finished_runs(shards.back()), i == 1 ? 2u : 1u);
  }
  const fs::path merged = scratch("sweep_merged");
  const auto m = run_crater("merge" + folders + " --out " + merged.string());
  ASSERT_EQ(m.code, 0) << m.output;
  EXPECT_EQ(without_wall_time(merged / "results.csv"), without_wall_time(reference / "results.csv"));
  EXPECT_EQ(finished_runs(merged), kPoints) << "the merged folder is a whole sweep folder";
  EXPECT_TRUE(fs::exists(merged / "depth_scaling.png"));

  // Missing shards are named, and nothing is written.
  const fs::path part = scratch("sweep_part");
  const auto missing = run_crater("merge " + shards[0].string() + " " + shards[1].string() + " --out " + part.string());
  EXPECT_NE(missing.code, 0);
  EXPECT_TRUE(contains(missing.output, "1 of 4 runs have no finished result")) << missing.output;
  EXPECT_TRUE(contains(missing.output, "diameter=8.0_density_ratio=3.0_v0=0.0")) << missing.output;
  EXPECT_FALSE(fs::exists(part / "results.csv"));

  // Folders of different sweeps are not merged.
  const fs::path other = scratch("sweep_other");
  fs::create_directories(other);
  std::string points = read_text(shards[1] / "points.csv");
  points.replace(points.rfind("3.0"), 3, "4.0");
  std::ofstream(other / "points.csv") << points;
  const auto foreign = run_crater("merge " + shards[0].string() + " " + other.string() + " --out " + part.string());
  EXPECT_NE(foreign.code, 0);
  EXPECT_TRUE(contains(foreign.output, "hold different sweeps")) << foreign.output;
}

// The Slurm example of docs/figures.md: every shard at once, in one shared folder
// (each writes the folder's points.csv; temporary files carry the writer's
// process id so they cannot collide; this test shows the workflow works, it
// does not reliably provoke such a collision).
TEST(SweepCli, ConcurrentShardsInOneFolderMergeToTheWhole) {
  const fs::path reference = reference_sweep("shared");
  const fs::path dir = scratch("sweep_shared");
  std::string both = "cd " CRATER_SOURCE_DIR " && (";
  for (int i = 1; i <= 2; ++i)
    both += cache_env() + " " CRATER_EXE " run " + kSweep + " --shard " + std::to_string(i) + "/2 --out " +
            dir.string() + " >" + dir.string() + "-" + std::to_string(i) + ".log 2>&1 & ";
  both += "wait %1 && wait %2)";
  const int status = std::system(both.c_str());
  ASSERT_EQ(WEXITSTATUS(status), 0) << "a shard failed; see " << dir.string() << "-1.log and -2.log";
  EXPECT_EQ(finished_runs(dir), kPoints);
  const auto m = run_crater("merge " + dir.string());
  ASSERT_EQ(m.code, 0) << m.output;
  EXPECT_EQ(without_wall_time(dir / "results.csv"), without_wall_time(reference / "results.csv"));
  for (const auto& e : fs::recursive_directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".part") << e.path();
}

TEST(SweepCli, BadShardAndPointAreBadInput) {
  const fs::path dir = scratch("sweep_bad");
  for (const char* args : {" --shard 3/2", " --shard two", " --point 9"}) {
    const auto r = run_crater("run " + kSweep + args + " --out " + dir.string(), cache_env());
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
  }
  const auto single = run_crater("run recipes/default.toml --point 0 --out " + dir.string());
  EXPECT_EQ(single.code, 2) << single.output;
  EXPECT_TRUE(contains(single.output, "the recipe has no [sweep]")) << single.output;
  EXPECT_FALSE(fs::exists(dir / "results.csv"));
}

// An ensemble sweep through the command: two speeds, two landing spots each.
// Every run lands where its label says, results.csv carries the member,
// ensemble.csv one row per speed with n = 2 and the runs' mean, a second
// run reuses all four, and two shards merged give the same tables.
TEST(SweepCli, EnsembleRunsEveryMemberAndTabulatesThePoints) {
  const std::string sweep = "tests/recipes/small_ensemble.toml";
  const fs::path dir = scratch("sweep_ensemble");
  const auto r = run_crater("run " + sweep + " -j 2 --out " + dir.string(), cache_env());
  ASSERT_EQ(r.code, 0) << r.output;
  const files::CsvTable results = files::read_csv_table(dir / "results.csv");
  ASSERT_EQ(results.rows.size(), 4u);
  const std::vector<std::string> labels = {"v0=0.0_x_fraction=0.25", "v0=0.0_x_fraction=0.75",
                                           "v0=3.0_x_fraction=0.25", "v0=3.0_x_fraction=0.75"};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(results.text(i, "run"), labels[i]);
    EXPECT_EQ(results.number(i, "ensemble_point"), static_cast<double>(i / 2));
    EXPECT_EQ(results.number(i, "ensemble_member"), static_cast<double>(i % 2));
    EXPECT_EQ(results.number(i, "x_fraction"), i % 2 ? 0.75 : 0.25) << "the run landed where its label says";
  }
  // Two landing spots are two different impacts.
  EXPECT_NE(results.number(2, "depth"), results.number(3, "depth"));
  const files::CsvTable e = files::read_csv_table(dir / "ensemble.csv");
  ASSERT_EQ(e.rows.size(), 2u);
  for (std::size_t p = 0; p < 2; ++p) {
    EXPECT_EQ(e.number(p, "n"), 2.0);
    const double d0 = results.number(2 * p, "depth"), d1 = results.number(2 * p + 1, "depth");
    EXPECT_NEAR(e.number(p, "depth_mean"), 0.5 * (d0 + d1), 1e-12 * std::fabs(d0 + d1));
    EXPECT_NEAR(e.number(p, "depth_se"), 0.5 * std::fabs(d0 - d1), 1e-9 * std::fabs(d0 + d1)) << "sd/√2 of two runs";
  }
  EXPECT_NE(read_text(dir / "depth_scaling.gp").find("yerrorbars"), std::string::npos);

  const auto again = run_crater("run " + sweep + " -j 2 --out " + dir.string(), cache_env());
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_TRUE(contains(again.output, "4 finished before, 0 to run")) << again.output;

  std::string folders;
  for (int i = 1; i <= 2; ++i) {
    const fs::path shard = scratch("sweep_ensemble_shard" + std::to_string(i));
    folders.append(" ").append(shard.string());
    // The shards reuse nothing of the whole run: they run their members again.
    const auto s = run_crater("run " + sweep + " --shard " + std::to_string(i) + "/2 --out " + shard.string(),
                              cache_env());
    ASSERT_EQ(s.code, 0) << s.output;
  }
  const fs::path merged = scratch("sweep_ensemble_merged");
  const auto m = run_crater("merge" + folders + " --out " + merged.string());
  ASSERT_EQ(m.code, 0) << m.output;
  EXPECT_EQ(without_wall_time(merged / "results.csv"), without_wall_time(dir / "results.csv"));
  EXPECT_TRUE(fs::exists(merged / "ensemble.csv"));
  const files::CsvTable me = files::read_csv_table(merged / "ensemble.csv");
  ASSERT_EQ(me.rows.size(), 2u);
  EXPECT_EQ(me.text(1, "depth_mean"), e.text(1, "depth_mean"));
}

// A committed sweep table redraws its chart without running anything, and
// the analysis it prints is the one the docs quote for that sweep (the
// zero-velocity drops on the paper's bed: d0 = 0.2264, 0.4344, 0.6312 D_b,
// beta = 1.08); a chart it cannot draw is refused, naming those it can.
TEST(SweepCli, RedrawDrawsTheZeroVelocityChartFromItsCommittedTable) {
  const auto dir = scratch("redraw_zero_velocity");
  const auto r = run_crater("redraw zero_velocity media/zero_velocity_results.csv --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "zero_velocity.png"));
  for (const char* d0 : {"d0 = 0.2264 [0.2220, 0.2314] D_b", "d0 = 0.4344 [0.428, 0.441] D_b",
                         "d0 = 0.6312 [0.622, 0.640] D_b", "β = 1.08 [0.98, 1.18]"})
    EXPECT_TRUE(contains(r.output, d0)) << d0 << "\n" << r.output;
  const auto bad = run_crater("redraw xi_material media/zero_velocity_results.csv --out " + dir.string());
  EXPECT_NE(bad.code, 0);
  EXPECT_TRUE(contains(bad.output, "depth_scaling or zero_velocity")) << bad.output;
}
