#pragma once
// Katsuragi & Durian's force law for an intruder stopping in a granular bed
// (Nature Physics 3, 420, 2007): the bed's force on it is inertial drag plus
// a friction growing with depth,
//   m s̈ = m g − m ṡ²/d₁ − k s,
// s the depth and ṡ the speed downward. Per unit mass that is linear in
// the two unknowns a = 1/d₁ and κ = k/m:
//   s̈ − g = −a ṡ² − κ s,
// fitted here by least squares over a run's track (s, ṡ and s̈ from the
// total force at every sample), with the standard errors of the fit. The
// window runs from the release to the first sample where the ball has
// slowed below `slowest` of its release speed, before it comes to rest and
// the static force, not the law, holds it.
#include <cstddef>
#include <limits>
#include <vector>

#include "sim/protocols/impact.hpp"

namespace crater::figures {

struct ForceLawFit {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double d1 = nan, k_over_m = nan;          // d₁ [d_g], κ = k/m [g/d_g]
  double d1_stderr = nan, k_over_m_stderr = nan;
  double r2 = nan;                          // of s̈ − g against the law
  std::size_t n = 0;                        // samples fitted
  double t_end = nan;                       // where the window ended
  bool ok() const { return std::isfinite(d1) && std::isfinite(k_over_m); }
};

// g in the track's units (1 for crater's: lengths in d_g, times in sqrt(d_g/g)).
ForceLawFit fit_force_law(const std::vector<sim::TrackSample>& track, double g = 1.0, double slowest = 0.1);

// One (d₁, k/m) pair for several runs of one ball (each track in its own
// window): how well a single law describes every v0, as Katsuragi & Durian
// found it does. t_end is that of the last track.
ForceLawFit fit_force_law(const std::vector<const std::vector<sim::TrackSample>*>& tracks, double g = 1.0,
                          double slowest = 0.1);

}  // namespace crater::figures
