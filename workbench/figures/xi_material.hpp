#pragma once
// How the grains' material sets the depth law: ξ of d ∝ X^ξ (Fig. 4's
// exponent, X = (ρ_b/ρ_g)^{3/2} D_b² H) against the grain friction μ (at one
// restitution) and against the restitution e (at one μ), with the paper's
// 2/5 and the 3D 1/3 (Uehara et al. 2003) as guides; d0/D_b of the v0 = 0
// drops against μ; and Uehara's d ∝ μ⁻¹: the depth at a fixed H, read off
// each ball's fitted power law d = A H^ξ, against 1/μ with a line through
// the origin. From a sweep's results.csv with the columns mu, gamma_n and
// restitution (result_row.hpp) besides Fig. 4's; runs are grouped by
// material (μ, γ_n) and ball (D_b, ρ_b/ρ_g). Every ξ and every d(H*) carries
// a 95 % bootstrap interval over the runs (ensemble.hpp).
// Units: d_g = 1, g = 1; speeds in sqrt(g d_g).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "workbench/figures/depth_run.hpp"
#include "workbench/figures/ensemble.hpp"
#include "workbench/files/csv_table.hpp"

namespace crater::figures {

// One ball on one material.
struct XiMaterialCell {
  std::size_t material = 0, ball = 0;  // indices into XiMaterial::materials, balls
  std::size_t n_runs = 0, n_fitted = 0;
  BootstrapInterval xi;          // slope of log d against log X (= log H for one ball) over its fitted runs
  EnsembleStat d0_over_diameter;  // at v0 = 0, over its runs at rest with d > 0
  BootstrapInterval depth_at_H;  // d at the ball's H* on that fitted power law
};

struct XiMaterialBall {
  double diameter = 0, density_ratio = 0;
  double H_star = 0;  // [d_g] the geometric mean of H over the ball's fitted runs of every material
  // d(H*) = c / μ through the origin over the friction series, c's bootstrap
  // interval (resampling the runs behind every d(H*)), and the worst
  // relative misfit of that line.
  BootstrapInterval uehara_c;
  double uehara_max_deviation = EnsembleStat::nan;
};

struct XiMaterialKind {
  double mu = 0, gamma_n = 0, restitution = EnsembleStat::nan;  // restitution NaN without the column
  BootstrapInterval xi;  // pooled over the balls
  bool in_friction_series = false, in_restitution_series = false;
};

struct XiMaterial {
  std::string source;
  std::vector<DepthRun> runs;
  std::vector<std::size_t> material_of_run, ball_of_run;
  std::vector<XiMaterialKind> materials;  // sorted by restitution (descending), then μ
  std::vector<XiMaterialBall> balls;      // sorted by D_b, then ρ_b/ρ_g
  std::vector<XiMaterialCell> cells;      // material-major: cells[m * balls.size() + b]
  // The friction series: the materials at the restitution most of them share
  // (the one with the most distinct μ); the restitution series: those at the
  // μ with the most distinct restitutions.
  double series_restitution = EnsembleStat::nan, series_mu = EnsembleStat::nan;
  const XiMaterialCell& cell(std::size_t m, std::size_t b) const { return cells[m * balls.size() + b]; }
};

// Reads diameter, density_ratio, v0, depth, H, at_rest, mu and gamma_n by
// name (restitution if present); throws files::CsvError naming the file and
// column, or the line of a bad number.
XiMaterial analyse_xi_material(const files::CsvTable& results);

// dir/xi_material.{png,svg,gp,dat} (four panels: ξ against μ, ξ against e,
// d0/D_b against μ, d(H*) against 1/μ), and the table
// dir/xi_material.csv and .md. Returns a one-paragraph summary. Throws
// render::RenderError if nothing can be plotted.
std::string xi_material_figure(const files::CsvTable& results, const std::filesystem::path& dir);
std::string xi_material_figure(const XiMaterial& analysis, const std::filesystem::path& dir);

}  // namespace crater::figures
