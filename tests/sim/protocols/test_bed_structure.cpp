// Bed structure (sim/protocols/bed_structure.hpp) on scenes whose
// answer is known: a hexagonal patch of touching disks has |ψ6| = 1, six
// contacts and the packing π/(2√3); a random packing is not crystalline; a
// hole cut into a packing is found as the largest void, where it was cut and
// as wide as it was cut.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "sim/core/parallel/thread_pool.hpp"
#include "sim/protocols/bed_structure.hpp"
#include "tests/support/scenes.hpp"

using namespace crater::sim;

namespace {

// A triangular lattice of unit disks at pitch `pitch` filling a periodic box
// 30 wide from y = 0 up to `rows` rows, each disk displaced by up to `jitter`.
Particles hex_patch(int rows, double pitch, double jitter, unsigned seed, Box& box) {
  box = Box{.periodic_x = true, .x_min = 0.0, .width = 30.0 * pitch};
  Particles p;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < 30; ++c)
      p.add(Kind::Grain, box.wrap_x((c + 0.5 + 0.5 * (r % 2)) * pitch + jitter * unit(rng)),
            0.5 + r * pitch * std::sqrt(3.0) / 2.0 + jitter * unit(rng), 0.5);
  return p;
}

bool interior(const Particles& p, std::size_t i, double y_lo, double y_hi) { return p.y[i] > y_lo && p.y[i] < y_hi; }

}  // namespace

TEST(BedStructure, HexagonalPatchHasPerfectOrderSixContactsAndDensestPacking) {
  Box box;
  const Particles p = hex_patch(20, 0.999, 0.0, 1, box);  // touching, overlap 0.001
  const GrainStructure g = grain_structure(p, box);
  int checked = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!interior(p, i, 6.0, 11.0)) continue;  // 3 kernel widths from the patch's edges
    ++checked;
    EXPECT_NEAR(g.psi6[i], 1.0, 1e-9) << i;
    EXPECT_EQ(g.contacts[i], 6) << i;
    EXPECT_NEAR(g.overlap[i], 0.001, 1e-9) << i;
    // π/(2√3) over the area per disk at this pitch; the Gaussian sum of a
    // lattice equals its mean density to far better than 0.5 % at w = 1.5 pitch.
    const double dense = std::numbers::pi * 0.25 / (0.999 * 0.999 * std::sqrt(3.0) / 2.0);
    EXPECT_NEAR(g.local_packing[i], dense, 0.005 * dense) << i;
  }
  EXPECT_GT(checked, 100);
  const StructureDiagnostics d = structure_diagnostics(p, box, g);
  EXPECT_GT(d.crystalline_fraction, 0.9);
  EXPECT_FALSE(d.warnings.empty()) << "a crystallised bed is flagged";
}

TEST(BedStructure, RandomPackingIsNotCrystalline) {
  // A 50:50 mixture of diameters 1 and 1.4 (the usual 2D glass former: it
  // cannot crystallise into one lattice) poured on a floor and settled.
  WorldConfig cfg;
  cfg.box.width = 30.0;
  cfg.step.dt = 2.5e-4;
  World w(cfg);
  crater::test::add_floor(w, 0.0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int k = 0; k < 400; ++k) {
    const int row = k / 20, col = k % 20;
    const auto i = w.add(Kind::Grain, (col + 0.5) * 1.5, 1.5 + row * 1.5, k % 2 == 0 ? 0.5 : 0.7);
    w.particles().vx[i] = unit(rng), w.particles().vy[i] = unit(rng);
  }
  w.run(40000);  // 10 time units: poured and nearly at rest
  const GrainStructure g = grain_structure(w.particles(), w.config().box);
  const StructureDiagnostics d = structure_diagnostics(w.particles(), w.config().box, g);
  EXPECT_LT(d.crystalline_fraction, 0.10);
  EXPECT_LT(d.mean_psi6, 0.6);
}

// Shared out over threads, the structure is the same to the bit: local
// packing, |ψ6|, contacts, neighbours, overlaps and the crystalline flags
// (which read every grain's ψ6 partners) of a settled bed with a ball in it,
// on one, two and three threads, every loop shared out.
TEST(BedStructure, AnyThreadCountGivesTheSameBits) {
  World w = crater::test::committed_bed("quick_bed");
  w.add(Kind::Projectile, 15.0, 33.5, 3.0, 2.0);
  w.run(200);
  const std::size_t before = items_per_thread();
  set_items_per_thread(64);
  const GrainStructure one = grain_structure(w.particles(), w.config().box, 1);
  for (int threads : {2, 3}) {
    const GrainStructure many = grain_structure(w.particles(), w.config().box, threads);
    EXPECT_TRUE(one.local_packing == many.local_packing) << threads;
    EXPECT_TRUE(one.psi6 == many.psi6) << threads;
    EXPECT_TRUE(one.contacts == many.contacts) << threads;
    EXPECT_TRUE(one.neighbours == many.neighbours) << threads;
    EXPECT_TRUE(one.overlap == many.overlap) << threads;
    EXPECT_TRUE(one.crystalline == many.crystalline) << threads;
  }
  set_items_per_thread(before);
  std::size_t crystalline = 0;
  for (auto c : one.crystalline) crystalline += c;
  EXPECT_GT(crystalline, 10u) << "the flags that read the partner lists must be exercised";
}

TEST(BedStructure, HoleIsTheLargestVoidAtItsPlace) {
  Box box;
  Particles full = hex_patch(24, 1.0, 0.05, 2, box);
  // Cut a hole of radius 2.5 centred at (12, 10): every disk whose centre is
  // inside radius 2.5 + 0.5 goes, leaving an empty disk ~5 across.
  const double hx = 12.0, hy = 10.0;
  Particles p;
  for (std::size_t i = 0; i < full.size(); ++i) {
    const double dx = full.x[i] - hx, dy = full.y[i] - hy;
    if (dx * dx + dy * dy < 3.0 * 3.0) continue;
    p.add(Kind::Grain, full.x[i], full.y[i], full.radius[i]);
  }
  const Void v = largest_void(p, box, 2.0, 18.0);
  EXPECT_NEAR(v.x, hx, 1.0);
  EXPECT_NEAR(v.y, hy, 1.0);
  // The empty disk reaches the nearest remaining edges: centres at >= 3, so
  // its diameter is 2·(3 − 0.5) = 5 up to the lattice's jitter and spacing.
  EXPECT_GT(v.diameter, 4.8);
  EXPECT_LT(v.diameter, 6.0);
  const Void intact = largest_void(full, box, 2.0, 18.0);
  EXPECT_LT(intact.diameter, 0.5) << "an intact lattice has only its small pores";
}
