#pragma once
// The benchmark scene: a settled, dense bed of ~20,000 grains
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
#include "tests/support/scenes.hpp"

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
  cfg.step.dt = 1.0e-4;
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
  pour.step.dt = 2.5e-4;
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

// The cached bed repeated `copies` times side by side in a box `copies`
// times as wide: the same depth, packing and contacts (the bed is periodic
// in x, so the copies join without a seam), for the scaling cases at 80,000
// and 320,000 grains without preparing them (minutes each). Springs are
// carried over, those across a seam to the neighbouring copy.
inline sim::World tiled_dense_bed(int n_grains, int copies) {
  const PreparedBed& b = cached_dense_bed(n_grains, 0.0);
  const sim::WorldState one = b.world.state();
  const sim::Particles& p = one.particles;
  const double width = b.world.config().box.width;
  const auto n = static_cast<std::uint32_t>(p.size());
  sim::WorldState all;
  all.time = one.time;
  all.steps = one.steps;
  sim::Particles& q = all.particles;
  q.reserve(p.size() * static_cast<std::size_t>(copies));
  for (int c = 0; c < copies; ++c) {
    const auto append = [&](auto member) {
      auto& to = q.*member;
      const auto& from = p.*member;
      to.insert(to.end(), from.begin(), from.end());
    };
    append(&sim::Particles::y), append(&sim::Particles::vx), append(&sim::Particles::vy);
    append(&sim::Particles::theta), append(&sim::Particles::omega), append(&sim::Particles::fx);
    append(&sim::Particles::fy), append(&sim::Particles::torque), append(&sim::Particles::radius);
    append(&sim::Particles::mass), append(&sim::Particles::inv_mass), append(&sim::Particles::inertia);
    append(&sim::Particles::inv_inertia), append(&sim::Particles::kind);
    for (std::size_t i = 0; i < p.size(); ++i) {
      q.x.push_back(p.x[i] + c * width);
      q.x_initial.push_back(p.x_initial[i] + c * width);
      q.id.push_back(p.id[i] + static_cast<std::uint32_t>(c) * n);
    }
  }
  std::vector<std::uint32_t> index_of(p.size());
  for (std::uint32_t i = 0; i < n; ++i) index_of[p.id[i]] = i;
  for (int c = 0; c < copies; ++c)
    for (const sim::SpringMemory& s : one.springs) {
      const double xa = p.x[index_of[s.id_a]], xb = p.x[index_of[s.id_b]];
      // A pair across the seam: the particle on the right edge belongs to the copy on the left.
      int ca = c, cb = c;
      if (xb - xa > 0.5 * width) cb = (c + copies - 1) % copies;
      if (xa - xb > 0.5 * width) ca = (c + copies - 1) % copies;
      const std::uint32_t a = s.id_a + static_cast<std::uint32_t>(ca) * n, bb = s.id_b + static_cast<std::uint32_t>(cb) * n;
      all.springs.push_back({std::min(a, bb), std::max(a, bb), s.xi});
    }
  std::sort(all.springs.begin(), all.springs.end(), sim::spring_order);
  sim::WorldConfig cfg = benchmark_config();
  cfg.box.width = width * copies;
  sim::World world(cfg);
  world.restore(all);
  world.sort_spatially();
  return world;
}

}  // namespace crater::bench
