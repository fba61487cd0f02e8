// Sweeps and models in the workbench, driven headless by scripts: a sweep
// played there is `crater run`'s sweep (the same results.csv, also when it
// is stopped by Reset and played again), and a model recipe's curves follow
// its edited keys as Eq. (10) says.
#include <gtest/gtest.h>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "tests/end_to_end/workbench_scripts.hpp"
#include "tests/support/cli_helpers.hpp"
#include "workbench/files/csv_table.hpp"

namespace fs = std::filesystem;
using crater::test::contains;
using crater::test::run_shell;
using crater::test::scratch;
using crater::test::workbench::kTinyBed;
using crater::test::workbench::slurp;

namespace {

// `crater ARGS` run from `dir` (the workbench puts a sweep in out/NAME of
// its working folder, as `crater run` does), the bed cache in dir/cache.
crater::test::CommandResult crater_in(const fs::path& dir, const std::string& args) {
  return run_shell("cd " + dir.string() + " && CRATER_CACHE=" + (dir / "cache").string() + " " CRATER_EXE " " +
                   args + " 2>&1");
}

// Three impacts (one ball, v0 = 0, 2, 4) on a 300-grain bed, each cut at
// 6 time units: a second or two each.
fs::path tiny_sweep_recipe(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path p = dir / "tiny_sweep.toml";
  std::ofstream(p) << "kind = \"impact\"\nname = \"wb_tiny_sweep\"\n[impact]\nbed_recipe = \""
                   << (fs::path(CRATER_SOURCE_DIR) / "recipes" / "small_bed.toml").string()
                   << "\"\nbed_set = \"" << kTinyBed << "\"\ndiameter = 6.0\ndensity_ratio = 2.0\n"
                      "[run]\nmax_time = 6.0\n[sweep]\nchart = \"depth_scaling\"\nimpact.v0 = [0.0, 2.0, 4.0]\n";
  return p;
}

fs::path write_script(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

// The wall-clock column of results.csv (result_row.cpp): the one column two
// runs of the same recipe may differ in.
constexpr const char* kWallColumn = "wall_seconds";

// Every cell of two results tables, compared by column name, except the wall time.
void expect_same_results(const fs::path& a, const fs::path& b) {
  const crater::files::CsvTable ta = crater::files::read_csv_table(a), tb = crater::files::read_csv_table(b);
  ASSERT_EQ(ta.header, tb.header);
  ASSERT_EQ(ta.rows.size(), tb.rows.size()) << a << " and " << b;
  ASSERT_TRUE(ta.has_column(kWallColumn));
  const std::size_t wall = static_cast<std::size_t>(ta.column(kWallColumn));
  for (std::size_t r = 0; r < ta.rows.size(); ++r)
    for (std::size_t c = 0; c < ta.header.size(); ++c) {
      if (c == wall) continue;
      EXPECT_EQ(ta.rows[r][c], tb.rows[r][c]) << "row " << r << ", column " << ta.header[c];
    }
}

// The model's depth d/D_b at its fastest release, per (shape, density ratio),
// from a poncelet_curves.csv.
std::map<std::string, double> fastest_depths(const fs::path& csv) {
  const crater::files::CsvTable t = crater::files::read_csv_table(csv);
  std::map<std::string, double> v0_max, depth;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const std::string curve = t.text(i, "shape") + " " + t.text(i, "rho_g_over_rho_b");
    if (!v0_max.count(curve) || t.number(i, "v0") > v0_max[curve])
      v0_max[curve] = t.number(i, "v0"), depth[curve] = t.number(i, "d");
  }
  return depth;
}

}  // namespace

// The workbench runs a sweep through runs::run_sweep, as `crater run` does:
// the results table is the command line's, cell for cell but the wall time.
// Reset mid-sweep stops its runs cleanly (a stopped run keeps its checkpoint)
// and the next Play resumes, so nothing of the stopped run shows.
TEST(WorkbenchSweep, ASweepPlayedInTheWorkbenchGivesCraterRunsResults) {
  const fs::path dir = scratch("wb_sweep");
  const fs::path recipe = tiny_sweep_recipe(dir);
  const fs::path shot = dir / "sweep.png";
  const fs::path script = write_script(dir, "sweep.txt",
                                       "open " + recipe.string() + "\npanel sweep\n"
                                       "sweep-wait 1\nreset\n"   // stops the second run, just started
                                       "play\nsweep-wait 2\nfinish\n"
                                       "screenshot " + shot.string() + "\n");
  const auto wb = crater_in(dir, "workbench --headless --script " + script.string());
  ASSERT_EQ(wb.code, 0) << wb.output;
  EXPECT_TRUE(contains(wb.output, "workbench: sweep finished, 3 of 3 points done -> out/wb_tiny_sweep")) << wb.output;
  EXPECT_TRUE(contains(wb.output, "sweep: v0=2.0 stopped")) << "Reset stops the second run:\n" << wb.output;
  EXPECT_TRUE(contains(wb.output, "(1 reused")) << "the second Play takes the first run as it is:\n" << wb.output;
  const auto cli = crater_in(dir, "run " + recipe.string() + " --out " + (dir / "cli").string());
  ASSERT_EQ(cli.code, 0) << cli.output;
  EXPECT_EQ(slurp(dir / "out" / "wb_tiny_sweep" / "points.csv"), slurp(dir / "cli" / "points.csv"));
  expect_same_results(dir / "out" / "wb_tiny_sweep" / "results.csv", dir / "cli" / "results.csv");
  EXPECT_TRUE(fs::exists(dir / "out" / "wb_tiny_sweep" / "depth_scaling.png"));  // the sweep drew its chart
  EXPECT_TRUE(fs::exists(shot));
}

// Fig. 3's curves follow model.A as it is edited: a larger static resistance
// A in Eq. (10), x'' = 1 - (rho_g/rho_b)(A f(x) + B x'^2), stops the same
// release sooner, so every curve's depth at its fastest release falls. And
// what the workbench draws before the edit is what `crater run` writes.
TEST(WorkbenchSweep, AModelsCurvesAreRedrawnWhenItsKeysAreEdited) {
  const fs::path dir = scratch("wb_model");
  fs::create_directories(dir);
  const fs::path before = dir / "before.csv", after = dir / "after.csv", shot = dir / "model.png";
  const std::string fig3 = (fs::path(CRATER_SOURCE_DIR) / "recipes" / "fig3_poncelet.toml").string();
  const fs::path script = write_script(dir, "model.txt",
                                       "open " + fig3 + "\ndump-model " + before.string() +
                                           "\nset model.A 200\ndump-model " + after.string() +
                                           "\nscreenshot " + shot.string() + "\n");
  const auto wb = crater_in(dir, "workbench --headless --script " + script.string());
  ASSERT_EQ(wb.code, 0) << wb.output;
  const auto cli = crater_in(dir, "run " + fig3 + " --out " + (dir / "cli").string());
  ASSERT_EQ(cli.code, 0) << cli.output;
  EXPECT_EQ(slurp(before), slurp(dir / "cli" / "poncelet_curves.csv"));
  const auto d100 = fastest_depths(before), d200 = fastest_depths(after);
  ASSERT_EQ(d100.size(), 6u);  // 3D and 2D, three density ratios each
  ASSERT_EQ(d200.size(), d100.size());
  for (const auto& [curve, d] : d100) {
    ASSERT_TRUE(d200.count(curve)) << curve;
    EXPECT_LT(d200.at(curve), d) << curve << ": A = 200 must stop the ball higher than A = 100";
  }
}
