#pragma once
// The analysis and charts drawn at the end of a sweep of impact runs, from
// the sweep's results.csv (one row per run, columns found by name) and each
// run's runs/<run>/track.csv:
//   - depth scaling, the paper's Fig. 4 (sweep_charts.cpp);
//   - penetration dynamics after Ciamarra et al. 2004, Eq. (3)
//     (penetration_charts.cpp).
// Units: d_g = 1, g = 1; speeds in sqrt(g d_g), times in sqrt(d_g/g).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/csv_table.hpp"
#include "cli/json_writer.hpp"
#include "cli/line_fit.hpp"
#include "model/poncelet.hpp"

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
  // The inset: d at v0 = 0 against D_b, d0 = slope D_b + intercept, pooled over densities.
  LineFit zero_velocity;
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
  double mean_deceleration = LineFit::nan, deceleration_std = LineFit::nan;
  std::vector<double> t, deceleration;  // −s̈ smoothed by a running mean, for the chart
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

// Shared by both figures.
namespace detail {
std::string series_label(double diameter, double density_ratio);  // "D_b = 30, ρ_b/ρ_g = 1"
// A JSON array of objects, laid out for JsonObject::add_json at the top level.
std::string json_array(const std::vector<JsonObject>& objects);
}  // namespace detail

}  // namespace crater::cli
