#pragma once
// One impact run of a sweep as the depth figures see it: a row of the
// sweep's results.csv (read by column name), shared by Fig. 4
// (depth_scaling.hpp) and the zero-velocity drops (zero_velocity.hpp).
// Units: d_g = 1, g = 1; speeds in sqrt(g d_g).
#include <cstddef>
#include <string>
#include <vector>

#include "workbench/figures/ensemble.hpp"
#include "workbench/files/csv_table.hpp"

namespace crater::figures {

struct DepthRun {
  double diameter = 0, density_ratio = 0, v0 = 0;  // D_b [d_g], ρ_b/ρ_g, release speed
  double depth = 0, H = 0;                         // d and H = d + v0²/2 [d_g]
  double scaled_energy = 0;                        // X = (ρ_b/ρ_g)^{3/2} D_b² H (Uehara et al. 2003)
  bool at_rest = true;
  std::size_t series = 0;  // index into DepthScaling::series
  std::size_t point = 0;   // its ensemble point (ensemble.hpp): the runs that differ only in where the ball lands
  // In the fits: at rest with d > 0. Runs still moving at max_time have not
  // found their final depth; d ≤ 0 has no logarithm.
  bool fitted() const { return at_rest && depth > 0.0; }
};

// One ensemble point: the runs of one ball at one speed, as the charts draw
// it, its mean with the standard error as a bar; hollow unless every run is at rest.
struct DepthPoint {
  std::size_t series = 0;
  double diameter = 0, density_ratio = 0, v0 = 0;
  std::size_t n = 0, n_at_rest = 0;  // its runs with d > 0, and those at rest
  EnsembleStat depth, H, scaled_energy;  // over its runs with d > 0
  bool at_rest() const { return n > 0 && n_at_rest == n; }
};

// Row `row` of a results.csv (diameter, density_ratio, v0, depth, H, at_rest
// by name; X from them) as a run of ensemble point `point`. Throws
// files::CsvError naming the line of a bad number or a non-positive ball.
DepthRun depth_run_of(const files::CsvTable& results, std::size_t row, std::size_t point);

// "title: means of 3 runs ± standard error" for a chart of these points.
std::string ensemble_title(const std::string& title, const std::vector<DepthPoint>& points);

// The ensemble points of `runs` (their `point` fields), in order of first appearance.
std::vector<DepthPoint> depth_points(const std::vector<DepthRun>& runs);
// The runs `keep` accepts, grouped by ensemble point, in coordinates `xy`: what bootstrap() resamples.
template <class Keep, class XY>
RunGroups run_groups(const std::vector<DepthRun>& runs, Keep keep, XY xy) {
  RunGroups g;
  for (const DepthRun& r : runs) {
    if (!keep(r)) continue;
    if (r.point >= g.size()) g.resize(r.point + 1);
    g[r.point].push_back(xy(r));
  }
  return g;
}

struct DepthSeries {
  double diameter = 0, density_ratio = 0;  // one marker type per distinct pair, as in Fig. 4
};

}  // namespace crater::figures
