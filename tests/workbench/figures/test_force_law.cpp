// The fit of Katsuragi & Durian's force law, m s̈ = m g − m ṡ²/d₁ − k s, to
// a track: a ball stopped by exactly that law is fitted back to its d₁ and
// k/m, and with noise on s̈ (DEM's deceleration is noisy) the fit stays
// within its stated errors.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "workbench/figures/force_law.hpp"

namespace {

using crater::figures::fit_force_law;
using crater::sim::TrackSample;

// s̈ = g − ṡ²/d1 − κ s from s = 0, ṡ = v0, by RK4 at step h, sampled every
// `every` steps, until the ball stops.
std::vector<TrackSample> stopped_by_the_law(double v0, double d1, double kappa, double g = 1.0) {
  const auto accel = [&](double s, double v) { return g - v * v / d1 - kappa * s; };
  std::vector<TrackSample> track;
  double s = 0.0, v = v0, t = 0.0;
  const double h = 1e-4;
  for (int step = 0; v > 0.0 && step < 2000000; ++step) {
    if (step % 100 == 0) track.push_back({t, s, v, accel(s, v)});
    const double k1s = v, k1v = accel(s, v);
    const double k2s = v + 0.5 * h * k1v, k2v = accel(s + 0.5 * h * k1s, v + 0.5 * h * k1v);
    const double k3s = v + 0.5 * h * k2v, k3v = accel(s + 0.5 * h * k2s, v + 0.5 * h * k2v);
    const double k4s = v + h * k3v, k4v = accel(s + h * k3s, v + h * k3v);
    s += h / 6 * (k1s + 2 * k2s + 2 * k3s + k4s);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    t += h;
  }
  return track;
}

}  // namespace

TEST(ForceLaw, ABallStoppedByTheLawIsFittedBackToItsDragLengthAndFriction) {
  for (const auto& [v0, d1, kappa] : {std::tuple{13.85, 12.0, 0.8}, {5.0, 30.0, 0.25}, {9.0, 4.0, 2.0}}) {
    const auto track = stopped_by_the_law(v0, d1, kappa);
    const auto f = fit_force_law(track);
    ASSERT_TRUE(f.ok());
    EXPECT_NEAR(f.d1, d1, 1e-8 * d1) << v0;
    EXPECT_NEAR(f.k_over_m, kappa, 1e-8 * kappa) << v0;
    EXPECT_GT(f.r2, 1.0 - 1e-12);
    EXPECT_GT(f.n, 20u);
    // The window ends where the ball has slowed to a tenth of its release speed.
    ASSERT_LT(f.n, track.size());
    EXPECT_GT(track[f.n - 1].s_dot, 0.1 * v0);
    EXPECT_LE(track[f.n].s_dot, 0.1 * v0);
  }
}

// With s̈ noisy (Gaussian, half the deceleration's scale, as a DEM track's
// is), the fitted values sit within three of their standard errors of the
// truth, and the errors shrink as the samples grow.
TEST(ForceLaw, WithNoiseTheFitStaysWithinItsStatedErrors) {
  const double v0 = 10.0, d1 = 15.0, kappa = 0.5;
  auto track = stopped_by_the_law(v0, d1, kappa);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 2.0);
  for (auto& s : track) s.s_ddot += noise(rng);
  const auto f = fit_force_law(track);
  ASSERT_TRUE(f.ok());
  EXPECT_LT(std::fabs(f.d1 - d1), 3.0 * f.d1_stderr);
  EXPECT_LT(std::fabs(f.k_over_m - kappa), 3.0 * f.k_over_m_stderr);
  EXPECT_LT(f.d1_stderr, 0.2 * d1);  // informative, not merely wide
}

// One pair for several v0: runs of one law pool to that law exactly; runs
// of two laws pool to neither, and the pooled fit says so by its R².
TEST(ForceLaw, OnePairForEveryV0RecoversACommonLawAndFlagsTwo) {
  const auto a = stopped_by_the_law(6.0, 12.0, 0.8), b = stopped_by_the_law(14.0, 12.0, 0.8);
  using Tracks = std::vector<const std::vector<TrackSample>*>;
  const auto same = fit_force_law(Tracks{&a, &b});
  ASSERT_TRUE(same.ok());
  EXPECT_NEAR(same.d1, 12.0, 1e-8 * 12.0);
  EXPECT_NEAR(same.k_over_m, 0.8, 1e-8 * 0.8);
  EXPECT_EQ(same.n, fit_force_law(a).n + fit_force_law(b).n);
  const auto c = stopped_by_the_law(14.0, 30.0, 0.2);
  const auto mixed = fit_force_law(Tracks{&a, &c});
  ASSERT_TRUE(mixed.ok());
  EXPECT_LT(mixed.r2, 0.99);
  EXPECT_GT(mixed.d1, 12.0);
  EXPECT_LT(mixed.d1, 30.0);
}
