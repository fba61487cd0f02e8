#pragma once
// Small scenes shared by the test suites and the benchmark.
#include <cmath>
#include <random>
#include <string>

#include "sim/core/fixed_row.hpp"
#include "sim/core/world.hpp"
#include "sim/io/bed_file.hpp"
#include "sim/protocols/bed_preparation.hpp"

namespace crater::test {

// A bed prepared by the paper's protocol (bed_preparation.hpp) with the
// default material: `n_grains` in a box `width` wide, `taps` taps, a pour of
// `pour_time` (the protocol's default unless given).
inline sim::World prepared_bed(int n_grains, double width, int taps,
                               double pour_time = sim::PreparationProtocol{}.pour_time) {
  sim::BedSpec spec;
  spec.n_grains = n_grains;
  spec.width = width;
  sim::PreparationProtocol protocol;
  protocol.taps = taps;
  protocol.pour_time = pour_time;
  return sim::prepare_bed(spec, protocol, sim::Material{}, sim::Effects{}).world;
}

#ifdef CRATER_TEST_DATA_DIR
// A committed bed, tests/data/NAME.bed (made once by `crater run
// tests/data/NAME.toml`, see tests/data/README.md), in a world of the default
// physics: the same particles and springs whatever the preparation code now
// does, so numbers measured on it stay put.
inline sim::World committed_bed(const std::string& name) {
  const sim::BedFile file = sim::read_bed_file(std::string(CRATER_TEST_DATA_DIR) + "/" + name + ".bed");
  sim::WorldConfig cfg;
  cfg.box = file.box;
  sim::World w(cfg);
  w.restore(file.state);
  return w;
}

// The same bed at rest: as committed the quick bed rings (its net force
// swings by ±3 % of its weight over ~0.4 time units), so a background drag
// takes that out over 2 time units, then one free step leaves the lists
// built and the springs and forces current (net force below 3·10⁻⁴ of the weight).
inline sim::World settled_committed_bed(const std::string& name) {
  sim::World b = committed_bed(name);
  b.set_viscous_damping(5.0);
  b.run(20000);
  b.set_viscous_damping(0.0);
  b.run(1);
  return b;
}
#endif

// When the contact of particles a and b, head on along x (a left of b), began
// and ended: `w` is stepped until their overlap r_a + r_b − (x_b − x_a) has
// turned positive and back (at most `max_steps` steps), each crossing
// interpolated linearly between the two steps around it; −1 if not reached.
struct ContactTimes {
  double start = -1.0, end = -1.0;
  double duration() const { return end - start; }
};
inline ContactTimes time_head_on_contact(sim::World& w, std::size_t a, std::size_t b, int max_steps = 1000000) {
  const sim::Particles& p = w.particles();
  const auto overlap = [&] { return p.radius[a] + p.radius[b] - (p.x[b] - p.x[a]); };
  ContactTimes c;
  double prev = overlap(), prev_t = w.time();
  for (int s = 0; s < max_steps && c.end < 0.0; ++s) {
    w.step();
    const double now = overlap();
    if (prev <= 0.0 && now > 0.0) c.start = prev_t + (w.time() - prev_t) * (-prev) / (now - prev);
    if (prev > 0.0 && now <= 0.0) c.end = prev_t + (w.time() - prev_t) * prev / (prev - now);
    prev = now;
    prev_t = w.time();
  }
  return c;
}

// A row of fixed grains of diameter `d` along y = y0 spanning the periodic box.
inline void add_floor(sim::World& world, double y0, double d = 1.0) { sim::add_fixed_row(world, y0, d); }

// `n` grains with diameters uniform in [dmin, dmax] on a square lattice of
// pitch dmax + gap above a floor at y = 0, with a small random jitter and
// random velocities of scale `v`. Deterministic for a given seed.
inline void add_lattice_grains(sim::World& world, int n, double dmin, double dmax, double gap,
                               double v, unsigned seed, double y_start = 1.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> diameter(dmin, dmax), unit(-1.0, 1.0);
  const sim::Box& box = world.config().box;
  const double pitch = dmax + gap;
  const int per_row = static_cast<int>(std::floor(box.width / pitch));
  const double dxp = box.width / per_row;
  for (int k = 0; k < n; ++k) {
    const int row = k / per_row, col = k % per_row;
    const double x = box.x_min + (col + 0.5) * dxp + 0.5 * (dxp - dmax) * unit(rng);
    const double y = y_start + 0.5 * dmax + row * pitch + 0.5 * gap * unit(rng);
    const auto i = world.add(sim::Kind::Grain, x, y, 0.5 * diameter(rng));
    world.particles().vx[i] = v * unit(rng);
    world.particles().vy[i] = v * unit(rng);
  }
}

// `n` grains on a triangular lattice of pitch dmax (the densest start that
// cannot overlap): rows alternate by half a pitch, small random velocities of
// scale `v` break the symmetry once the pile compacts.
inline void add_hex_grains(sim::World& world, int n, double dmin, double dmax, double v,
                           unsigned seed, double y_start = 1.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> diameter(dmin, dmax), unit(-1.0, 1.0);
  const sim::Box& box = world.config().box;
  const int per_row = static_cast<int>(std::floor(box.width / dmax));
  const double pitch = box.width / per_row;
  const double row_height = 0.8660254037844386 * pitch;
  for (int k = 0; k < n; ++k) {
    const int row = k / per_row, col = k % per_row;
    const double x = box.x_min + (col + 0.5 + 0.5 * (row % 2)) * pitch;
    const double y = y_start + 0.5 * pitch + row * row_height;
    const auto i = world.add(sim::Kind::Grain, x, y, 0.5 * diameter(rng));
    world.particles().vx[i] = v * unit(rng);
    world.particles().vy[i] = v * unit(rng);
  }
}

}  // namespace crater::test
