#pragma once
// The benchmark scene of issue 2: a settled, dense bed of ~20,000 grains
// (diameters uniform in [0.9, 1.1]), periodic in x (width 100), a floor of
// fixed grains, the classic material (k_n = 2e5, k_t = 2/7 k_n, γ_n = 50,
// μ = 0.5) and dt = 1e-4. Prepared once per process, outside any timed loop.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "sim/io/bed_file.hpp"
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

// Where prepared benchmark beds are kept between processes: $CRATER_CACHE
// (as `crater run`'s beds) or out/cache, under bench/. The name carries the
// scene's parameters and kDenseBedVersion, which changes whenever
// prepare_dense_bed does, so a stale bed is never measured.
inline constexpr int kDenseBedVersion = 1;
inline std::filesystem::path dense_bed_file(int n_grains, double ball_diameter) {
  const char* env = std::getenv("CRATER_CACHE");
  const std::filesystem::path root = env && *env ? std::filesystem::path(env) : std::filesystem::path("out/cache");
  char name[96];
  std::snprintf(name, sizeof name, "dense_bed_v%d_n%d_ball%g.bed", kDenseBedVersion, n_grains, ball_diameter);
  return root / "bench" / name;
}

// Each prepared scene is built once (benchmarks copy it): read from the disk
// cache when it is there (a second or so instead of minutes), else prepared
// and stored. A damaged file is reported and prepared afresh.
inline const PreparedBed& cached_dense_bed(int n_grains, double ball_diameter = 0.0) {
  static std::map<std::pair<int, double>, std::unique_ptr<PreparedBed>> cache;
  auto& slot = cache[{n_grains, ball_diameter}];
  if (slot) return *slot;
  const std::filesystem::path file = dense_bed_file(n_grains, ball_diameter);
  if (std::filesystem::exists(file)) {
    try {
      const auto start = std::chrono::steady_clock::now();
      const sim::BedFile bed = sim::read_bed_file(file.string());
      sim::World world(benchmark_config());
      world.resume(bed.state);
      const sim::BedDiagnostics d = sim::measure_bed(world);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "bed from the cache %s: %zu particles, packing %.3f, %.1f s\n", file.c_str(),
                   world.particles().size(), d.packing_bulk, secs);
      slot = std::make_unique<PreparedBed>(PreparedBed{world, d.packing_bulk, d.surface_height, secs});
      return *slot;
    } catch (const sim::BedFileError& e) {
      std::fprintf(stderr, "ignoring a damaged benchmark bed (%s)\n", e.what());
    }
  }
  slot = std::make_unique<PreparedBed>(prepare_dense_bed(n_grains, ball_diameter));
  std::filesystem::create_directories(file.parent_path());
  sim::write_bed_file(file.string(), sim::BedFile{slot->world.state(), slot->world.config().box,
                                                  "tests/bench/dense_bed.hpp prepare_dense_bed", ""});
  return *slot;
}

}  // namespace crater::bench
