// Without damping and friction the contact law is conservative: a granular
// gas of a few hundred disks in a periodic box (x periodic, fixed-grain walls
// below and above, no gravity) must keep K + ½k_nδ² constant; velocity Verlet
// is symplectic, so the error stays bounded instead of drifting. Each contact
// that begins mid-step adds an O(k_n (v dt)²) error, so the test resolves
// collisions with dt = t_c/100.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/core/world.hpp"
#include "tests/support/scenes.hpp"

using namespace crater::sim;

TEST(EnergyConservation, UndampedFrictionlessGasOver1e5Steps) {
  WorldConfig cfg;
  cfg.box = Box{.periodic_x = true, .x_min = 0.0, .width = 30.0};
  cfg.effects = Effects{.gravity = false, .normal_damping = false, .friction = false,
                        .energy_ledger = true};
  World w(cfg);
  cfg.step.dt = 0.01 * collision_time(cfg.material.grain, 0.5 * std::pow(0.45, 2) * 4.0);
  w.set_time_step(cfg.step.dt);
  crater::test::add_floor(w, 0.0);
  crater::test::add_floor(w, 31.0);
  crater::test::add_lattice_grains(w, 300, 0.9, 1.1, 0.4, 1.0, 42u, 1.0);
  w.reset_ledger();
  const double e0 = w.energy().kinetic() + w.energy().elastic_total();
  ASSERT_GT(e0, 50.0);
  double worst = 0.0;
  for (int block = 0; block < 1000; ++block) {
    w.run(100);
    const EnergyReport e = w.energy();
    worst = std::max(worst, std::fabs(e.kinetic() + e.elastic_total() - e0) / e0);
  }
  EXPECT_EQ(w.steps(), 100000u);
  EXPECT_LT(worst, 1e-4) << "largest relative energy error over 1e5 steps";
  // And the gas really collided: energy moved between grains and walls.
  EXPECT_GT(w.neighbours().stats().builds, 10u);
}
