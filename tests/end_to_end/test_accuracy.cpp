// The accuracy-against-cost analysis (workbench/figures/accuracy.hpp): on
// sweep folders written here by hand, with tracks and summaries whose answer
// is known, the depth error, the RMS of s(t) over the reference's
// penetration, the share errors in points, the default point and the files;
// then a tiny real sweep through the `crater` command, and the shipped
// small-bed study recipe. Tolerances are stated where they are used.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "tests/support/cli_helpers.hpp"
#include "tests/support/scratch_folder.hpp"
#include "workbench/figures/accuracy.hpp"
#include "workbench/files/csv_table.hpp"
#include "workbench/files/json_reader.hpp"
#include "workbench/files/json_writer.hpp"
#include "workbench/recipe/recipe.hpp"

namespace fs = std::filesystem;
using namespace crater;
using figures::AccuracyRun;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// One run of a synthetic sweep: what points.csv, results.csv and its run
// folder say about it.
struct FakeRun {
  std::string label;
  std::vector<std::string> values;  // one per swept key
  double depth = 10.0, stopping_time = 5.0, wall = 10.0, steps = 1000.0;
  std::function<double(double)> s = [](double t) { return 2.0 * std::min(t, 5.0); };
  double sample_dt = 0.1, t_max = 6.0;
  std::optional<std::vector<std::pair<std::string, double>>> shares = std::nullopt;  // none: no final_shares
  std::optional<double> residual = std::nullopt;
  double max_overlap = 0.01;
};

// The sweep folder analyse_accuracy reads: points.csv, results.csv (only
// the columns it reads, among others it must skip), and each run's
// summary.json (written by the same JsonObject the impact runner uses) and track.csv.
// With `members` (one (ensemble_point, ensemble_member) per run), the ensemble columns too.
void write_sweep(const fs::path& dir, const std::vector<std::string>& keys, const std::vector<FakeRun>& runs,
                 const std::vector<std::pair<int, int>>& members = {}) {
  std::string points = "index,run", results = "index,run";
  for (const auto& k : keys) points += "," + k, results += "," + k;
  if (!members.empty()) points += ",ensemble_point,ensemble_member", results += ",ensemble_point,ensemble_member";
  points += "\n";
  results += ",diameter,depth,at_rest,stopping_time,steps,simulated_time,wall_seconds\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const FakeRun& r = runs[i];
    std::string row = fmt::format("{},{}", i, r.label);
    for (const auto& v : r.values) row += "," + v;
    if (!members.empty()) row += fmt::format(",{},{}", members[i].first, members[i].second);
    points += row + "\n";
    results += row + fmt::format(",10.0,{},1,{},{},{},{:.1f}\n", r.depth, r.stopping_time, r.steps, r.t_max, r.wall);
    files::JsonObject summary;
    summary.add("depth", r.depth).add("stopping_time", r.stopping_time);
    if (r.shares) {
      files::JsonObject shares;
      double sum = 0.0;
      for (const auto& [name, v] : *r.shares) shares.add(name, v), sum += v;
      shares.add("sum", sum);
      summary.add("final_shares", shares);
    }
    if (r.residual) summary.add("closure_residual_over_E0", *r.residual);
    summary.add("max_overlap", r.max_overlap).add("max_overlap_class", "projectile_grain");
    summary.add("simulated_time", r.t_max).add("steps", static_cast<unsigned long long>(r.steps));
    summary.add("particles", 2001ULL).add("wall_seconds", r.wall);
    write(dir / "runs" / r.label / "summary.json", summary.str() + "\n");
    std::string track = "t,s,s_dot,s_ddot\n";
    const int n = static_cast<int>(std::lround(r.t_max / r.sample_dt));
    for (int k = 0; k <= n; ++k) {
      const double t = k * r.sample_dt;
      track += fmt::format("{},{},0,0\n", t, r.s(t));
    }
    write(dir / "runs" / r.label / "track.csv", track);
  }
  write(dir / "points.csv", points);
  write(dir / "results.csv", results);
}

const AccuracyRun& run_named(const figures::Accuracy& a, const std::string& label) {
  for (const AccuracyRun& r : a.runs)
    if (r.run == label) return r;
  throw std::runtime_error("no run " + label);
}

class Accuracy : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::fresh_test_folder(CRATER_TEST_OUTPUT_DIR, "accuracy_"); }
  // CRATER_KEEP_TEST_OUTPUT=1 keeps the folder, to look at the chart.
  void TearDown() override { test::drop_test_folder(dir_); }
  fs::path dir_;
};

}  // namespace

TEST_F(Accuracy, DepthErrorAndTrackRmsAgainstTheFirstPoint) {
  // The reference sinks at speed 2 until it stops at t = 5 (d = 10), sampled every 0.1.
  FakeRun ref{.label = "ref", .values = {"0.00001"}};
  // Offset by a constant 0.3 all along: RMS 0.3 exactly, and d 3 % deeper.
  FakeRun offset{.label = "offset", .values = {"0.0001"}, .depth = 10.3};
  offset.s = [](double t) { return 2.0 * std::min(t, 5.0) + 0.3; };
  // The same straight line sampled at other times: linear interpolation onto
  // the reference's samples recovers it, so RMS 0 although no time matches.
  FakeRun resampled{.label = "resampled", .values = {"0.0002"}, .depth = 10.0};
  resampled.sample_dt = 0.0625;  // t = 5 is a sample (the kink), t = 0.1, 0.3, ... are not
  // Off by 1 over the second half of the penetration only, and by 100 after
  // the reference's stop, which the RMS must not see: samples t = 0 ... 5.0
  // (51), of which t = 2.6 ... 5.0 (25) are off, so RMS = sqrt(25/51).
  FakeRun late{.label = "late", .values = {"0.0003"}, .depth = 9.5};
  late.s = [](double t) { return 2.0 * std::min(t, 5.0) + (t > 5.05 ? 100.0 : t > 2.55 ? 1.0 : 0.0); };
  write_sweep(dir_, {"run.dt"}, {ref, offset, resampled, late});

  const figures::Accuracy a = figures::analyse_accuracy(dir_, nullptr);
  ASSERT_EQ(a.runs.size(), 4u);
  EXPECT_TRUE(a.runs[0].is_reference);
  EXPECT_EQ(a.runs[0].changes, "reference");
  EXPECT_EQ(a.runs[0].depth_error_percent, 0.0);
  EXPECT_EQ(a.runs[0].rms_track, 0.0);
  const AccuracyRun& o = run_named(a, "offset");
  EXPECT_NEAR(o.depth_error_percent, 3.0, 1e-9);
  EXPECT_NEAR(o.rms_track, 0.3, 1e-12);
  EXPECT_NEAR(o.rms_track_percent, 3.0, 1e-10);
  EXPECT_EQ(o.changes, "run.dt=0.0001");
  EXPECT_NEAR(run_named(a, "resampled").rms_track, 0.0, 1e-12);
  const AccuracyRun& l = run_named(a, "late");
  EXPECT_NEAR(l.depth_error_percent, -5.0, 1e-9);  // signed: shallower is negative
  EXPECT_NEAR(l.rms_track, std::sqrt(25.0 / 51.0), 1e-12);
  EXPECT_NEAR(o.speedup, 1.0, 1e-12);
}

TEST_F(Accuracy, ShareErrorsAreInPointsAndAMissingLedgerLeavesEmptyCells) {
  const std::vector<std::pair<std::string, double>> ref_shares = {{"D_gg_t", 0.70}, {"D_gg_n", 0.15}, {"dU_g", 0.10}};
  FakeRun ref{.label = "ref", .values = {"1"}, .wall = 100.0};
  ref.shares = ref_shares;
  ref.residual = 4e-4;
  FakeRun moved{.label = "moved", .values = {"2"}, .wall = 20.0};
  moved.shares = {{"D_gg_t", 0.72}, {"D_gg_n", 0.14}, {"dU_g", 0.10}};
  moved.residual = -1e-3;
  FakeRun no_ledger{.label = "no_ledger", .values = {"3"}, .wall = 10.0};  // output.energy = false: no shares, no residual
  write_sweep(dir_, {"run.x"}, {ref, moved, no_ledger});

  const figures::SweptValues base = {{"run.x", "2"}};
  const figures::Accuracy a = figures::analyse_accuracy(dir_, &base);
  ASSERT_EQ(a.share_names, (std::vector<std::string>{"D_gg_t", "D_gg_n", "dU_g"})) << "'sum' is no share";
  const AccuracyRun& m = run_named(a, "moved");
  ASSERT_EQ(m.share_error_points.size(), 3u);
  EXPECT_NEAR(m.share_error_points[0], 2.0, 1e-9);   // 72 % against 70 %: +2 points
  EXPECT_NEAR(m.share_error_points[1], -1.0, 1e-9);  // 14 % against 15 %
  EXPECT_NEAR(m.share_error_points[2], 0.0, 1e-9);
  EXPECT_NEAR(m.worst_share_error_points(), 2.0, 1e-9);
  EXPECT_NEAR(m.closure_residual_over_E0, -1e-3, 1e-15);
  const AccuracyRun& n = run_named(a, "no_ledger");
  EXPECT_FALSE(n.has_shares);
  EXPECT_TRUE(std::isnan(n.closure_residual_over_E0));

  // The files are written all the same, with empty cells where there is nothing.
  const std::string line = figures::accuracy_figure(a, dir_);
  const files::CsvTable csv = files::read_csv_table(dir_ / "accuracy.csv");
  ASSERT_EQ(csv.rows.size(), 3u);
  for (const char* col : {"D_gg_t_error_points", "D_gg_n_error_points", "dU_g_error_points",
                          "closure_residual_over_E0"})
    EXPECT_EQ(csv.text(2, col), "") << col;
  EXPECT_NEAR(csv.number(1, "D_gg_t_error_points"), 2.0, 1e-9);
  EXPECT_FALSE(csv.has_column("sum_error_points"));
  // The headline: the default (moved) is 5× faster, its shares within 2 points.
  const files::JsonValue j = files::read_json_file(dir_ / "accuracy.json");
  EXPECT_EQ(j.string_or("reference", ""), "ref");
  EXPECT_EQ(j.string_or("default", ""), "moved");
  const files::JsonValue* d = j.find("default_metrics");
  ASSERT_TRUE(d && d->is_object());
  EXPECT_NEAR(d->number_or("speedup", 0.0), 5.0, 1e-12);
  EXPECT_NEAR(d->number_or("worst_share_error_points", 0.0), 2.0, 1e-9);
  EXPECT_NEAR(d->number_or("wall_seconds", 0.0), 20.0, 1e-12);
  EXPECT_NE(line.find("Default moved"), std::string::npos) << line;
  EXPECT_NE(line.find("5.00× faster"), std::string::npos) << line;
}

TEST_F(Accuracy, DefaultIsThePointAtTheRecipesOwnValues) {
  const std::vector<std::string> keys = {"run.dt", "run.skin"};
  write_sweep(dir_, keys,
              {FakeRun{.label = "dt=2.5e-05", .values = {"2.5e-05", "0.25"}},
               FakeRun{.label = "dt=0.0001", .values = {"0.0001", "0.25"}},
               FakeRun{.label = "dt=0.0001_skin=0.1", .values = {"0.0001", "0.1"}}});
  const figures::SweptValues own = {{"run.dt", "0.0001"}, {"run.skin", "0.25"}};
  const figures::Accuracy a = figures::analyse_accuracy(dir_, &own);
  ASSERT_TRUE(a.default_run.has_value());
  EXPECT_EQ(a.runs[*a.default_run].run, "dt=0.0001");
  EXPECT_EQ(a.runs[2].changes, "run.dt=0.0001; run.skin=0.1") << "every key that differs from the reference";
  figures::accuracy_figure(a, dir_);
  const files::CsvTable csv = files::read_csv_table(dir_ / "accuracy.csv");
  for (std::size_t i = 0; i < csv.rows.size(); ++i) EXPECT_EQ(csv.number(i, "default"), i == 1 ? 1.0 : 0.0) << i;
  const std::string md = slurp(dir_ / "accuracy.md");
  EXPECT_NE(md.find("| **`dt=0.0001`** | **run.dt=0.0001** |"), std::string::npos) << md;
  EXPECT_NE(md.find("reference `dt=2.5e-05`"), std::string::npos) << md;

  // The recipe's values match no point, half of them are unknown, or the
  // recipe could not be read: nothing is marked, and the note says why.
  const figures::SweptValues other = {{"run.dt", "0.0002"}, {"run.skin", "0.25"}};
  const figures::Accuracy none = figures::analyse_accuracy(dir_, &other);
  EXPECT_FALSE(none.default_run.has_value());
  EXPECT_NE(none.default_note.find("run.dt=0.0002"), std::string::npos) << none.default_note;
  const figures::SweptValues partial = {{"run.dt", "0.0001"}};
  EXPECT_FALSE(figures::analyse_accuracy(dir_, &partial).default_run.has_value());
  const figures::Accuracy unknown = figures::analyse_accuracy(dir_, nullptr, "the sweep's recipe x.toml does not load here");
  EXPECT_FALSE(unknown.default_run.has_value());
  EXPECT_EQ(unknown.default_note, "the sweep's recipe x.toml does not load here");
  for (const AccuracyRun& r : unknown.runs) EXPECT_FALSE(r.is_default);
}

TEST_F(Accuracy, ChartNamesEveryVariantOnceInItsLegend) {
  FakeRun ref{.label = "ref", .values = {"1"}, .wall = 40.0};
  FakeRun same{.label = "same_depth", .values = {"2"}, .wall = 30.0};  // bitwise the reference's depth
  FakeRun coarse{.label = "coarse", .values = {"3"}, .depth = 10.2, .wall = 5.0};
  FakeRun fine{.label = "own", .values = {"4"}, .depth = 9.99, .wall = 12.0};
  write_sweep(dir_, {"run.x"}, {ref, same, coarse, fine});
  const figures::SweptValues own = {{"run.x", "4"}};
  figures::accuracy_figure(dir_, &own);
  for (const char* f : {"accuracy.png", "accuracy.svg", "accuracy.gp", "accuracy.dat", "accuracy.csv", "accuracy.md",
                        "accuracy.json"})
    EXPECT_TRUE(fs::exists(dir_ / f)) << f;
  // Each variant is one marker at (wall time, signed depth error in %),
  // named in the legend (not beside the point, where names of variants that
  // cost alike overlap) by what it changes, the key's section dropped; the
  // default as "default"; the reference not as a point but as its wall-time line.
  const std::string gp = slurp(dir_ / "accuracy.gp");
  EXPECT_NE(gp.find("title \"x=2: +0.00 %\""), std::string::npos) << gp;
  EXPECT_NE(gp.find("title \"x=3: +2.00 %\""), std::string::npos) << gp;
  EXPECT_NE(gp.find("title \"default (x=4): -0.10 %\""), std::string::npos) << gp;
  EXPECT_NE(gp.find("title \"reference (x=1): 40 s per run\""), std::string::npos) << gp;
  EXPECT_EQ(gp.find("with labels"), std::string::npos) << "no texts inside the plot";
  EXPECT_NE(gp.find("set key outside"), std::string::npos) << "the legend beside the plot";
  const std::string dat = slurp(dir_ / "accuracy.dat");
  EXPECT_NE(dat.find("\n5 2\n"), std::string::npos) << dat;
  EXPECT_NE(dat.find("\n12 -0.1\n"), std::string::npos) << dat;
  // Single runs have no spread: no bars, no floor, and the table says so.
  EXPECT_EQ(gp.find("yerrorbars"), std::string::npos);
  EXPECT_NE(slurp(dir_ / "accuracy.md").find("The reference is a single run"), std::string::npos);
  EXPECT_EQ(files::read_csv_table(dir_ / "accuracy.csv").text(1, "within_floor"), "");
}

// An ensemble reference (three landing spots) and two variants of three runs
// each, every one of the reference's depths shifted by a constant: 10.0 ± 0.2
// → mean 10, sd 0.2, se 0.2/√3 = 0.11547; a variant's combined standard
// error is √2 × 0.11547 = 0.16330, so the floor's threshold is 0.32660.
// "close" (+0.1) is within it, "far" (+0.5) is not.
TEST_F(Accuracy, WithinTheFloorOnlyWhenTheDifferenceIsUnderTwoCombinedStandardErrors) {
  const std::vector<double> spread = {0.0, 0.2, -0.2};
  std::vector<FakeRun> runs;
  std::vector<std::pair<int, int>> members;
  const std::vector<std::tuple<std::string, std::string, double, double>> points = {
      {"ref", "1", 0.0, 40.0}, {"close", "2", 0.1, 10.0}, {"far", "3", 0.5, 5.0}};
  for (std::size_t p = 0; p < points.size(); ++p) {
    const auto& [name, value, shift, wall] = points[p];
    for (int k = 0; k < 3; ++k) {
      FakeRun r{.label = fmt::format("{}_x_fraction={:.4g}", name, (k + 0.5) / 3), .values = {value}};
      r.depth = 10.0 + shift + spread[static_cast<std::size_t>(k)];
      r.wall = wall;
      runs.push_back(r);
      members.emplace_back(static_cast<int>(p), k);
    }
  }
  write_sweep(dir_, {"run.x"}, runs, members);
  const figures::Accuracy a = figures::analyse_accuracy(dir_, nullptr);
  ASSERT_EQ(a.runs.size(), 3u) << "one row per ensemble point, not per run";
  EXPECT_EQ(a.runs[0].run, "ref") << "named without the landing spot";
  EXPECT_EQ(a.runs[0].members.size(), 3u);
  EXPECT_NEAR(a.floor(), 0.2, 1e-12);
  EXPECT_NEAR(a.runs[0].depth_se, 0.2 / std::sqrt(3.0), 1e-12);
  const AccuracyRun& close = run_named(a, "close");
  const AccuracyRun& far = run_named(a, "far");
  EXPECT_NEAR(close.depth, 10.1, 1e-12);
  EXPECT_NEAR(close.depth_difference, 0.1, 1e-12);
  EXPECT_NEAR(close.difference_se, 0.16330, 1e-5);
  EXPECT_TRUE(close.within_floor) << "|0.1| < 2 × 0.1633";
  EXPECT_NEAR(far.depth_difference, 0.5, 1e-12);
  EXPECT_FALSE(far.within_floor) << "|0.5| > 2 × 0.1633";

  figures::accuracy_figure(a, dir_);
  const files::CsvTable csv = files::read_csv_table(dir_ / "accuracy.csv");
  ASSERT_EQ(csv.rows.size(), 3u);
  EXPECT_EQ(csv.text(1, "within_floor"), "1");
  EXPECT_EQ(csv.text(2, "within_floor"), "0");
  EXPECT_EQ(csv.number(1, "n"), 3.0);
  const std::string md = slurp(dir_ / "accuracy.md");
  EXPECT_NE(md.find("sd = 0.2 d_g"), std::string::npos) << md;
  EXPECT_NE(md.find("| +0.100 ± 0.163 | yes |"), std::string::npos) << md;
  EXPECT_NE(md.find("| +0.500 ± 0.163 | no |"), std::string::npos) << md;
  const files::JsonValue j = files::read_json_file(dir_ / "accuracy.json");
  EXPECT_NEAR(j.number_or("floor_depth_sd", 0.0), 0.2, 1e-12);
  // The chart: bars of ± 2 combined standard errors (in % of the reference's
  // 10: ± 3.266 %), the floor at ± 2 %, "close" hollow (the key says what
  // hollow means) and "far" filled and said to be outside.
  const std::string gp = slurp(dir_ / "accuracy.gp");
  EXPECT_NE(gp.find("with yerrorbars"), std::string::npos) << gp;
  EXPECT_NE(gp.find("x=2: +1.00 ± 3.27 %\""), std::string::npos) << gp;
  EXPECT_NE(gp.find("x=3: +5.00 ± 3.27 %, outside the floor\""), std::string::npos) << gp;
  EXPECT_NE(gp.find("hollow: within the floor"), std::string::npos) << gp;
  EXPECT_NE(gp.find("± sd = ± 2.00 %"), std::string::npos) << gp;
}

TEST_F(Accuracy, AReferenceWithoutItsResultIsRefusedByName) {
  write_sweep(dir_, {"run.x"}, {FakeRun{.label = "ref", .values = {"1"}}, FakeRun{.label = "b", .values = {"2"}}});
  // results.csv without the reference's row.
  const std::string results = slurp(dir_ / "results.csv");
  const auto first = results.find('\n'), second = results.find('\n', first + 1);
  write(dir_ / "results.csv", results.substr(0, first + 1) + results.substr(second + 1));
  try {
    figures::analyse_accuracy(dir_, nullptr);
    FAIL() << "accepted a sweep whose reference did not finish";
  } catch (const files::CsvError& e) {
    EXPECT_NE(std::string(e.what()).find("the reference run ref (the sweep's first point) has no result"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(Accuracy, JsonReaderReadsWhatTheWriterWrites) {
  files::JsonObject inner;
  inner.add("a", 0.1).add("b", -2.5e-7);
  files::JsonObject o;
  o.add("name", "x \"quoted\"\nline").add("n", 3ULL).add("flag", true).add("inner", inner);
  o.add("list", std::vector<double>{1.0, 2.0}).add("nan", std::nan("")).add_json("none", "");
  const files::JsonValue v = files::parse_json(o.str());
  EXPECT_EQ(v.string_or("name", ""), "x \"quoted\"\nline");
  EXPECT_EQ(v.number_or("n", 0.0), 3.0);
  ASSERT_NE(v.find("inner"), nullptr);
  EXPECT_EQ(v.find("inner")->number_or("b", 0.0), -2.5e-7) << "shortest round-trip digits read back exactly";
  EXPECT_EQ(v.find("list")->items.size(), 2u);
  EXPECT_TRUE(std::isnan(v.number_or("nan", std::nan("")))) << "null is no number";
  EXPECT_EQ(v.find("missing"), nullptr);
  try {
    files::parse_json("{\n  \"a\": 1,\n  \"b\": oops\n}", "s.json");
    FAIL() << "accepted bad JSON";
  } catch (const files::JsonError& e) {
    EXPECT_NE(std::string(e.what()).find("s.json:3:"), std::string::npos) << e.what();
  }
}

// The shipped small-bed study: it loads, its first point is the reference
// at the finest step, and the recipe's own values are one of its points.
TEST_F(Accuracy, SmallStudyRecipeLoads) {
  const recipe::Recipe r = recipe::load_recipe(CRATER_SOURCE_DIR "/recipes/accuracy_vs_cost_small.toml");
  EXPECT_EQ(r.sweep.chart, "accuracy");
  ASSERT_EQ(r.sweep.points.size(), 21u) << "seven points, three landing spots each";
  for (const recipe::SweepPoint& p : r.sweep.points)
    for (const auto& [key, value] : p.values)
      if (key == "run.dt_fraction") {
        EXPECT_GE(std::get<double>(value), std::get<double>(r.sweep.points[0].values[0].second))
            << p.label << ": the reference is the finest";
      }
  EXPECT_EQ(r.sweep.points[0].values[0].first, "run.dt_fraction");
  const auto check = test::run_crater("check recipes/accuracy_vs_cost_small.toml");
  EXPECT_EQ(check.code, 0) << check.output;
}

// A real sweep through `crater run`: the reference at dt = 1e-4, the
// recipe's own dt = 2.5e-4, and two neighbour skins at the reference's dt on
// the 1,000-grain quick bed, 1 time unit each. A skin changes only when the
// lists are rebuilt, and through the spatial sort the order of summation:
// the runs agree to roundoff until chaos amplifies it (on this bed the skin
// 0.1 run first differs by 7e-15 d_g at t = 0.83 and by 1e-6 at t = 1.24),
// so 1 time unit keeps them within 1e-6.
TEST_F(Accuracy, TinySweepEndToEnd) {
  const std::string cache = "CRATER_CACHE=" + (fs::temp_directory_path() / "crater_accuracy_test_cache").string();
  const auto r = test::run_crater("run tests/recipes/small_accuracy.toml -j 2 --out " + dir_.string(), cache);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("chart: Accuracy"), std::string::npos) << r.output;
  const files::CsvTable csv = files::read_csv_table(dir_ / "accuracy.csv");
  ASSERT_EQ(csv.rows.size(), 4u) << "a row per point";
  EXPECT_EQ(csv.text(0, "run"), "dt=0.0001");
  EXPECT_EQ(csv.text(0, "changes"), "reference");
  const double d_ref = csv.number(0, "depth");
  EXPECT_GT(d_ref, 0.0);
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    const std::string run = csv.text(i, "run");
    EXPECT_EQ(csv.number(i, "default"), run == "dt=0.00025" ? 1.0 : 0.0) << run;
    EXPECT_GT(csv.number(i, "particle_steps_per_second"), 0.0) << run;
    EXPECT_GT(csv.number(i, "max_overlap"), 0.0) << run;
    EXPECT_LT(csv.number(i, "max_overlap"), 0.05) << run;
    if (run.find("skin") != std::string::npos) {
      EXPECT_NEAR(csv.number(i, "depth"), d_ref, 1e-6 * d_ref) << run << ": a skin changes only the summation order";
    }
  }
  // The summaries carry what the table read.
  const files::JsonValue s = files::read_json_file(dir_ / "runs" / "dt=0.0001" / "summary.json");
  EXPECT_GT(s.number_or("steps_per_second", 0.0), 0.0);
  EXPECT_NE(s.string_or("max_overlap_class", ""), "");
  for (const char* f : {"accuracy.png", "accuracy.md", "accuracy.json"}) EXPECT_TRUE(fs::exists(dir_ / f)) << f;
}
