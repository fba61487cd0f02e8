// The generalized Poncelet model, Eq. (10) of the paper, against its own
// closed forms (Eqs. 8–9 for B = 0), its exact D_b scaling at v0 = 0, and a
// fit that must recover known A and B.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/model/poncelet.hpp"

using namespace crater::sim;

namespace {
PonceletParams params(ResistanceShape shape, double A, double B, double density_ratio) {
  PonceletParams p;
  p.shape = shape;
  p.A = A;
  p.B = B;
  p.density_ratio = density_ratio;
  return p;
}
}  // namespace

TEST(Poncelet, StaticDepthSatisfiesEquations8And9) {
  // Scaled: (ρ_g/ρ_b) A ∫₀ˣ f = H/D_b = x + v0²/2, on either branch of f.
  for (double ratio : {1.0, 3.0, 10.0}) {
    for (double v0 : {0.0, 0.5, 2.0, 6.0}) {
      const PonceletParams p3 = params(ResistanceShape::ThreeD, 100.0, 0.0, ratio);
      const double x3 = static_depth(p3, v0), h3 = x3 + 0.5 * v0 * v0, r3 = 100.0 / ratio;
      if (x3 < 0.5)
        EXPECT_NEAR(r3 * x3 * x3 * x3 / 3.0, h3, 1e-9 * h3 + 1e-12);  // Eq. (8), d ≪ D_b
      else
        EXPECT_NEAR(r3 * (0.125 / 3.0 + 0.25 * (x3 - 0.5)), h3, 1e-9 * h3);  // Eq. (8), d ≫ D_b
      const PonceletParams p2 = params(ResistanceShape::TwoD, 100.0, 0.0, ratio);
      const double x2 = static_depth(p2, v0), h2 = x2 + 0.5 * v0 * v0;
      if (x2 < 0.5)
        EXPECT_NEAR(r3 * 0.4 * std::pow(x2, 2.5), h2, 1e-9 * h2 + 1e-12);  // Eq. (9), first branch
      else
        EXPECT_NEAR(r3 * (0.4 * std::pow(0.5, 2.5) + std::pow(0.5, 1.5) * (x2 - 0.5)), h2, 1e-9 * h2);
    }
  }
}

TEST(Poncelet, IntegratorReproducesClosedFormWithinHalfPercent) {
  for (ResistanceShape shape : {ResistanceShape::ThreeD, ResistanceShape::TwoD})
    for (double ratio : {1.0, 3.0, 10.0})
      for (double v0 : {0.0, 0.3, 1.0, 3.0, 8.0}) {
        const PonceletParams p = params(shape, 100.0, 0.0, ratio);
        const PonceletStop stop = integrate_poncelet(p, v0);
        ASSERT_TRUE(stop.stopped);
        const double exact = static_depth(p, v0);
        EXPECT_NEAR(stop.depth, exact, 0.005 * exact)
            << (shape == ResistanceShape::ThreeD ? "3D" : "2D") << " ratio " << ratio << " v0 " << v0;
      }
}

TEST(Poncelet, ZeroVelocityDepthIsExactlyProportionalToDiameter) {
  const PonceletParams p = params(ResistanceShape::TwoD, 100.0, 1.0, 2.0);
  const double ratio10 = poncelet_depth(p, 10.0, 0.0) / 10.0;
  for (double D : {20.0, 30.0, 50.0}) EXPECT_EQ(poncelet_depth(p, D, 0.0) / D, ratio10);
  EXPECT_GT(ratio10, 0.0);
}

TEST(Poncelet, DynamicFrictionMakesShallowerCraters) {
  const PonceletParams still = params(ResistanceShape::ThreeD, 100.0, 0.0, 3.0);
  const PonceletParams drag = params(ResistanceShape::ThreeD, 100.0, 1.0, 3.0);
  EXPECT_LT(integrate_poncelet(drag, 5.0).depth, integrate_poncelet(still, 5.0).depth);
}

// Local slope dlog d / dlog H of the 3D model between two release speeds.
double slope(const PonceletParams& p, double v_a, double v_b) {
  const double xa = integrate_poncelet(p, v_a).depth, xb = integrate_poncelet(p, v_b).depth;
  return std::log(xb / xa) / std::log((xb + 0.5 * v_b * v_b) / (xa + 0.5 * v_a * v_a));
}

TEST(Poncelet, Fig3RegimesIn3D) {
  // Without dynamic friction, shallow craters follow Eq. (8): d ∝ H^{1/3}.
  EXPECT_NEAR(slope(params(ResistanceShape::ThreeD, 100.0, 0.0, 1.0), 0.3, 1.0), 1.0 / 3.0, 1e-3);
  // B = 1 lowers it a little (the drag takes a share that grows with v0).
  const double light = slope(params(ResistanceShape::ThreeD, 100.0, 1.0, 1.0), 0.3, 1.0);
  EXPECT_GT(light, 0.25);
  EXPECT_LT(light, 1.0 / 3.0);
  // A heavy ball (ρ_g/ρ_b = 0.1) leaves the H^{1/3} regime for the steeper
  // transition towards d ∝ H once it is deeper than half a diameter (Fig. 3c).
  EXPECT_GT(slope(params(ResistanceShape::ThreeD, 100.0, 1.0, 10.0), 1.0, 3.0), 0.6);
}

TEST(Poncelet, FitRecoversKnownAAndB) {
  const PonceletParams truth = params(ResistanceShape::ThreeD, 100.0, 1.0, 1.0);
  std::vector<PonceletSample> data;
  for (double ratio : {1.0, 3.0, 10.0})
    for (double v0 : {0.0, 1.0, 2.0, 4.0, 8.0}) {
      PonceletParams p = truth;
      p.density_ratio = ratio;
      data.push_back({ratio, v0, integrate_poncelet(p, v0, 1e-3).depth});
    }
  PonceletParams guess;
  guess.A = 40.0;
  guess.B = 0.3;
  const PonceletFit fit = fit_poncelet(data, ResistanceShape::ThreeD, guess);
  EXPECT_TRUE(fit.converged);
  EXPECT_NEAR(fit.A, 100.0, 1.0);
  EXPECT_NEAR(fit.B, 1.0, 0.01);
  EXPECT_LT(fit.rms, 1e-6);
}
