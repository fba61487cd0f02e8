// The same input run twice gives bit-identical state (including spatial
// reordering, rebuilds and the ledger), and a run interrupted by a bed file
// (write, read back, resume in a fresh World) continues bit for bit as if
// it had never stopped.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "sim/core/world.hpp"
#include "sim/io/bed_file.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/scratch_folder.hpp"
#include "tests/support/same_bits.hpp"

using namespace crater::sim;

namespace {

using crater::test::same_bits;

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

}  // namespace

namespace {
// A small damped, frictional pile settling onto a floor: contacts open and
// close, springs are loaded and truncated, the lists are rebuilt and the
// particles reordered (every 3 builds) in both halves of the run.
WorldConfig settling_config() {
  WorldConfig cfg;
  cfg.box = Box{.periodic_x = true, .x_min = 0.0, .width = 15.0};
  cfg.sort_every_builds = 3;
  return cfg;
}

World settling_pile() {
  World w(settling_config());
  crater::test::add_floor(w, 0.0);
  crater::test::add_lattice_grains(w, 150, 0.9, 1.1, 0.05, 0.8, 13u);
  return w;
}

void expect_same_world(const World& a, const World& b) {
  const WorldState s = a.state(), t = b.state();
  const Particles& p = s.particles;
  const Particles& q = t.particles;
  EXPECT_TRUE(same_bits(p.id, q.id));
  EXPECT_TRUE(same_bits(p.x, q.x));
  EXPECT_TRUE(same_bits(p.y, q.y));
  EXPECT_TRUE(same_bits(p.vx, q.vx));
  EXPECT_TRUE(same_bits(p.vy, q.vy));
  EXPECT_TRUE(same_bits(p.omega, q.omega));
  EXPECT_TRUE(same_bits(p.theta, q.theta));
  ASSERT_EQ(s.springs.size(), t.springs.size());
  for (std::size_t k = 0; k < s.springs.size(); ++k) {
    EXPECT_EQ(s.springs[k].id_a, t.springs[k].id_a);
    EXPECT_EQ(s.springs[k].id_b, t.springs[k].id_b);
    EXPECT_EQ(std::memcmp(&s.springs[k].xi, &t.springs[k].xi, sizeof(double)), 0) << "spring " << k;
  }
  EXPECT_EQ(s.steps, t.steps);
}
}  // namespace

TEST(Determinism, TwoRunsAreBitIdentical) {
  const World a = run_once();
  const World b = run_once();
  EXPECT_GT(a.neighbours().stats().builds, 3u);  // reordering really happened
  expect_same_world(a, b);
  EXPECT_TRUE(same_bits(a.neighbours().grains().history, b.neighbours().grains().history));
  const EnergyReport ea = a.energy(), eb = b.energy();
  EXPECT_EQ(std::memcmp(&ea, &eb, sizeof ea), 0);
}


// A checkpoint is only a checkpoint if continuing from it is the same run:
// N steps, a bed file, a fresh World resumed from it and N more steps must
// equal 2N steps straight, bit for bit. Two things made it differ: restore()
// re-evaluates the forces from full-step velocities (the run had them from
// half-step ones; resume() keeps the stored forces), and the neighbour lists'
// clock (where they were last built, the builds since the last reordering)
// was not in the state, so the resumed run reordered its particles, and
// summed its forces in another order, at other steps (the state and the bed
// file now carry it). Leaving out any of the three (stored forces, the
// lists' positions, the sort count) fails this test.
TEST(Determinism, RestoredBedFileContinuesBitIdentically) {
  constexpr std::uint64_t kHalf = 12000;
  World straight = settling_pile();
  straight.run(kHalf);
  const auto dir = crater::test::fresh_test_folder(std::filesystem::temp_directory_path(),
                                                   "crater_determinism_");
  const std::string file = (dir / "half.bed").string();
  const WorldState half = straight.state();
  ASSERT_GT(half.builds_since_sort, 0u) << "a checkpoint between two reorderings";
  write_bed_file(file, BedFile{half, straight.config().box, "", ""});
  const std::uint64_t builds_at_half = straight.neighbours().stats().builds;
  const std::vector<std::uint32_t> order_at_half = straight.particles().id;
  straight.run(kHalf);
  ASSERT_GT(straight.neighbours().stats().builds, builds_at_half + 4) << "lists rebuilt";
  ASSERT_NE(straight.particles().id, order_at_half) << "particles reordered after the checkpoint";
  ASSERT_GT(straight.state().springs.size(), 10u) << "tangential springs active";

  World resumed(settling_config());
  resumed.resume(read_bed_file(file).state);
  resumed.run(kHalf);
  expect_same_world(straight, resumed);
  crater::test::drop_test_folder(dir);
}
