#pragma once
// One impact run of a sweep as the depth figures see it: a row of the
// sweep's results.csv (read by column name), shared by Fig. 4
// (depth_scaling.hpp) and the zero-velocity drops (zero_velocity.hpp).
// Units: d_g = 1, g = 1; speeds in sqrt(g d_g).
#include <cstddef>

namespace crater::figures {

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

}  // namespace crater::figures
