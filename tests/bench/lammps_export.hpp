#pragma once
// Writes a World as a LAMMPS data file (atom_style sphere, 2d) so the same bed
// can be timed with pair_style gran/hooke/history (tests/bench/lammps/).
// Atom types: 1 free grain, 2 fixed floor grain, 3 projectile.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "sim/core/world.hpp"
#include "sim/io/atomic_file.hpp"

namespace crater::bench {

inline void write_lammps_data(const sim::World& world, const std::string& path) {
  const sim::Particles& p = world.particles();
  const sim::Box& box = world.config().box;
  double ylo = 0.0, yhi = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    ylo = std::min(ylo, p.y[i] - p.radius[i]);
    yhi = std::max(yhi, p.y[i] + p.radius[i]);
  }
  // Formatted in memory, then written by the one atomic write.
  char* text = nullptr;
  std::size_t size = 0;
  std::FILE* f = ::open_memstream(&text, &size);
  if (!f) throw std::runtime_error("cannot format " + path);
  std::fprintf(f, "crater bed export (2d, grain units: d_g, m_g, g)\n\n");
  std::fprintf(f, "%zu atoms\n3 atom types\n\n", p.size());
  std::fprintf(f, "%.10g %.10g xlo xhi\n%.10g %.10g ylo yhi\n-0.5 0.5 zlo zhi\n\n", box.x_min,
               box.x_min + box.width, ylo - 1.0, yhi + 60.0);
  // In 2d LAMMPS reads the density column as mass per area.
  std::fprintf(f, "Atoms # sphere\n\n");
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int type = p.kind[i] == sim::Kind::Fixed ? 2 : p.kind[i] == sim::Kind::Projectile ? 3 : 1;
    const double d = 2.0 * p.radius[i];
    const double density = p.mass[i] / (3.141592653589793 * p.radius[i] * p.radius[i]);
    std::fprintf(f, "%zu %d %.17g %.17g %.17g %.17g 0\n", i + 1, type, d, density, p.x[i], p.y[i]);
  }
  std::fprintf(f, "\nVelocities\n\n");
  for (std::size_t i = 0; i < p.size(); ++i)
    std::fprintf(f, "%zu %.17g %.17g 0 0 0 %.17g\n", i + 1, p.vx[i], p.vy[i], p.omega[i]);
  const bool formatted = std::fclose(f) == 0;
  const std::string bytes = formatted ? std::string(text, size) : std::string();
  std::free(text);
  if (!formatted) throw std::runtime_error("cannot format " + path);
  sim::write_file_atomic(path, bytes);
}

}  // namespace crater::bench
