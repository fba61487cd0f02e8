// The pressure and shear colour modes: each grain carries the coarse-grained
// stress at its centre. On the quick bed at rest the pressure is lithostatic:
// it grows with depth, and lies between half and all of the weight above per
// unit width (P = (σ_xx + σ_yy)/2 with σ_yy that weight and 0 < σ_xx ≤ σ_yy
// in a bed at rest under gravity).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/colouring.hpp"
#include "tests/support/scenes.hpp"

namespace {

using crater::render::ColourMode;
using crater::render::make_colour_context;
using crater::sim::Kind;

}  // namespace

TEST(FieldColours, PressureGrowsWithDepthAndCarriesTheWeightAbove) {
  const crater::sim::World w = crater::test::settled_committed_bed("quick_bed");
  const crater::sim::Particles& p = w.particles();
  const auto ctx = make_colour_context(w, ColourMode::Pressure);
  ASSERT_EQ(ctx.values.size(), p.size());
  double top = -1e300, bottom = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Grain) top = std::max(top, p.y[i]), bottom = std::min(bottom, p.y[i]);
  const double width = w.config().box.width, g = w.config().gravity;
  // Thirds of the bed by height: mean pressure, and the weight above the
  // third's middle per unit width.
  double pressure[3], lithostatic[3];
  for (int third = 0; third < 3; ++third) {
    const double lo = bottom + (top - bottom) * third / 3.0, hi = bottom + (top - bottom) * (third + 1) / 3.0;
    const double mid = 0.5 * (lo + hi);
    double sum = 0.0, weight = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != Kind::Grain) continue;
      if (p.y[i] > lo && p.y[i] < hi) sum += ctx.values[i], ++n;
      if (p.y[i] > mid) weight += p.mass[i] * g;
    }
    ASSERT_GT(n, 10);
    pressure[third] = sum / n;
    lithostatic[third] = weight / width;
  }
  EXPECT_GT(pressure[0], pressure[1]);
  EXPECT_GT(pressure[1], pressure[2]);
  // Below the surface layer (where the kernel reaches past the grains into the air).
  for (int third = 0; third < 2; ++third) {
    EXPECT_GT(pressure[third], 0.5 * lithostatic[third]) << third;
    EXPECT_LT(pressure[third], 1.05 * lithostatic[third]) << third;
  }
  EXPECT_GT(ctx.value_max, 0.0);
}
