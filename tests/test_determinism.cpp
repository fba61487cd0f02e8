// The same input run twice gives bit-identical state (including spatial
// reordering, rebuilds and the ledger).
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "sim/core/world.hpp"
#include "tests/scenes.hpp"

using namespace crater::sim;

namespace {
World run_once() {
  WorldConfig cfg;
  cfg.box = Box{.periodic_x = true, .x_min = 0.0, .width = 30.0};
  cfg.effects.energy_ledger = true;
  cfg.sort_every_builds = 3;
  World w(cfg);
  crater::test::add_floor(w, 0.0);
  crater::test::add_lattice_grains(w, 600, 0.9, 1.1, 0.1, 0.5, 11u);
  w.add(Kind::Projectile, 15.0, 60.0, 5.0, 2.0 * kGrainDensity);
  w.reset_ledger();
  w.run(20000);
  return w;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}
}  // namespace

TEST(Determinism, TwoRunsAreBitIdentical) {
  const World a = run_once();
  const World b = run_once();
  const Particles& p = a.particles();
  const Particles& q = b.particles();
  EXPECT_GT(a.neighbours().stats().builds, 3u);  // reordering really happened
  EXPECT_TRUE(same_bits(p.id, q.id));
  EXPECT_TRUE(same_bits(p.x, q.x));
  EXPECT_TRUE(same_bits(p.y, q.y));
  EXPECT_TRUE(same_bits(p.vx, q.vx));
  EXPECT_TRUE(same_bits(p.vy, q.vy));
  EXPECT_TRUE(same_bits(p.omega, q.omega));
  EXPECT_TRUE(same_bits(p.theta, q.theta));
  EXPECT_TRUE(same_bits(a.neighbours().grains().history, b.neighbours().grains().history));
  const EnergyReport ea = a.energy(), eb = b.energy();
  EXPECT_EQ(std::memcmp(&ea, &eb, sizeof ea), 0);
}
