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

#include "scenes.hpp"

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

// Packing fraction of disks whose centres lie in a horizontal slab (bulk, away
// from floor and surface).
inline double slab_packing_fraction(const sim::Particles& p, double width, double y0, double y1) {
  double area = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sim::Kind::Grain && p.y[i] >= y0 && p.y[i] < y1)
      area += 3.141592653589793 * p.radius[i] * p.radius[i];
  return area / (width * (y1 - y0));
}

inline double surface_height(const sim::Particles& p, double x0, double x1) {
  // Mean of the highest grain top in 1-wide columns over [x0, x1).
  const int n = static_cast<int>(x1 - x0);
  std::vector<double> top(static_cast<std::size_t>(n), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != sim::Kind::Grain || p.x[i] < x0 || p.x[i] >= x1) continue;
    auto c = static_cast<std::size_t>(p.x[i] - x0);
    top[c] = std::max(top[c], p.y[i] + p.radius[i]);
  }
  double s = 0.0;
  for (double t : top) s += t;
  return s / n;
}

inline double fastest(const sim::Particles& p) {
  double v2 = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.inv_mass[i] > 0.0) v2 = std::max(v2, p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
  return std::sqrt(v2);
}

// Height at which a disk of radius R centred at x just touches the grains
// below it (its lowest point then rests on the local surface).
inline double touching_height(const sim::Particles& p, double width, double x, double R) {
  double y = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    double dx = p.x[i] - x;
    dx -= width * std::round(dx / width);
    const double reach = R + p.radius[i];
    if (std::fabs(dx) < reach) y = std::max(y, p.y[i] + std::sqrt(reach * reach - dx * dx));
  }
  return y;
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
    world.add(sim::Kind::Projectile, 50.0, touching_height(world.particles(), 100.0, 50.0, R), R);
    world.run(40000);  // 10 time units with drag: the ball settles, the heap beside it relaxes
  }
  world.set_viscous_damping(0.0);
  world.set_time_step(1.0e-4);
  // Free relaxation until the last grains thrown up by the pour have landed
  // and nothing moves faster than 0.05 (at most 10 time units).
  for (int chunk = 0; chunk < 20 && fastest(world.particles()) > 0.05; ++chunk) world.run(5000);
  double kinetic = 0.0, vmax = 0.0;
  const sim::Particles& p = world.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    kinetic += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
    vmax = std::max(vmax, std::hypot(p.vx[i], p.vy[i]));
  }
  const double h = surface_height(world.particles(), 0.0, 100.0);
  const double phi = slab_packing_fraction(world.particles(), 100.0, 20.0, h - 20.0);
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "prepared bed: %d grains, ball %.0f, packing %.3f, surface %.1f, "
               "kinetic energy per grain %.2e, fastest %.2e, %.1f s\n",
               n_grains, ball_diameter, phi, h, kinetic / static_cast<double>(p.size()), vmax, secs);
  return {world, phi, h, secs};
}

// Each prepared scene is built once per process (benchmarks copy it).
inline const PreparedBed& cached_dense_bed(int n_grains, double ball_diameter = 0.0) {
  static std::map<std::pair<int, double>, std::unique_ptr<PreparedBed>> cache;
  auto& slot = cache[{n_grains, ball_diameter}];
  if (!slot) slot = std::make_unique<PreparedBed>(prepare_dense_bed(n_grains, ball_diameter));
  return *slot;
}

}  // namespace crater::bench
