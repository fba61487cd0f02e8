#pragma once
// The depth d0 of balls released at v0 = 0: linear in D_b at each ρ_b/ρ_g
// (the paper's Fig. 4 inset, Eq. (2)), and d0/D_b against ρ_b/ρ_g on log–log
// axes with the slopes 2/3 and 1/2 that Eqs. (9) and (8) give at H = d.
// From a sweep's results.csv; the lines through the origin also serve the
// Fig. 4 inset (depth_scaling.hpp). Units: d_g = 1, g = 1.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "render/chart.hpp"
#include "workbench/figures/depth_run.hpp"
#include "workbench/figures/line_fit.hpp"
#include "workbench/files/csv_table.hpp"
#include "workbench/files/json_writer.hpp"

namespace crater::figures {

// d0 = c D_b through the origin, fitted to the v0 = 0 runs of one density
// ratio: the paper's "linear in the ball size" (Fig. 4 inset) at fixed ρ_b/ρ_g.
// Over the fitted runs only (at rest, d > 0).
struct ZeroVelocityLine {
  double density_ratio = 0;
  std::size_t n = 0;            // fitted runs at v0 = 0
  std::size_t n_diameters = 0;  // distinct D_b among them (a line needs two)
  std::size_t n_not_at_rest = 0;
  double slope_through_origin = LineFit::nan;  // c = Σ D_b d0 / Σ D_b² (one D_b: d0/D_b)
  double slope_stderr = LineFit::nan;          // residual variance over n − 1; NaN with n < 2
  // c's 95 % bootstrap interval over the runs (ensemble.hpp): the error the
  // charts show, as it holds when the runs of one point share their offset.
  BootstrapInterval slope_ci;
  // d0 = slope D_b + intercept [d_g]: an intercept far from 0 is a departure
  // from proportionality. Fitted with three or more distinct D_b only (a free
  // line through two diameters fits any data); otherwise NaN fields.
  LineFit free_fit;
  double max_relative_deviation = LineFit::nan;  // max |d0 − c D_b| / d0 over the runs
  bool line() const { return n_diameters >= 2; }  // drawn and counted as a test of linearity
};

// One ZeroVelocityLine per density ratio among the runs with v0 = 0 and
// d > 0 (sorted by ρ_b/ρ_g; n = 0 when none of them is at rest).
std::vector<ZeroVelocityLine> fit_zero_velocity_lines(const std::vector<DepthRun>& runs);

struct ZeroVelocity {
  std::string source;  // the results.csv read, for messages
  // The rows with v0 = 0 (H and scaled_energy unused; series: index into lines).
  std::vector<DepthRun> runs;
  std::size_t n_rows = 0;  // every row of results.csv
  std::size_t n_fitted = 0, n_not_at_rest = 0, n_nonpositive_depth = 0;  // of `runs`
  std::vector<ZeroVelocityLine> lines;  // one per density ratio, sorted
  std::vector<DepthPoint> points;       // the ensemble means the panels draw (series: index into lines)
  // log(d0/D_b) = log k + β log(ρ_b/ρ_g) over the fitted runs (NaN with one
  // density ratio) ...
  LineFit power_law;
  double beta = LineFit::nan, beta_stderr = LineFit::nan, k = LineFit::nan;
  BootstrapInterval beta_ci;  // over the fitted runs, resampled within their points
  // ... and over the densities' slopes c(ρ), one point each, so a density
  // with many runs weighs no more than one with few.
  LineFit power_law_of_slopes;
};

// Reads diameter, density_ratio, v0, depth and at_rest by name; throws
// files::CsvError naming the file and column, or the line of a bad number.
ZeroVelocity analyse_zero_velocity(const files::CsvTable& results);

// Panel (a) of zero_velocity.png, d0 against D_b with its lines through the
// origin: the chart the workbench draws while the sweep fills in.
render::LineChart zero_velocity_size_chart(const ZeroVelocity& analysis);

// dir/zero_velocity.{png,svg,gp,dat}: (a) d0 against D_b with one line
// through the origin per density ratio, (b) d0/D_b against ρ_b/ρ_g on log–log
// axes with the power-law fit and the reference slopes 2/3 (2D, Eq. 9) and
// 1/2 (3D, Eq. 8) (left out with a single density ratio); writes
// dir/zero_velocity_fit.json. Only rows with v0 = 0; not at rest: hollow and
// left out of the fits. Returns a one-paragraph summary. Throws files::CsvError (bad
// results.csv) or render::RenderError (no v0 = 0 run with d > 0, gnuplot
// failure, unwritable dir).
std::string zero_velocity_figure(const files::CsvTable& results, const std::filesystem::path& dir);
std::string zero_velocity_figure(const ZeroVelocity& analysis, const std::filesystem::path& dir);

// The v0 = 0 points of series k as markers at (D_b, mean d0) ± its standard
// error, into `filled` (every run at rest) or `hollow`; widens d_max and
// y_max to the largest D_b and bar top. Panel (a) here and Fig. 4's inset.
void add_d0_markers(const std::vector<DepthPoint>& points, std::size_t k, render::Series& filled,
                    render::Series& hollow, double& d_max, double& y_max);

// The ensemble points of a fit JSON: n_points, and those not at rest (each
// with its ball, v0, n and n_at_rest) under points_not_at_rest.
void add_points_json(files::JsonObject& j, const std::vector<DepthPoint>& points);

// A bootstrap interval as the fit JSONs write it: estimate, lo, hi, level, replicates, scheme, seed.
files::JsonObject bootstrap_json(const BootstrapInterval& b);

// One ZeroVelocityLine, as both depth_scaling_fit.json and zero_velocity_fit.json write it (an element of json_array).
files::JsonObject zero_velocity_line_json(const ZeroVelocityLine& z);

}  // namespace crater::figures
