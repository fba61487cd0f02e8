#pragma once
// The benchmark scene of issue 2: a settled, dense bed of ~20,000 grains
// (diameters uniform in [0.9, 1.1]), periodic in x (width 100), a floor of
// fixed grains, the classic material (k_n = 2e5, k_t = 2/7 k_n, γ_n = 50,
// μ = 0.5) and dt = 1e-4. Prepared once per process, outside any timed loop.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "sim/protocols/bed_preparation.hpp"
#include "sim/protocols/impact.hpp"
#include "tests/scenes.hpp"

namespace crater::bench {

struct PreparedBed {
  sim::World world;
  double packing_fraction;
  double surface_height;
  double prepare_seconds;
};

inline sim::WorldConfig benchmark_config() {
  sim::WorldConfig cfg;
  cfg.box = sim::Box{.periodic_x = true, .x_min = 0.0, .width = 100.0};
  cfg.dt = 1.0e-4;
  cfg.effects = sim::Effects{.gravity = true, .normal_damping = true, .friction = true,
                             .tangential_damping = false, .energy_ledger = false};
  return cfg;  // material defaults are the benchmark material
}

inline double fastest(const sim::Particles& p) {
  double v2 = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.inv_mass[i] > 0.0) v2 = std::max(v2, p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
  return std::sqrt(v2);
}

inline PreparedBed prepare_dense_bed(int n_grains, double ball_diameter = 0.0) {
  const auto start = std::chrono::steady_clock::now();
  // Pour with the benchmark material itself on a coarser step (t_c/20), then
  // a background drag takes the kinetic energy out of the column, then it
  // relaxes without drag on the benchmark step.
  sim::WorldConfig pour = benchmark_config();
  pour.dt = 2.5e-4;
  sim::World world(pour);
  test::add_floor(world, 0.0);
  test::add_hex_grains(world, n_grains, 0.9, 1.1, 0.5, 2005u);
  world.sort_spatially();
  world.run(48000);  // 12 time units of free fall and collapse
  world.set_viscous_damping(2.0);
  world.run(12000);  // 3 time units of drag

  if (ball_diameter > 0.0) {
    const double R = 0.5 * ball_diameter;
    world.add(sim::Kind::Projectile, 50.0, sim::touching_height(world, 50.0, R), R);
    world.run(40000);  // 10 time units with drag: the ball settles, the heap beside it relaxes
  }
  world.set_viscous_damping(0.0);
  world.set_time_step(1.0e-4);
  // Free relaxation until the last grains thrown up by the pour have landed
  // and nothing moves faster than 0.05 (at most 10 time units).
  for (int chunk = 0; chunk < 20 && fastest(world.particles()) > 0.05; ++chunk) world.run(5000);
  // The same diagnostics a prepared bed reports (packing in the bulk slab,
  // surface, kinetic energy per grain).
  const sim::BedDiagnostics d = sim::measure_bed(world);
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "prepared bed: %d grains, ball %.0f, packing %.3f, surface %.1f, "
               "kinetic energy per grain %.2e, fastest %.2e, %.1f s\n",
               n_grains, ball_diameter, d.packing_bulk, d.surface_height, d.kinetic_per_grain,
               fastest(world.particles()), secs);
  return {world, d.packing_bulk, d.surface_height, secs};
}

// Each prepared scene is built once per process (benchmarks copy it).
inline const PreparedBed& cached_dense_bed(int n_grains, double ball_diameter = 0.0) {
  static std::map<std::pair<int, double>, std::unique_ptr<PreparedBed>> cache;
  auto& slot = cache[{n_grains, ball_diameter}];
  if (!slot) slot = std::make_unique<PreparedBed>(prepare_dense_bed(n_grains, ball_diameter));
  return *slot;
}

}  // namespace crater::bench
