// The end-of-sweep analysis: CSV reading by column name, the Fig. 4 fits
// (ξ, the v0 = 0 line, Eq. (10)'s A and B), the penetration-dynamics
// measurements and the ensembles (means, standard errors, bootstrap
// intervals), each on synthetic data whose answer is known, plus the files
// the figures leave behind. Tolerances are stated where they are used.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "render/chart.hpp"
#include "render/png_io.hpp"
#include "sim/model/poncelet.hpp"
#include "tests/support/scratch_folder.hpp"
#include "workbench/runs/result_row.hpp"
#include "workbench/figures/depth_scaling.hpp"
#include "workbench/figures/ensemble.hpp"
#include "workbench/figures/line_fit.hpp"
#include "workbench/figures/penetration.hpp"
#include "workbench/figures/xi_material.hpp"
#include "workbench/figures/zero_velocity.hpp"
#include "workbench/files/csv_table.hpp"

namespace fs = std::filesystem;
using namespace crater::figures;
using namespace crater::files;

namespace {

class SweepCharts : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = crater::test::fresh_test_folder(fs::temp_directory_path(), "crater_sweep_charts_"); }
  // CRATER_KEEP_TEST_OUTPUT=1 keeps the folder, to look at the charts.
  void TearDown() override { crater::test::drop_test_folder(dir_); }
  fs::path dir_;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The number after `key` in a text (a JSON field or a legend entry).
double number_after(const std::string& text, const std::string& key) {
  const auto at = text.find(key);
  if (at == std::string::npos) return std::nan("");
  return std::stod(text.substr(at + key.size()));
}

// The entry for one density ratio of a JSON array of per-density objects
// under `array_key` (each opens with "density_ratio"): from its
// density_ratio to the next one. Empty when absent.
std::string density_entry(const std::string& json, const std::string& array_key, const std::string& rho) {
  const auto array = json.find("\"" + array_key + "\"");
  if (array == std::string::npos) return "";
  const auto at = json.find("\"density_ratio\": " + rho + ",", array);
  if (at == std::string::npos) return "";
  const auto next = json.find("\"density_ratio\"", at + 1);
  return json.substr(at, next == std::string::npos ? std::string::npos : next - at);
}

struct Row {
  double diameter, density_ratio, v0, depth;
  int at_rest = 1;
};

// results.csv with the columns the analysis reads in an unusual order, among
// others it must ignore (H is written consistent with d and v0).
CsvTable write_results(const fs::path& file, const std::vector<Row>& rows) {
  std::ofstream out(file);
  out.precision(17);
  out << "index,run,seed,v0,depth,mu,H,density_ratio,at_rest,diameter,wall_seconds\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    out << i << ",run_" << i << ",7," << r.v0 << "," << r.depth << ",0.5," << r.depth + 0.5 * r.v0 * r.v0 << ","
        << r.density_ratio << "," << r.at_rest << "," << r.diameter << ",1.5\n";
  }
  out.close();
  return read_csv_table(file);
}

const std::vector<std::pair<double, double>> kBalls{{10, 3}, {20, 3}, {30, 1}, {30, 2}, {50, 1}, {50, 2}};
const std::vector<double> kSpeeds{0, 1, 2, 4, 8, 16};

// d = 0.7 X^0.4 with X = ρ^{3/2} D² (d + v0²/2), solved for d by fixed-point
// iteration (a contraction: the exponent is below one), then scattered by a
// deterministic ±3 % so the fit has residuals.
std::vector<Row> power_law_rows() {
  std::vector<Row> rows;
  int k = 0;
  for (const auto& [D, rho] : kBalls)
    for (double v0 : kSpeeds) {
      const double c = std::pow(rho, 1.5) * D * D;
      double d = 1.0;
      for (int it = 0; it < 200; ++it) d = 0.7 * std::pow(c * (d + 0.5 * v0 * v0), 0.4);
      rows.push_back({D, rho, v0, d * (1.0 + 0.03 * std::sin(1.7 * ++k))});
    }
  return rows;
}

// The two-sided 97.5 % quantile of Student's t with `dof` degrees of
// freedom, from the Cornish-Fisher expansion about the normal's 1.959964
// (good to 1e-4 for dof >= 10).
double t975(double dof) {
  const double z = 1.959963985;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * dof) + (5 * z5 + 16 * z3 + 3 * z) / (96 * dof * dof) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * dof * dof * dof);
}

// y = 1 + 0.5 x + N(0, σ) at `points` abscissae 0, 1, ..., each sampled
// `runs` times (fixed seed), as the bootstrap sees them.
RunGroups noisy_line(int points, int runs, double sigma, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  RunGroups g(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i)
    for (int k = 0; k < runs; ++k) g[static_cast<std::size_t>(i)].push_back({double(i), 1.0 + 0.5 * i + noise(rng)});
  return g;
}

// The textbook 95 % half-width of the least-squares slope over every run.
double analytic_half_width(const RunGroups& g) {
  std::vector<double> x, y;
  for (const auto& p : g)
    for (const RunXY& r : p) x.push_back(r.x), y.push_back(r.y);
  const LineFit f = fit_line(x, y);
  return t975(static_cast<double>(x.size()) - 2.0) * f.slope_stderr;
}

}  // namespace

TEST_F(SweepCharts, CsvTableFindsColumnsByNameAndNamesBadFields) {
  std::ofstream(dir_ / "t.csv") << "a,b,c\n1,2.5,x\n\n3,nan,\r\n";
  const CsvTable t = read_csv_table(dir_ / "t.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.column("c"), 2);
  EXPECT_DOUBLE_EQ(t.number(0, "b"), 2.5);
  EXPECT_TRUE(std::isnan(t.number(1, "b")));
  EXPECT_EQ(t.text(1, "c"), "");  // a trailing empty field is a field
  try {
    t.number(0, "c");
    FAIL() << "expected CsvError";
  } catch (const CsvError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("t.csv line 2, column c"), std::string::npos) << m;
  }
  EXPECT_THROW(t.number(1, "c"), CsvError) << "empty is not a number";

  std::ofstream(dir_ / "ragged.csv") << "a,b\n1,2\n3\n";
  try {
    read_csv_table(dir_ / "ragged.csv");
    FAIL() << "expected CsvError";
  } catch (const CsvError& e) {
    EXPECT_NE(std::string(e.what()).find("ragged.csv line 3: 1 fields, the header has 2"), std::string::npos)
        << e.what();
  }
  try {
    read_csv_table(dir_ / "absent.csv");
    FAIL() << "expected CsvError";
  } catch (const CsvError& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "absent.csv").string()), std::string::npos) << e.what();
  }
}

// The schema line (and any comment before the header) is skipped, and the
// lines a message names are still the file's own; a '#' in a row is data.
TEST_F(SweepCharts, CsvTableSkipsCommentsBeforeTheHeader) {
  std::ofstream(dir_ / "v.csv") << "# crater output schema 1 (docs/output_schema.md)\n# another\na,b\n1,x\n#2,3\n";
  const CsvTable t = read_csv_table(dir_ / "v.csv");
  EXPECT_EQ(t.header, (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.text(1, "a"), "#2");
  try {
    t.number(0, "b");
    FAIL() << "expected CsvError";
  } catch (const CsvError& e) {
    EXPECT_NE(std::string(e.what()).find("v.csv line 4, column b"), std::string::npos) << e.what();
  }
  EXPECT_EQ(crater::files::csv_lines("# crater output schema 1\r\n\na,b\r\n1,2\n"),
            (std::vector<std::string>{"a,b", "1,2"}));
}

// (a) and (d): ξ of a synthetic power law, the flagged runs, and the files.
TEST_F(SweepCharts, PowerLawExponentAndFigureFiles) {
  std::vector<Row> rows = power_law_rows();
  rows.push_back({30, 1, 12, 500.0, 0});  // still moving at max_time: far off the law, must not count
  rows.push_back({30, 1, 3, 0.0, 1});     // d = 0: no logarithm
  const CsvTable t = write_results(dir_ / "results.csv", rows);

  const DepthScaling a = analyse_depth_scaling(t);
  EXPECT_EQ(a.runs.size(), rows.size());
  EXPECT_EQ(a.series.size(), kBalls.size());
  EXPECT_EQ(a.n_fitted, rows.size() - 2);
  EXPECT_EQ(a.n_not_at_rest, 1u);
  EXPECT_EQ(a.n_nonpositive_depth, 1u);
  // ±3 % scatter in d moves ξ by far less than 0.01 over three decades of X.
  EXPECT_NEAR(a.xi, 0.4, 0.01);
  EXPECT_NEAR(a.prefactor, 0.7, 0.05 * 0.7);
  EXPECT_GT(a.xi_stderr, 0.0);
  EXPECT_LT(a.xi_stderr, 0.01);
  EXPECT_EQ(a.jackknife_blocks, "series");
  EXPECT_GT(a.xi_jackknife_stderr, 0.0);
  EXPECT_LT(a.xi_jackknife_stderr, 0.01);
  EXPECT_GE(a.xi_error(), a.xi_stderr);
  EXPECT_GT(a.log_fit.r2, 0.99);

  const std::string summary = depth_scaling_figure(a, dir_);
  EXPECT_NEAR(number_after(summary, "ξ = "), a.xi, 1e-3) << summary;
  for (const char* ext : {".png", ".svg", ".gp", ".dat"})
    EXPECT_TRUE(fs::exists(dir_ / (std::string("depth_scaling") + ext))) << ext;
  const auto png = crater::render::read_png((dir_ / "depth_scaling.png").string());
  EXPECT_EQ(png.width, 1500);
  EXPECT_EQ(png.height, 900);
  const std::string svg = slurp(dir_ / "depth_scaling.svg");
  EXPECT_NEAR(number_after(svg, "fit to the runs: ξ = "), a.xi, 1e-3) << "the legend prints ξ";
  EXPECT_NE(svg.find("hollow: not at rest"), std::string::npos);
  EXPECT_NE(svg.find("slope 2/5"), std::string::npos);
  EXPECT_NE(svg.find("slope 1/3"), std::string::npos);
  EXPECT_NE(slurp(dir_ / "depth_scaling.gp").find("set multiplot"), std::string::npos) << "the v0 = 0 inset";

  const std::string json = slurp(dir_ / "depth_scaling_fit.json");
  EXPECT_NEAR(number_after(json, "\"xi\": "), a.xi, 1e-12);
  EXPECT_EQ(number_after(json, "\"n_runs\": "), static_cast<double>(rows.size()));
  EXPECT_EQ(number_after(json, "\"n_not_at_rest\": "), 1.0);
  EXPECT_EQ(number_after(json, "\"n_nonpositive_depth\": "), 1.0);
  for (const char* key : {"\"xi_stderr\"", "\"zero_velocity_fit\"", "\"zero_velocity_by_density\"", "\"poncelet_2d\"",
                          "\"poncelet_3d\"", "\"series\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;

  // The inset's lines through the origin, one per density (each at two D_b
  // here), against least squares through the origin worked out here from the
  // v0 = 0 rows themselves.
  ASSERT_EQ(a.zero_velocity_by_density.size(), 3u);
  const std::string gp = slurp(dir_ / "depth_scaling.gp");
  for (double rho : {1.0, 2.0, 3.0}) {
    double dd = 0, DD = 0;
    std::vector<std::pair<double, double>> runs;
    for (const Row& r : rows)
      if (r.v0 == 0 && r.density_ratio == rho && r.at_rest && r.depth > 0)
        dd += r.diameter * r.depth, DD += r.diameter * r.diameter, runs.emplace_back(r.diameter, r.depth);
    const double c = dd / DD;
    double worst = 0;
    for (const auto& [D, d] : runs) worst = std::max(worst, std::fabs(d - c * D) / d);
    const std::string rho_text = std::to_string(static_cast<int>(rho));
    const std::string entry = density_entry(json, "zero_velocity_by_density", rho_text);
    ASSERT_FALSE(entry.empty()) << rho;
    EXPECT_NEAR(number_after(entry, "\"slope_through_origin\": "), c, 1e-12 * c) << rho;
    EXPECT_NEAR(number_after(entry, "\"max_relative_deviation\": "), worst, 1e-12) << rho;
    EXPECT_EQ(number_after(entry, "\"n\": "), 2.0) << rho;
    EXPECT_EQ(number_after(entry, "\"n_diameters\": "), 2.0) << rho;
    EXPECT_NE(entry.find("\"free_fit\": null"), std::string::npos) << "two D_b: no free line. " << entry;
    // The legend names each density's slope and the balls it is fitted to
    // (the .gp holds the labels as written).
    std::set<double> diameters;
    for (const auto& [D, d] : runs) diameters.insert(D);
    std::string balls;
    for (double D : diameters) balls += fmt::format("{}{:g}", balls.empty() ? "" : ", ", D);
    EXPECT_NE(gp.find(fmt::format("ρ_b/ρ_g = {} (D_b {}): {:.3g} D_b", rho_text, balls, c)), std::string::npos)
        << rho;
    EXPECT_NE(summary.find(fmt::format("ρ_b/ρ_g = {}: d0 = {:.3g} D_b", rho_text, c)), std::string::npos) << summary;
  }
}

// (b): the inset's line through d0 = 0.5 D_b.
TEST_F(SweepCharts, ZeroVelocityDepthIsLinearInDiameter) {
  std::vector<Row> rows;
  for (const auto& [D, rho] : kBalls) {
    rows.push_back({D, rho, 0.0, 0.5 * D});
    rows.push_back({D, rho, 5.0, 0.9 * D});  // v0 > 0: not in the inset
  }
  const CsvTable t = write_results(dir_ / "results.csv", rows);
  const DepthScaling a = analyse_depth_scaling(t);
  EXPECT_EQ(a.zero_velocity.n, kBalls.size());
  EXPECT_NEAR(a.zero_velocity.slope, 0.5, 1e-6);
  EXPECT_NEAR(a.zero_velocity.intercept, 0.0, 1e-6);
  EXPECT_NEAR(a.zero_velocity.r2, 1.0, 1e-9);

  // Straight from results.csv, as the sweep calls it.
  const std::string summary = depth_scaling_figure(t, dir_);
  EXPECT_NE(summary.find("d0 = 0.5 D_b"), std::string::npos) << summary;
  const std::string json = slurp(dir_ / "depth_scaling_fit.json");
  const auto zero = json.find("\"zero_velocity_fit\"");
  ASSERT_NE(zero, std::string::npos);
  EXPECT_NEAR(number_after(json.substr(zero), "\"slope\": "), 0.5, 1e-6);
  EXPECT_NEAR(number_after(json.substr(zero), "\"r2\": "), 1.0, 1e-9);
  EXPECT_EQ(number_after(json.substr(zero), "\"n\": "), static_cast<double>(kBalls.size()));
  // Per density the same line, exactly.
  ASSERT_EQ(a.zero_velocity_by_density.size(), 3u);
  for (const ZeroVelocityLine& z : a.zero_velocity_by_density) {
    EXPECT_NEAR(z.slope_through_origin, 0.5, 1e-12) << z.density_ratio;
    EXPECT_LT(z.max_relative_deviation, 1e-12) << z.density_ratio;
  }
  for (const char* rho : {"1", "2", "3"})
    EXPECT_NEAR(number_after(density_entry(json, "zero_velocity_by_density", rho), "\"slope_through_origin\": "), 0.5,
                1e-12)
        << rho;
}

// d0 = 0.2 ρ^0.8 D_b at v0 = 0, five sizes at each of three densities, with
// `noise` (a deterministic relative scatter of at most that size) and, if
// `outlier`, D_b = 30 at ρ_b/ρ_g = 2 10 % deep. Rows with v0 > 0 and a v0 = 0
// run not at rest, far off the law, must all be ignored by the fits.
std::vector<Row> zero_velocity_rows(double noise, bool outlier) {
  std::vector<Row> rows;
  int k = 0;
  for (double rho : {1.0, 2.0, 3.0})
    for (double D : {10.0, 20.0, 30.0, 40.0, 50.0}) {
      const double scatter = 1.0 + noise * std::sin(2.3 * ++k) + (outlier && rho == 2 && D == 30 ? 0.1 : 0.0);
      rows.push_back({D, rho, 0.0, 0.2 * std::pow(rho, 0.8) * D * scatter});
      rows.push_back({D, rho, 4.0, 3.0 * D});  // an impact: not in this chart
    }
  rows.push_back({20, 2, 0.0, 40.0, 0});  // still sinking at max_time: hollow, not fitted
  rows.push_back({20, 1, 0.0, 0.0, 1});   // d = 0: not plotted
  return rows;
}

TEST_F(SweepCharts, ZeroVelocityChartRecoversPerDensitySlopesAndExponent) {
  const std::vector<Row> rows = zero_velocity_rows(0.0, false);
  const CsvTable t = write_results(dir_ / "results.csv", rows);
  const ZeroVelocity z = analyse_zero_velocity(t);
  EXPECT_EQ(z.n_rows, rows.size());
  EXPECT_EQ(z.runs.size(), 17u);  // 15 on the law, one not at rest, one with d = 0
  EXPECT_EQ(z.n_fitted, 15u);
  EXPECT_EQ(z.n_not_at_rest, 1u);
  EXPECT_EQ(z.n_nonpositive_depth, 1u);
  ASSERT_EQ(z.lines.size(), 3u);
  for (const ZeroVelocityLine& l : z.lines) {
    const double c = 0.2 * std::pow(l.density_ratio, 0.8);
    EXPECT_EQ(l.n, 5u);
    EXPECT_EQ(l.n_diameters, 5u);
    EXPECT_NEAR(l.slope_through_origin, c, 1e-6) << l.density_ratio;
    EXPECT_LT(l.max_relative_deviation, 1e-9) << l.density_ratio;
    ASSERT_TRUE(l.free_fit.ok()) << "five D_b: a free line too";
    EXPECT_NEAR(l.free_fit.slope, c, 1e-6);
    EXPECT_NEAR(l.free_fit.intercept, 0.0, 1e-9);
    EXPECT_NEAR(l.free_fit.r2, 1.0, 1e-12);
  }
  EXPECT_EQ(z.lines[1].n_not_at_rest, 1u);
  EXPECT_NEAR(z.beta, 0.8, 1e-6);
  EXPECT_NEAR(z.k, 0.2, 1e-6);
  EXPECT_NEAR(z.power_law_of_slopes.slope, 0.8, 1e-6);

  const std::string summary = zero_velocity_figure(t, dir_);
  for (const char* ext : {".png", ".svg", ".gp", ".dat"})
    EXPECT_TRUE(fs::exists(dir_ / (std::string("zero_velocity") + ext))) << ext;
  const auto png = crater::render::read_png((dir_ / "zero_velocity.png").string());
  EXPECT_EQ(png.width, 1600);
  EXPECT_EQ(png.height, 700);
  const std::string gp = slurp(dir_ / "zero_velocity.gp");
  EXPECT_NE(gp.find("set multiplot"), std::string::npos) << "two panels";
  EXPECT_NE(gp.find("set xtics (\"1\" 1, \"2\" 2, \"3\" 3)"), std::string::npos) << "panel (b) labels each density";
  EXPECT_NE(gp.find("slope 2/3"), std::string::npos);
  EXPECT_NE(gp.find("slope 1/2"), std::string::npos);
  EXPECT_NE(gp.find("hollow: not at rest"), std::string::npos);
  EXPECT_NE(summary.find("Linear in D_b"), std::string::npos) << summary;
  EXPECT_NE(summary.find("β = 0.8 over"), std::string::npos) << summary;

  const std::string json = slurp(dir_ / "zero_velocity_fit.json");
  EXPECT_EQ(number_after(json, "\"n_rows\": "), static_cast<double>(rows.size()));
  EXPECT_EQ(number_after(json, "\"n_runs_v0_zero\": "), 17.0);
  EXPECT_EQ(number_after(json, "\"n_fitted\": "), 15.0);
  EXPECT_EQ(number_after(json, "\"n_not_at_rest\": "), 1.0);
  for (const char* rho : {"1", "2", "3"}) {
    const std::string entry = density_entry(json, "densities", rho);
    ASSERT_FALSE(entry.empty()) << rho;
    const double c = 0.2 * std::pow(std::stod(rho), 0.8);
    EXPECT_NEAR(number_after(entry, "\"slope_through_origin\": "), c, 1e-6) << rho;
    EXPECT_LT(number_after(entry, "\"max_relative_deviation\": "), 1e-9) << rho;
    EXPECT_EQ(number_after(entry, "\"n\": "), 5.0) << rho;
    const std::string free = entry.substr(entry.find("\"free_fit\""));
    EXPECT_NEAR(number_after(free, "\"slope\": "), c, 1e-6) << rho;
    EXPECT_NEAR(number_after(free, "\"intercept\": "), 0.0, 1e-9) << rho;
    EXPECT_NEAR(number_after(free, "\"r2\": "), 1.0, 1e-12) << rho;
  }
  const std::string power = json.substr(json.find("\"power_law\""));
  EXPECT_NEAR(number_after(power, "\"beta\": "), 0.8, 1e-6);
  EXPECT_NEAR(number_after(power, "\"k\": "), 0.2, 1e-6);
}

// One density with a 10 % outlier among ±1 % scatter: its worst deviation is
// the outlier's. Without scatter that is 1 − (1 + 0.1·30²/Σ D²)/1.1 = 0.0760
// (the line through the origin leans 1.6 % towards the outlier); ±1 % on the
// depths moves it by less than 0.02, and the other densities stay below that.
TEST_F(SweepCharts, ZeroVelocityOutlierSetsItsDensitysWorstDeviation) {
  const CsvTable t = write_results(dir_ / "results.csv", zero_velocity_rows(0.01, true));
  const ZeroVelocity z = analyse_zero_velocity(t);
  ASSERT_EQ(z.lines.size(), 3u);
  const double sum_d2 = 100 + 400 + 900 + 1600 + 2500;
  const double expected = 1.0 - (1.0 + 0.1 * 900 / sum_d2) / 1.1;
  EXPECT_NEAR(expected, 0.0760, 1e-4);
  EXPECT_NEAR(z.lines[1].max_relative_deviation, expected, 0.02);
  for (std::size_t k : {0u, 2u}) {
    EXPECT_LT(z.lines[k].max_relative_deviation, 0.02) << z.lines[k].density_ratio;
    EXPECT_NEAR(z.lines[k].slope_through_origin, 0.2 * std::pow(z.lines[k].density_ratio, 0.8),
                0.01 * z.lines[k].slope_through_origin);
  }
  // The free line through ρ = 2 is no longer exact.
  EXPECT_LT(z.lines[1].free_fit.r2, 0.9999);
  EXPECT_NEAR(z.beta, 0.8, 0.05);  // the outlier and the scatter move β a little

  zero_velocity_figure(z, dir_);
  const std::string json = slurp(dir_ / "zero_velocity_fit.json");
  EXPECT_NEAR(number_after(density_entry(json, "densities", "2"), "\"max_relative_deviation\": "),
              z.lines[1].max_relative_deviation, 1e-12);
}

TEST_F(SweepCharts, ZeroVelocityBadInputs) {
  std::ofstream(dir_ / "results.csv") << "diameter,density_ratio,v0,at_rest\n30,1,0,1\n";
  try {
    zero_velocity_figure(read_csv_table(dir_ / "results.csv"), dir_);
    FAIL() << "expected CsvError";
  } catch (const CsvError& e) {
    EXPECT_NE(std::string(e.what()).find("'depth'"), std::string::npos) << e.what();
  }
  // No run at v0 = 0: nothing to draw.
  const CsvTable impacts = write_results(dir_ / "impacts.csv", {{30, 1, 2, 5}, {30, 1, 4, 8}});
  EXPECT_THROW(zero_velocity_figure(impacts, dir_), crater::render::RenderError);
  EXPECT_FALSE(fs::exists(dir_ / "zero_velocity.png"));
  // One density ratio: panel (a) alone, and no exponent.
  const CsvTable one = write_results(dir_ / "one.csv", {{10, 2, 0, 4}, {20, 2, 0, 8.2}, {30, 2, 0, 11.9}});
  const std::string summary = zero_velocity_figure(one, dir_);
  EXPECT_NE(summary.find("One density ratio"), std::string::npos) << summary;
  EXPECT_EQ(crater::render::read_png((dir_ / "zero_velocity.png").string()).width, 900);
  EXPECT_EQ(slurp(dir_ / "zero_velocity.gp").find("(b) "), std::string::npos);
}

// (c): Eq. (10) fitted to depths it produced itself gives back A and B.
TEST_F(SweepCharts, PonceletFitRecoversModelParameters) {
  crater::sim::PonceletParams truth;
  truth.A = 100.0;
  truth.B = 1.0;
  truth.shape = crater::sim::ResistanceShape::TwoD;
  std::vector<Row> rows;
  for (double rho : {1.0, 2.0, 3.0})
    for (double D : {10.0, 30.0})
      for (double v0 : {0.0, 2.0, 5.0, 10.0, 20.0}) {
        truth.density_ratio = rho;
        rows.push_back({D, rho, v0, crater::sim::poncelet_depth(truth, D, v0)});
      }
  const CsvTable t = write_results(dir_ / "results.csv", rows);
  const DepthScaling a = analyse_depth_scaling(t);
  EXPECT_EQ(a.poncelet_n, rows.size());
  EXPECT_TRUE(a.poncelet_2d.converged);
  // 2 %: the fit integrates with a coarser step (1e-3) than the data (1e-4).
  EXPECT_NEAR(a.poncelet_2d.A, 100.0, 2.0);
  EXPECT_NEAR(a.poncelet_2d.B, 1.0, 0.02);
  EXPECT_LT(a.poncelet_2d.rms, 1e-2);
  // The 3D shape is the wrong model for these data: it fits worse.
  EXPECT_GT(a.poncelet_3d.rms, a.poncelet_2d.rms);

  depth_scaling_figure(a, dir_);
  const std::string json = slurp(dir_ / "depth_scaling_fit.json");
  const auto p2 = json.find("\"poncelet_2d\"");
  ASSERT_NE(p2, std::string::npos);
  EXPECT_NEAR(number_after(json.substr(p2), "\"A\": "), a.poncelet_2d.A, 1e-9);
  EXPECT_NEAR(number_after(json.substr(p2), "\"B\": "), a.poncelet_2d.B, 1e-9);
  EXPECT_NE(slurp(dir_ / "depth_scaling.svg").find("model per ball: Eq. (10) 2D"), std::string::npos);
}

// (e): tracks decelerating at a = 2 v0 from v0 to rest (stop at t = 0.5 for
// every v0), then resting.
TEST_F(SweepCharts, ConstantDecelerationTracks) {
  std::vector<Row> rows;
  const std::vector<double> speeds{2, 4, 6, 8};
  for (double v0 : speeds) rows.push_back({30, 1, v0, v0 * v0 / 4});  // d = v0²/2a, Eq. (3)
  const CsvTable t = write_results(dir_ / "results.csv", rows);
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const double v0 = speeds[i], a = 2 * v0;
    fs::create_directories(dir_ / "runs" / ("run_" + std::to_string(i)));
    std::ofstream out(dir_ / "runs" / ("run_" + std::to_string(i)) / "track.csv");
    out.precision(17);
    out << "t,s,s_dot,s_ddot\n";
    for (int k = 0; k <= 100; ++k) {
      const double tk = 0.01 * k, moving = tk < 0.5 ? 1.0 : 0.0, tm = std::min(tk, 0.5);
      out << tk << "," << v0 * tm - 0.5 * a * tm * tm << "," << (v0 - a * tm) << "," << -a * moving << "\n";
    }
  }
  const PenetrationDynamics p = analyse_penetration(t, dir_);
  ASSERT_EQ(p.runs.size(), speeds.size());
  for (const PenetrationRun& r : p.runs) {
    EXPECT_TRUE(r.stopped) << r.run;
    EXPECT_NEAR(r.stopping_time, 0.5, 0.005) << r.run;  // 1 %
    EXPECT_NEAR(r.plateau_deceleration, 2 * r.v0, 0.02 * 2 * r.v0) << r.run;
    EXPECT_NEAR(r.mean_deceleration, 2 * r.v0, 0.02 * 2 * r.v0) << r.run;
    EXPECT_NEAR(r.plateau_r2, 1.0, 1e-9) << r.run;
    // The running mean (0.2 wide) is exact away from the stop.
    ASSERT_FALSE(r.t.empty());
    for (std::size_t k = 0; k < r.t.size(); ++k)
      if (r.t[k] > 0.1 && r.t[k] < 0.4) {
        EXPECT_NEAR(r.deceleration[k], 2 * r.v0, 1e-9) << r.run << " t " << r.t[k];
      }
    EXPECT_LE(r.t.back(), 1.25 * 0.5 + 1e-9) << "the chart ends a little after the stop";
  }
  ASSERT_EQ(p.groups.size(), 1u);
  const PenetrationGroup& g = p.groups[0];
  EXPECT_EQ(g.n, speeds.size());
  EXPECT_NEAR(g.deceleration_vs_v0.slope, 2.0, 0.04);
  EXPECT_NEAR(g.slope_through_origin, 2.0, 0.04);
  EXPECT_LT(g.stopping_time_spread, 0.01);

  const std::string summary = deceleration_figure(t, dir_);
  EXPECT_NE(summary.find("Ciamarra"), std::string::npos) << summary;
  for (const char* stem : {"deceleration", "stopping"})
    for (const char* ext : {".png", ".svg", ".gp", ".dat"})
      EXPECT_TRUE(fs::exists(dir_ / (std::string(stem) + ext))) << stem << ext;
  EXPECT_NE(slurp(dir_ / "deceleration.svg").find(" = 8"), std::string::npos) << "legend v_0 = 8";
  EXPECT_NE(slurp(dir_ / "stopping.gp").find("yerrorbars"), std::string::npos);
  const std::string json = slurp(dir_ / "penetration_dynamics.json");
  EXPECT_NEAR(number_after(json, "\"stopping_time_spread\": "), g.stopping_time_spread, 1e-12);
  EXPECT_NEAR(number_after(json, "\"slope\": "), g.deceleration_vs_v0.slope, 1e-12);
  EXPECT_EQ(number_after(json, "\"n_stopped\": "), 4.0);
}

// (f): a missing column, a missing track and a track without s_ddot are named.
TEST_F(SweepCharts, MissingInputsAreNamed) {
  std::ofstream(dir_ / "results.csv") << "run,diameter,density_ratio,v0,H,at_rest\nrun_0,30,1,2,3,1\n";
  const CsvTable t = read_csv_table(dir_ / "results.csv");
  try {
    depth_scaling_figure(t, dir_);
    FAIL() << "expected CsvError";
  } catch (const CsvError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'depth'"), std::string::npos) << m;
    EXPECT_NE(m.find((dir_ / "results.csv").string()), std::string::npos) << m;
  }
  EXPECT_FALSE(fs::exists(dir_ / "depth_scaling.png"));
  try {
    deceleration_figure(t, dir_);
    FAIL() << "expected CsvError";
  } catch (const CsvError& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "runs" / "run_0" / "track.csv").string()), std::string::npos)
        << e.what();
  }
  fs::create_directories(dir_ / "runs" / "run_0");
  std::ofstream(dir_ / "runs" / "run_0" / "track.csv") << "t,s,s_dot\n0,0,1\n0.01,0.01,0.9\n";
  try {
    deceleration_figure(t, dir_);
    FAIL() << "expected CsvError";
  } catch (const CsvError& e) {
    EXPECT_NE(std::string(e.what()).find("'s_ddot'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "deceleration.png"));
}

TEST_F(SweepCharts, ErrorBarsMustMatchThePoints) {
  crater::render::LineChart c;
  crater::render::Series s;
  s.label = "a";
  s.style = "points";
  s.x = {1, 2};
  s.y = {1, 2};
  s.y_error = {0.1};
  c.series.push_back(s);
  EXPECT_THROW(crater::render::render_chart(c, (dir_ / "bars").string()), crater::render::RenderError);
  c.series[0].style = "lines";
  c.series[0].y_error = {0.1, 0.2};
  EXPECT_THROW(crater::render::render_chart(c, (dir_ / "bars").string()), crater::render::RenderError)
      << "error bars need markers";
}

// Runs with output.energy = false leave result.csv's energy columns (D_gg_t
// to residual) empty; results.csv gathers them as they are, and every sweep
// figure reads it: none of them reads an energy column.
TEST_F(SweepCharts, ResultsWithEmptyEnergyColumnsAreRead) {
  {
    std::ofstream out(dir_ / "results.csv");
    out << "index,run,impact.v0," << crater::runs::result_header() << "\n";
    int k = 0;
    for (double rho : {1.0, 2.0})
      for (double D : {10.0, 20.0, 30.0})
        for (double v0 : {0.0, 2.0, 4.0}) {
          const double d = 0.25 * D * std::pow(rho, 0.8) * (1.0 + 0.1 * v0), H = d + 0.5 * v0 * v0;
          const std::string run = fmt::format("run_{}", k);
          // diameter..deceleration_cv (gamma_n = 50, restitution 0.894), seven empty energy columns, steps, simulated_time, wall_seconds
          out << fmt::format("{},{},{},{},{},{},0.3,0.3,50,0.894,0.5,{},{},{},100.0,1,0.5,3.0,{},0.9,0.1,,,,,,,,1000,10.0,1.0\n",
                             k, run, v0, D, rho, v0, d, H, std::pow(rho, 1.5) * D * D * H, 2 * v0);
          fs::create_directories(dir_ / "runs" / run);
          std::ofstream track(dir_ / "runs" / run / "track.csv");
          track << "t,s,s_dot,s_ddot\n";
          const double a = 2 * std::max(v0, 1.0);
          for (int j = 0; j <= 100; ++j) {
            const double t = 0.01 * j, tm = std::min(t, std::max(v0, 1.0) / a);
            track << t << "," << std::max(v0, 1.0) * tm - 0.5 * a * tm * tm << "," << std::max(v0, 1.0) - a * tm
                  << "," << (t < tm + 1e-12 ? -a : 0.0) << "\n";
          }
          ++k;
        }
  }
  const CsvTable t = read_csv_table(dir_ / "results.csv");
  EXPECT_EQ(t.text(0, "D_gg_t"), "");
  const DepthScaling a = analyse_depth_scaling(t);
  EXPECT_EQ(a.runs.size(), 18u);
  EXPECT_EQ(a.n_fitted, 18u);
  EXPECT_TRUE(std::isfinite(a.xi));
  const ZeroVelocity z = analyse_zero_velocity(t);
  ASSERT_EQ(z.lines.size(), 2u);
  EXPECT_NEAR(z.lines[0].slope_through_origin, 0.25, 1e-12);
  const PenetrationDynamics p = analyse_penetration(t, dir_);
  EXPECT_EQ(p.runs.size(), 18u);
  EXPECT_NO_THROW(depth_scaling_figure(a, dir_));
  EXPECT_TRUE(fs::exists(dir_ / "depth_scaling.png"));
}

// ---- Ensembles (workbench/figures/ensemble.hpp): the per-point table, bootstrap
// intervals against the analytic ones, and means drawn with error bars.

// Two points of three runs and one of one, by hand: depths 1, 2, 4 have mean
// 7/3, sd √(((4/3)² + (1/3)² + (5/3)²)/2) = √(7/3) = 1.527525, se
// sd/√3 = 0.881917; depths 3, 3, 6: mean 4, sd √3 = 1.732051, se 1. A
// stopping time of NaN (the run never stopped) is left out of its mean, and a
// single run has a mean but no spread (empty cells).
TEST_F(SweepCharts, EnsembleTableHoldsEachPointsMeanAndStandardErrorWorkedOutByHand) {
  std::ofstream(dir_ / "results.csv")
      << "index,run,impact.v0,ensemble_point,ensemble_member,diameter,density_ratio,v0,depth,H,at_rest,stopping_time,"
         "x_fraction\n"
         "0,v0=1_a,1.0,0,0,10,2,1.0,1,1.5,1,5.0,0.1667\n"
         "1,v0=1_b,1.0,0,1,10,2,1.0,2,2.5,1,6.0,0.5\n"
         "2,v0=1_c,1.0,0,2,10,2,1.0,4,4.5,0,nan,0.8333\n"
         "3,v0=2_a,2.0,1,0,10,2,2.0,3,5,1,4.0,0.1667\n"
         "4,v0=2_b,2.0,1,1,10,2,2.0,3,5,1,4.0,0.5\n"
         "5,v0=2_c,2.0,1,2,10,2,2.0,6,8,1,4.0,0.8333\n"
         "6,v0=3_a,3.0,2,0,10,2,3.0,5,9.5,1,3.0,0.5\n";
  const CsvTable results = read_csv_table(dir_ / "results.csv");
  std::ofstream(dir_ / "ensemble.csv") << ensemble_csv(results);
  const CsvTable e = read_csv_table(dir_ / "ensemble.csv");
  ASSERT_EQ(e.rows.size(), 3u) << "one row per point";
  EXPECT_EQ(e.header[0], "point");
  EXPECT_EQ(e.header[1], "impact.v0") << "the swept key, and no x_fraction";
  EXPECT_FALSE(e.has_column("x_fraction_mean"));
  EXPECT_EQ(e.number(0, "n"), 3.0);
  EXPECT_EQ(e.number(0, "n_at_rest"), 2.0);
  EXPECT_NEAR(e.number(0, "depth_mean"), 7.0 / 3.0, 1e-12);
  EXPECT_NEAR(e.number(0, "depth_sd"), 1.527525, 1e-6);
  EXPECT_NEAR(e.number(0, "depth_se"), 0.881917, 1e-6);
  EXPECT_NEAR(e.number(0, "stopping_time_mean"), 5.5, 1e-12) << "the run that never stopped is left out";
  EXPECT_NEAR(e.number(0, "stopping_time_se"), 0.5, 1e-12);  // sd √0.5 over √2
  EXPECT_NEAR(e.number(0, "at_rest_mean"), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(e.number(1, "depth_mean"), 4.0, 1e-12);
  EXPECT_NEAR(e.number(1, "depth_se"), 1.0, 1e-12);
  EXPECT_NEAR(e.number(1, "H_se"), 1.0, 1e-12);
  EXPECT_EQ(e.number(2, "n"), 1.0);
  EXPECT_EQ(e.number(2, "depth_mean"), 5.0);
  EXPECT_EQ(e.text(2, "depth_se"), "") << "one run: no standard error";

  // Without the ensemble columns (a sweep of single runs) every row is a point.
  const EnsembleStat one = ensemble_stat({5.0});
  EXPECT_EQ(one.n, 1u);
  EXPECT_TRUE(std::isnan(one.se));
}

// On 30 points of 10 runs with σ = 0.3 the bootstrap's 95 % half-width of
// the slope is within 25 % of the textbook interval t_{0.975} se (the
// within-point scatter it resamples estimates σ from 270 degrees of freedom,
// ±4 %, and 2000 replicates place a percentile to a few per cent). At two
// runs a point, the case the √(n/(n − 1)) scaling is for (plain resampling
// narrows the interval by √2, to 0.71), 200 points give σ to ±5 %, and the
// tolerance is 15 %.
TEST_F(SweepCharts, EnsembleBootstrapIntervalOfASlopeMatchesTheAnalyticOne) {
  for (const int runs : {10, 2}) {
    const RunGroups g = noisy_line(runs == 2 ? 200 : 30, runs, 0.3, 7u + static_cast<unsigned>(runs));
    const BootstrapInterval b = bootstrap(g, ols_slope);
    ASSERT_TRUE(b.ok()) << runs;
    EXPECT_EQ(b.scheme, "runs within points");
    EXPECT_EQ(b.replicates, 2000u);
    const double analytic = analytic_half_width(g);
    EXPECT_NEAR(b.half_width() / analytic, 1.0, runs == 2 ? 0.15 : 0.25) << runs << " runs a point: " << b.half_width() << " against "
                                                      << analytic;
    EXPECT_LT(b.lo, b.estimate);
    EXPECT_GT(b.hi, b.estimate);
    // The estimate is the slope of the data themselves.
    EXPECT_NEAR(b.estimate, ols_slope(g), 1e-15);
    // A fixed seed: the same data give the same interval.
    const BootstrapInterval again = bootstrap(g, ols_slope);
    EXPECT_EQ(again.lo, b.lo);
    EXPECT_EQ(again.hi, b.hi);
  }
  // Single runs (no ensemble): whole points are resampled, and the interval
  // is again the analytic one's within 25 %.
  const RunGroups single = noisy_line(60, 1, 0.3, 11u);
  const BootstrapInterval s = bootstrap(single, ols_slope);
  EXPECT_EQ(s.scheme, "points");
  EXPECT_NEAR(s.half_width() / analytic_half_width(single), 1.0, 0.25);
}

// An ensemble sweep of three balls at four speeds, three runs each, scattered
// about d = 0.7 X^0.4 by a deterministic ±4 %: the chart draws each point's
// mean with its standard error as a bar (gnuplot yerrorbars, three columns in
// the .dat), the fit JSON carries ξ's bootstrap interval, which holds the
// fitted ξ, and each ball's own; the v0 = 0 panel of zero_velocity.png and
// the stopping-time panel draw bars as well.
TEST_F(SweepCharts, EnsembleMeansAreDrawnWithErrorBars) {
  std::ofstream out(dir_ / "results.csv");
  out.precision(17);
  out << "index,run,impact.v0,ensemble_point,ensemble_member,diameter,density_ratio,v0,depth,H,at_rest\n";
  int index = 0, point = 0;
  const double scatter[3] = {0.0, 0.04, -0.04};
  for (const auto& [D, rho] : std::vector<std::pair<double, double>>{{10, 2}, {20, 2}, {30, 1}})
    for (double v0 : {0.0, 2.0, 4.0, 8.0}) {
      const double c = std::pow(rho, 1.5) * D * D;
      double d = 1.0;
      for (int it = 0; it < 200; ++it) d = 0.7 * std::pow(c * (d + 0.5 * v0 * v0), 0.4);
      for (int k = 0; k < 3; ++k) {
        const double dk = d * (1.0 + scatter[k] * (1.0 + 0.1 * point));
        const std::string run = fmt::format("p{}_x_fraction={:.4g}", point, (k + 0.5) / 3);
        out << index++ << "," << run << "," << v0 << "," << point << "," << k << "," << D << "," << rho << "," << v0
            << "," << dk << "," << dk + 0.5 * v0 * v0 << ",1\n";
        fs::create_directories(dir_ / "runs" / run);
        std::ofstream track(dir_ / "runs" / run / "track.csv");  // stops at t = v0/a, a = 2 v0 (k-dependent)
        track << "t,s,s_dot,s_ddot\n";
        const double v = std::max(v0, 1.0), a = 2.0 * v * (1.0 + 0.05 * k);
        for (int j = 0; j <= 200; ++j) {
          const double t = 0.005 * j, tm = std::min(t, v / a);
          track << t << "," << v * tm - 0.5 * a * tm * tm << "," << v - a * tm << "," << (t < v / a ? -a : 0.0)
                << "\n";
        }
      }
      ++point;
    }
  out.close();
  const CsvTable t = read_csv_table(dir_ / "results.csv");
  const DepthScaling a = analyse_depth_scaling(t);
  ASSERT_EQ(a.runs.size(), 36u);
  ASSERT_EQ(a.points.size(), 12u) << "one point per ball and speed";
  EXPECT_EQ(a.points[0].n, 3u);
  EXPECT_GT(a.points[0].depth.se, 0.0);
  ASSERT_TRUE(a.xi_ci.ok());
  EXPECT_EQ(a.xi_ci.scheme, "runs within points");
  EXPECT_LT(a.xi_ci.lo, a.xi);
  EXPECT_GT(a.xi_ci.hi, a.xi);
  ASSERT_EQ(a.series_xi.size(), 3u);
  for (const BootstrapInterval& s : a.series_xi) EXPECT_TRUE(s.ok());
  depth_scaling_figure(a, dir_);
  const std::string gp = slurp(dir_ / "depth_scaling.gp");
  EXPECT_NE(gp.find("with yerrorbars"), std::string::npos) << gp;
  EXPECT_NE(gp.find("means of 3 runs ± standard error"), std::string::npos) << "the title says what the points are";
  // The first point's mean and standard error, as the .dat holds them.
  const DepthPoint& p0 = a.points[0];
  const std::string dat = slurp(dir_ / "depth_scaling.dat");
  EXPECT_NE(dat.find(fmt::format("{:.10g} {:.10g} {:.10g}", p0.scaled_energy.mean, p0.depth.mean, p0.depth.se)),
            std::string::npos)
      << dat.substr(0, 600);
  const std::string json = slurp(dir_ / "depth_scaling_fit.json");
  EXPECT_NE(json.find("\"xi_bootstrap\""), std::string::npos);
  EXPECT_NE(json.find("\"n_points_not_at_rest\": 0"), std::string::npos);

  zero_velocity_figure(t, dir_);
  EXPECT_NE(slurp(dir_ / "zero_velocity.gp").find("with yerrorbars"), std::string::npos);
  EXPECT_NE(slurp(dir_ / "zero_velocity_fit.json").find("\"beta_bootstrap\""), std::string::npos);

  const PenetrationDynamics pd = analyse_penetration(t, dir_);
  ASSERT_EQ(pd.points.size(), 12u);
  EXPECT_EQ(pd.points[1].n_stopped, 3u);
  // Stopping times v/a = 1/(2 (1 + 0.05 k)): 0.5, 0.47619, 0.45455, by hand.
  EXPECT_NEAR(pd.points[1].stopping_time.mean, (0.5 + 0.5 / 1.05 + 0.5 / 1.1) / 3.0, 2e-3);
  EXPECT_GT(pd.points[1].stopping_time.se, 0.0);
  deceleration_figure(pd, dir_);
  EXPECT_NE(slurp(dir_ / "stopping.gp").find("with yerrorbars"), std::string::npos);
}

// ---- ξ against the grains' material (workbench/figures/xi_material.hpp) --------------

// Seven materials as recipes/xi_material.toml sweeps them (μ = 0.1, 0.3, 0.5,
// 0.9 at the default e = 0.894; e = 0.5, 0.7, 0.88 at μ = 0.3), two balls,
// four speeds, three runs each scattered by ×(1, 1.002, 0.998). The depths
// follow d = (0.21/μ) X^ξ with ξ = 0.4 + 0.2 (0.894 − e), solved for d
// (fixed point, as power_law_rows): ξ is 0.4 along the friction series, so
// d at a fixed H is c/μ there, with c = 0.21 (c_ball H*)^0.4. The scatter
// moves d and H = d + v0²/2 together, off the curve (at v0 = 0 along slope
// 1): ±2 % biases ξ by up to 0.004 and c by 2 %, ±0.2 % by a tenth of that,
// which the tolerances below allow.
TEST_F(SweepCharts, XiMaterialRecoversTheExponentsAndUeharasInverseFriction) {
  struct Material {
    double mu, gamma_n, e;
  };
  const std::vector<Material> materials = {{0.1, 50, 0.894}, {0.3, 50, 0.894}, {0.5, 50, 0.894}, {0.9, 50, 0.894},
                                           {0.3, 302.811, 0.5}, {0.3, 158.547, 0.7}, {0.3, 57.142, 0.88}};
  const std::vector<std::pair<double, double>> balls = {{20, 3}, {30, 2}};
  const auto xi_of = [](const Material& m) { return 0.4 + 0.2 * (0.894 - m.e); };
  std::ofstream out(dir_ / "results.csv");
  out.precision(17);
  out << "index,run,ensemble_point,ensemble_member,diameter,density_ratio,v0,mu,ball_mu,gamma_n,restitution,depth,H,"
         "at_rest\n";
  int index = 0, point = 0;
  const double scatter[3] = {1.0, 1.002, 0.998};
  for (const Material& m : materials)
    for (const auto& [D, rho] : balls)
      for (double v0 : {0.0, 3.0, 8.0, 14.0}) {
        const double c = std::pow(rho, 1.5) * D * D;
        double d = 1.0;
        for (int it = 0; it < 300; ++it) d = 0.21 / m.mu * std::pow(c * (d + 0.5 * v0 * v0), xi_of(m));
        for (int k = 0; k < 3; ++k) {
          const double dk = d * scatter[k];
          out << index << ",r" << index << "," << point << "," << k << "," << D << "," << rho << "," << v0 << ","
              << m.mu << "," << m.mu << "," << m.gamma_n << "," << m.e << "," << dk << "," << dk + 0.5 * v0 * v0
              << ",1\n";
          ++index;
        }
        ++point;
      }
  out.close();
  const XiMaterial a = analyse_xi_material(read_csv_table(dir_ / "results.csv"));
  ASSERT_EQ(a.materials.size(), 7u);
  ASSERT_EQ(a.balls.size(), 2u);
  EXPECT_NEAR(a.series_restitution, 0.894, 1e-12) << "the friction series' e";
  EXPECT_EQ(a.series_mu, 0.3);
  std::size_t friction = 0, restitution = 0;
  for (const XiMaterialKind& m : a.materials) {
    friction += m.in_friction_series, restitution += m.in_restitution_series;
    const double truth = 0.4 + 0.2 * (0.894 - m.restitution);
    EXPECT_NEAR(m.xi.estimate, truth, 1e-3) << m.mu << " " << m.restitution;
    EXPECT_LE(m.xi.lo, truth + 1e-3);
    EXPECT_GE(m.xi.hi, truth - 1e-3);
    EXPECT_EQ(m.xi.scheme, "runs within points");
  }
  EXPECT_EQ(friction, 4u);
  EXPECT_EQ(restitution, 4u);
  for (std::size_t b = 0; b < 2; ++b) {
    const XiMaterialBall& ball = a.balls[b];
    const double c_ball = std::pow(ball.density_ratio, 1.5) * ball.diameter * ball.diameter;
    const double c_true = 0.21 * std::pow(c_ball * ball.H_star, 0.4);
    EXPECT_NEAR(ball.uehara_c.estimate, c_true, 0.01 * c_true) << b;
    EXPECT_LT(ball.uehara_max_deviation, 0.01) << "d(H*) is c/μ along the friction series";
    EXPECT_TRUE(ball.uehara_c.ok());
  }
  xi_material_figure(a, dir_);
  const CsvTable table = read_csv_table(dir_ / "xi_material.csv");
  EXPECT_EQ(table.rows.size(), 7u * 3u) << "each ball and both pooled, per material";
  const std::string gp = slurp(dir_ / "xi_material.gp");
  EXPECT_NE(gp.find("with yerrorbars"), std::string::npos);
  EXPECT_NE(gp.find("2/5 (paper, 2D)"), std::string::npos);
  EXPECT_NE(gp.find("1/3 (3D, Uehara)"), std::string::npos);
  EXPECT_NE(gp.find("/μ, worst misfit"), std::string::npos) << "the line through the origin of panel (d)";
  EXPECT_NE(slurp(dir_ / "xi_material.md").find("Uehara"), std::string::npos);
}
