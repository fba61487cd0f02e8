#pragma once
// The analysis and charts drawn at the end of a sweep of impact runs, from
// the sweep's results.csv (one row per run, columns found by name) and each
// run's runs/<run>/track.csv:
//   - depth scaling, the paper's Fig. 4 (sweep_charts.cpp);
//   - penetration dynamics after Ciamarra et al. 2004, Eq. (3)
//     (penetration_charts.cpp);
//   - the depth d0 of balls released at v0 = 0 against D_b and ρ_b/ρ_g
//     (zero_velocity_chart.cpp).
// Units: d_g = 1, g = 1; speeds in sqrt(g d_g), times in sqrt(d_g/g).
#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "render/chart.hpp"
#include "sim/model/poncelet.hpp"
#include "workbench/cli/csv_table.hpp"
#include "workbench/cli/json_writer.hpp"
#include "workbench/cli/line_fit.hpp"

namespace crater::cli {

// ---- Fig. 4: d against X = (ρ_b/ρ_g)^{3/2} D_b² H --------------------------

struct DepthRun {
  double diameter = 0, density_ratio = 0, v0 = 0;  // D_b [d_g], ρ_b/ρ_g, release speed
  double depth = 0, H = 0;                         // d and H = d + v0²/2 [d_g]
  double scaled_energy = 0;                        // X = (ρ_b/ρ_g)^{3/2} D_b² H (Uehara et al. 2003)
  bool at_rest = true;
  std::size_t series = 0;  // index into DepthScaling::series
  // In the fits: at rest with d > 0. Runs still moving at max_time have not
  // found their final depth; d ≤ 0 has no logarithm.
  bool fitted() const { return at_rest && depth > 0.0; }
};

struct DepthSeries {
  double diameter = 0, density_ratio = 0;  // one marker type per distinct pair, as in Fig. 4
};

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

struct DepthScaling {
  std::string source;  // the results.csv read, for messages
  std::vector<DepthRun> runs;
  std::vector<DepthSeries> series;  // sorted by D_b, then ρ_b/ρ_g
  std::size_t n_fitted = 0, n_not_at_rest = 0, n_nonpositive_depth = 0;
  // log d = log prefactor + ξ log X over the fitted runs.
  LineFit log_fit;
  double xi = LineFit::nan, prefactor = LineFit::nan;
  double xi_stderr = LineFit::nan;            // OLS, assumes independent scatter
  double xi_jackknife_stderr = LineFit::nan;  // delete-one-block jackknife
  std::string jackknife_blocks;               // "series" (three or more) or "runs"
  // The inset: d at v0 = 0 against D_b, d0 = slope D_b + intercept, pooled
  // over densities (in the JSON only: d0 depends on ρ_b/ρ_g as well) ...
  LineFit zero_velocity;
  // ... and the lines the inset draws, d0 = c(ρ) D_b, one per density.
  std::vector<ZeroVelocityLine> zero_velocity_by_density;
  // Eq. (10) with A and B fitted to every fitted run, for each resistance shape.
  sim::PonceletFit poncelet_2d, poncelet_3d;
  std::size_t poncelet_n = 0;  // runs in the Poncelet fits (0: not attempted)
  double xi_error() const;     // the larger of the two standard errors: the one the legend shows
};

// Reads diameter, density_ratio, v0, depth, H and at_rest by name; throws
// CsvError naming the file and column, or the line of a bad number.
DepthScaling analyse_depth_scaling(const CsvTable& results);

// Fig. 4 as dir/depth_scaling.{png,svg,gp,dat} with the v0 = 0 inset, the
// ξ fit, reference slopes 1/3 and 2/5, and the 2D Poncelet model's curve for
// each series; writes dir/depth_scaling_fit.json. Returns a one-paragraph
// summary. Throws CsvError (bad results.csv) or render::RenderError (nothing
// plottable, gnuplot failure, unwritable dir).
std::string depth_scaling_figure(const CsvTable& results, const std::filesystem::path& dir);
// The same from an analysis already made (the Poncelet fits take seconds).
std::string depth_scaling_figure(const DepthScaling& analysis, const std::filesystem::path& dir);

// ---- Penetration dynamics: Ciamarra et al. 2004, Eq. (3) ------------------

struct PenetrationRun {
  std::string run;  // folder under <sweep>/runs/
  double diameter = 0, density_ratio = 0, v0 = 0;
  bool stopped = false;                    // ṡ returned to zero within the track
  double stopping_time = LineFit::nan;     // ṡ = 0, interpolated between samples
  // Over 20–80 % of the stopping time (the penetration phase, as the
  // simulation's penetration_deceleration): −slope of a line fitted to ṡ(t),
  // that line's R², and the mean and standard deviation of −s̈ itself.
  double plateau_deceleration = LineFit::nan, plateau_r2 = LineFit::nan;
  // The fit's standard error; the samples are correlated, so a lower bound.
  double plateau_stderr = LineFit::nan;
  double plateau_intercept = LineFit::nan;  // ṡ(0) of that line, to draw it
  double mean_deceleration = LineFit::nan, deceleration_std = LineFit::nan;
  std::vector<double> t, deceleration, speed;  // −s̈ smoothed by a running mean, and ṡ, for the charts
};

struct PenetrationGroup {
  double diameter = 0, density_ratio = 0;  // one ball; Ciamarra vary v0 only
  std::size_t n = 0;                       // stopped runs with v0 > 0
  LineFit deceleration_vs_v0;              // plateau deceleration = slope v0 + intercept
  double slope_through_origin = LineFit::nan;  // a = k v0, Ciamarra's proportionality
  double stopping_time_mean = LineFit::nan;
  double stopping_time_spread = LineFit::nan;  // sample std / mean (0: independent of v0)
};

struct PenetrationDynamics {
  std::string source;  // the results.csv read, for messages
  double smoothing_window = 0.2;  // [sqrt(d_g/g)]
  std::vector<PenetrationRun> runs;
  std::vector<PenetrationGroup> groups;  // sorted by D_b, then ρ_b/ρ_g
};

// One run's track.csv (columns t, s_dot, s_ddot by name): the stopping time
// is the first return of ṡ to zero after ṡ passed a tenth of its peak (so a
// tremor at release is no stop). Throws CsvError naming the file and column.
PenetrationRun analyse_track(const CsvTable& track, double smoothing_window = 0.2);

// Every run of results.csv (columns run, diameter, density_ratio, v0),
// reading sweep_dir/runs/<run>/track.csv.
PenetrationDynamics analyse_penetration(const CsvTable& results, const std::filesystem::path& sweep_dir,
                                        double smoothing_window = 0.2);

// dir/deceleration.{png,...}: smoothed −s̈ against t, one curve per run;
// dir/stopping.{png,...}: stopping time and plateau deceleration against v0
// (two panels); dir/penetration_dynamics.json. Returns a summary.
std::string deceleration_figure(const CsvTable& results, const std::filesystem::path& dir);
std::string deceleration_figure(const PenetrationDynamics& analysis, const std::filesystem::path& dir);

// ---- d0 at v0 = 0: linear in D_b at each ρ_b/ρ_g? --------------------------

struct ZeroVelocity {
  std::string source;  // the results.csv read, for messages
  // The rows with v0 = 0 (H and scaled_energy unused; series: index into lines).
  std::vector<DepthRun> runs;
  std::size_t n_rows = 0;  // every row of results.csv
  std::size_t n_fitted = 0, n_not_at_rest = 0, n_nonpositive_depth = 0;  // of `runs`
  std::vector<ZeroVelocityLine> lines;  // one per density ratio, sorted
  // log(d0/D_b) = log k + β log(ρ_b/ρ_g) over the fitted runs (NaN with one
  // density ratio) ...
  LineFit power_law;
  double beta = LineFit::nan, beta_stderr = LineFit::nan, k = LineFit::nan;
  // ... and over the densities' slopes c(ρ), one point each, so a density
  // with many runs weighs no more than one with few.
  LineFit power_law_of_slopes;
};

// Reads diameter, density_ratio, v0, depth and at_rest by name; throws
// CsvError naming the file and column, or the line of a bad number.
ZeroVelocity analyse_zero_velocity(const CsvTable& results);

// dir/zero_velocity.{png,svg,gp,dat}: (a) d0 against D_b with one line
// through the origin per density ratio, (b) d0/D_b against ρ_b/ρ_g on log–log
// axes with the power-law fit and the reference slopes 2/3 (2D, Eq. 9) and
// 1/2 (3D, Eq. 8) (left out with a single density ratio); writes
// dir/zero_velocity_fit.json. Only rows with v0 = 0; not at rest: hollow and
// left out of the fits. Returns a one-paragraph summary. Throws CsvError (bad
// results.csv) or render::RenderError (no v0 = 0 run with d > 0, gnuplot
// failure, unwritable dir).
std::string zero_velocity_figure(const CsvTable& results, const std::filesystem::path& dir);
std::string zero_velocity_figure(const ZeroVelocity& analysis, const std::filesystem::path& dir);

// Shared by the figures.
namespace detail {
std::string series_label(double diameter, double density_ratio);  // "D_b = 30, ρ_b/ρ_g = 1"
// Filled and hollow gnuplot point types for series i: one shape per series,
// filled at rest, hollow still moving.
std::pair<int, int> marker_types(std::size_t i);
// The legend entry that explains hollow markers (runs not at rest).
render::Series hollow_marker_key();
// "0.392 ± 0.015": as many decimals as the error's first two digits need.
std::string value_with_error(double v, double err);
JsonObject line_fit_json(const LineFit& f);
// One ZeroVelocityLine, as both depth_scaling_fit.json and zero_velocity_fit.json write it (an element of json_array).
JsonObject zero_velocity_line_json(const ZeroVelocityLine& z);
// Raises c.ymax until no marker, series line or fit line lies under a legend
// in the plot's top left (or top right) corner, the legend's size estimated
// from its labels and c.font_size. c.xmin, c.xmax, c.ymin and c.ymax must be
// set (otherwise nothing changes). panel_w × panel_h: the chart's panel in
// pixels (the plot area inside it is estimated from the font size and title).
void raise_above_legend(render::LineChart& c, bool left, double panel_w, double panel_h);
// A JSON array of objects, laid out for JsonObject::add_json at the top level.
std::string json_array(const std::vector<JsonObject>& objects);
}  // namespace detail

}  // namespace crater::cli
