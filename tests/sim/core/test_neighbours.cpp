// The cell/Verlet lists against a brute-force O(N²) search, on random
// polydisperse configurations with one disk of diameter 50, fixed grains, and
// particles straddling the periodic seam.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>

#include "sim/core/world.hpp"

using namespace crater::sim;

namespace {

using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;  // stable ids, a < b

double gap(const Particles& p, const Box& box, std::size_t i, std::size_t j) {
  const double dx = box.wrap_dx(p.x[i] - p.x[j]);
  const double dy = p.y[i] - p.y[j];
  return std::sqrt(dx * dx + dy * dy) - p.radius[i] - p.radius[j];
}

PairSet brute_force(const Particles& p, const Box& box, double max_gap) {
  PairSet out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (p.inv_mass[i] == 0.0 && p.inv_mass[j] == 0.0) continue;
      if (gap(p, box, i, j) < max_gap) out.insert(std::minmax(p.id[i], p.id[j]));
    }
  return out;
}

PairSet from_lists(const World& w, double max_gap, std::size_t* duplicates) {
  PairSet out;
  *duplicates = 0;
  const Particles& p = w.particles();
  for (const PairList* list : {&w.neighbours().grains(), &w.neighbours().large()})
    for (std::size_t r = 0; r < list->rows(); ++r)
      for (auto k = list->row_start[r]; k < list->row_start[r + 1]; ++k) {
        const auto i = list->row_particle[r], j = list->partner[k];
        if (gap(p, w.config().box, i, j) < max_gap &&
            !out.insert(std::minmax(p.id[i], p.id[j])).second)
          ++*duplicates;
      }
  return out;
}

World random_scene(unsigned seed, double width, bool sort) {
  WorldConfig cfg;
  cfg.box = Box{.periodic_x = true, .x_min = -7.0, .width = width};
  cfg.sort_every_builds = 0;
  World w(cfg);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(cfg.box.x_min, cfg.box.x_min + width), uy(0.0, 60.0),
      ud(0.9, 1.1), seam(-1.0, 1.0);
  w.add(Kind::Projectile, cfg.box.x_min + 0.5, 40.0, 25.0);  // straddles the seam itself
  for (int k = 0; k < 100; ++k) w.add(Kind::Fixed, cfg.box.x_min + k * width / 100, 0.0, 0.5);
  for (int k = 0; k < 1500; ++k) w.add(Kind::Grain, ux(rng), uy(rng), 0.5 * ud(rng));
  for (int k = 0; k < 100; ++k)  // a crowd within one diameter of the seam
    w.add(Kind::Grain, cfg.box.x_min + seam(rng), uy(rng), 0.5 * ud(rng));
  if (sort) w.sort_spatially();
  w.rebuild_neighbours();
  return w;
}

}  // namespace

TEST(Neighbours, ListsEqualBruteForceWithinTheSkin) {
  for (unsigned seed : {1u, 2u, 3u}) {
    for (double width : {100.0, 63.7}) {
      const World w = random_scene(seed, width, seed == 3u);
      const double skin = w.config().step.skin;
      std::size_t dup = 0;
      const PairSet listed = from_lists(w, skin, &dup);
      const PairSet truth = brute_force(w.particles(), w.config().box, skin);
      EXPECT_EQ(dup, 0u);
      EXPECT_EQ(listed, truth) << "seed " << seed << ", width " << width;
      // The big disk sees only cells under its footprint, yet all its partners.
      EXPECT_GT(w.neighbours().large().pairs(), 20u);
      // The grid is sized for grains, not for the ball.
      EXPECT_LT(w.neighbours().stats().cell_size, 1.6);
    }
  }
}

TEST(Neighbours, ContactsStayCompleteUntilHalfTheSkinIsUsed) {
  World w = random_scene(9u, 100.0, false);
  Particles& p = w.particles();
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
  const double step = 0.49 * 0.5 * w.config().step.skin;  // each particle moves just under skin/2
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.inv_mass[i] == 0.0) continue;
    const double a = angle(rng);
    p.x[i] = w.config().box.wrap_x(p.x[i] + step * std::cos(a));
    p.y[i] += step * std::sin(a);
  }
  std::size_t dup = 0;
  EXPECT_EQ(from_lists(w, 0.0, &dup), brute_force(p, w.config().box, 0.0));
}

TEST(Neighbours, SpringHistorySurvivesRebuildAndReordering) {
  World w = random_scene(5u, 100.0, false);
  // Mark every listed pair's spring with a value derived from its ids.
  auto tag = [](std::uint32_t a, std::uint32_t b) { return 1.0 + a * 1e-4 + b * 1e-9; };
  auto mark = [&](World& world) {
    const Particles& p = world.particles();
    for (PairList* l : {&world.neighbours().grains(), &world.neighbours().large()})
      for (std::size_t r = 0; r < l->rows(); ++r)
        for (auto k = l->row_start[r]; k < l->row_start[r + 1]; ++k) {
          const auto [a, b] = std::minmax(p.id[l->row_particle[r]], p.id[l->partner[k]]);
          l->history[k] = tag(a, b);
        }
  };
  mark(w);
  std::size_t pairs_before = w.neighbours().grains().pairs() + w.neighbours().large().pairs();
  w.sort_spatially();
  w.rebuild_neighbours();
  std::size_t checked = 0;
  const Particles& p = w.particles();
  for (const PairList* l : {&w.neighbours().grains(), &w.neighbours().large()})
    for (std::size_t r = 0; r < l->rows(); ++r)
      for (auto k = l->row_start[r]; k < l->row_start[r + 1]; ++k) {
        const auto [a, b] = std::minmax(p.id[l->row_particle[r]], p.id[l->partner[k]]);
        EXPECT_EQ(l->history[k], tag(a, b));
        ++checked;
      }
  EXPECT_EQ(checked, pairs_before);
}

// The law of a pair follows the kinds of its particles, never their size: a
// grain six times the median radius is still a grain (grain law), a ball of
// the same size takes the projectile law. Two disks pressed together by δ,
// at rest, with gravity off, feel exactly k_n δ.
TEST(Neighbours, ContactLawFollowsKindsNotSize) {
  for (const Kind big : {Kind::Grain, Kind::Projectile}) {
    WorldConfig cfg;
    cfg.box.width = 60.0;
    cfg.effects.gravity = false;
    cfg.material.projectile.kn = 10.0 * cfg.material.grain.kn;
    World w(cfg);
    for (int k = 0; k < 5; ++k) w.add(Kind::Grain, 40.0 + 2.0 * k, 20.0, 0.5);  // the median: small grains
    const double R = 3.0, delta = 1e-3;
    const auto b = w.add(big, 10.0, 10.0, R);
    const auto s = w.add(Kind::Grain, 10.0 + R + 0.5 - delta, 10.0, 0.5);
    w.evaluate_forces();
    const double kn = big == Kind::Projectile ? cfg.material.projectile.kn : cfg.material.grain.kn;
    EXPECT_NEAR(w.particles().fx[w.index_of(static_cast<std::uint32_t>(s))], kn * delta, 1e-9 * kn * delta)
        << (big == Kind::Projectile ? "ball" : "large grain");
    EXPECT_NEAR(w.particles().fx[w.index_of(static_cast<std::uint32_t>(b))], -kn * delta, 1e-9 * kn * delta);
  }
}
