#pragma once
// Depth scaling, the paper's Fig. 4: the final depth d against Uehara et
// al.'s combination X = (ρ_b/ρ_g)^{3/2} D_b² H, which collapses the runs of
// different balls onto d ∝ X^ξ (paper: ξ close to 2/5), with the fitted ξ
// (least squares and a jackknife over balls), the v0 = 0 inset (d0 linear in
// D_b at each density, zero_velocity.hpp), and the generalized Poncelet
// model, Eq. (10), with A and B fitted to the same runs. From a sweep's
// results.csv (one row per run, columns found by name).
// Units: d_g = 1, g = 1; speeds in sqrt(g d_g).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "render/chart.hpp"
#include "sim/model/poncelet.hpp"
#include "workbench/figures/depth_run.hpp"
#include "workbench/figures/line_fit.hpp"
#include "workbench/figures/zero_velocity.hpp"
#include "workbench/files/csv_table.hpp"

namespace crater::figures {

struct DepthScaling {
  std::string source;  // the results.csv read, for messages
  std::vector<DepthRun> runs;
  std::vector<DepthSeries> series;  // sorted by D_b, then ρ_b/ρ_g
  std::vector<DepthPoint> points;   // the ensemble means the chart draws, ± their standard errors
  std::size_t n_fitted = 0, n_not_at_rest = 0, n_nonpositive_depth = 0;
  // log d = log prefactor + ξ log X over the fitted runs.
  LineFit log_fit;
  double xi = LineFit::nan, prefactor = LineFit::nan;
  double xi_stderr = LineFit::nan;            // OLS, assumes independent scatter
  double xi_jackknife_stderr = LineFit::nan;  // delete-one-block jackknife
  std::string jackknife_blocks;               // "series" (three or more) or "runs"
  // ξ's 95 % interval from a bootstrap over the fitted runs, resampled within
  // their ensemble points (ensemble.hpp) ...
  BootstrapInterval xi_ci;
  // ... and each series' own ξ (a line through that ball's runs alone) with its
  // interval, one per series (NaN estimate with fewer than two speeds).
  std::vector<BootstrapInterval> series_xi;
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
// files::CsvError naming the file and column, or the line of a bad number.
DepthScaling analyse_depth_scaling(const files::CsvTable& results);

// Fig. 4's main chart (without the inset), as depth_scaling.png draws it: the
// workbench draws the same data while a sweep fills in.
render::LineChart depth_scaling_chart(const DepthScaling& analysis);

// Fig. 4 as dir/depth_scaling.{png,svg,gp,dat} with the v0 = 0 inset, the
// ξ fit, reference slopes 1/3 and 2/5, and the 2D Poncelet model's curve for
// each series; writes dir/depth_scaling_fit.json. Returns a one-paragraph
// summary. Throws files::CsvError (bad results.csv) or render::RenderError (nothing
// plottable, gnuplot failure, unwritable dir).
std::string depth_scaling_figure(const files::CsvTable& results, const std::filesystem::path& dir);
// The same from an analysis already made (the Poncelet fits take seconds).
std::string depth_scaling_figure(const DepthScaling& analysis, const std::filesystem::path& dir);

}  // namespace crater::figures
