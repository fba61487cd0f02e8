#include "workbench/figures/force_law.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace crater::figures {

namespace {
// The samples of `track` from the release while the ball is faster than
// `slowest` of its release speed.
std::size_t window(const std::vector<sim::TrackSample>& track, double slowest) {
  if (track.empty()) return 0;
  const double v0 = track.front().s_dot;
  std::size_t n = 0;
  while (n < track.size() && track[n].s_dot > slowest * v0) ++n;
  return n;
}
}  // namespace

ForceLawFit fit_force_law(const std::vector<sim::TrackSample>& track, double g, double slowest) {
  return fit_force_law(std::vector<const std::vector<sim::TrackSample>*>{&track}, g, slowest);
}

ForceLawFit fit_force_law(const std::vector<const std::vector<sim::TrackSample>*>& tracks, double g,
                          double slowest) {
  ForceLawFit f;
  std::vector<const sim::TrackSample*> samples;
  for (const auto* track : tracks) {
    const std::size_t n = window(*track, slowest);
    for (std::size_t i = 0; i < n; ++i) samples.push_back(&(*track)[i]);
    if (n > 0) f.t_end = (*track)[n - 1].t;
  }
  const std::size_t n = samples.size();
  if (n < 3) return f;
  // Columns −ṡ² and −s; the target s̈ − g.
  Eigen::MatrixXd A(static_cast<Eigen::Index>(n), 2);
  Eigen::VectorXd y(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    A(r, 0) = -samples[i]->s_dot * samples[i]->s_dot;
    A(r, 1) = -samples[i]->s;
    y(r) = samples[i]->s_ddot - g;
  }
  const Eigen::Vector2d x = A.colPivHouseholderQr().solve(y);
  const Eigen::VectorXd residual = y - A * x;
  const double ss_res = residual.squaredNorm();
  const double mean = y.mean();
  const double ss_tot = (y.array() - mean).square().sum();
  f.n = n;
  f.r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : 1.0;
  f.d1 = 1.0 / x(0);
  f.k_over_m = x(1);
  // Var(x) = σ² (AᵀA)⁻¹, σ² the residual variance over n − 2; d₁'s error by
  // propagation. The samples of a track are correlated, so these are lower bounds.
  const Eigen::Matrix2d cov = (ss_res / static_cast<double>(n - 2)) * (A.transpose() * A).inverse();
  f.d1_stderr = std::sqrt(cov(0, 0)) / (x(0) * x(0));
  f.k_over_m_stderr = std::sqrt(cov(1, 1));
  return f;
}

}  // namespace crater::figures
