#pragma once
// The opening half kick and the drift of velocity Verlet over every
// particle, vectorised with Highway and dispatched at run time like the pair
// sweep (pair_sweep.hpp): v += ½dt F/m, ω += ½dt τ/I, x += dt v (wrapped
// into the periodic box), θ += dt ω, and the largest squared displacement
// since the neighbour lists were built. The vector loop is operation for
// operation the scalar one (kick_drift_indexed, which serves the moving
// grains of a frozen region), so every vector unit gives its bits; the
// maximum is the same in any order. kick_drift-inl.h holds the vector body,
// which pass 2 of the forces also runs (World::run fuses the next step's
// kick-drift behind the closing kick).
#include <cstddef>
#include <cstdint>

#include "sim/core/box.hpp"
#include "sim/core/particles.hpp"

namespace crater::sim {

struct KickDrift {
  double *x = nullptr, *y = nullptr, *theta = nullptr, *vx = nullptr, *vy = nullptr, *omega = nullptr;
  const double *fx = nullptr, *fy = nullptr, *torque = nullptr, *inv_mass = nullptr, *inv_inertia = nullptr;
  const double *x_at_build = nullptr, *y_at_build = nullptr;
  // If set, each particle's new rim speed ω r, which the pair sweep reads
  // (ContactForces::spin_buffer), made here where ω changes.
  double* spin = nullptr;
  const double* radius = nullptr;
  double dt = 0.0;
  bool periodic = false;
  double x_min = 0.0, width = 0.0;
};

// The loop over p's own arrays, with the positions at the last list build.
inline KickDrift kick_drift_of(Particles& p, const double* x_at_build, const double* y_at_build, const Box& box,
                               double dt) {
  KickDrift s;
  s.x = p.x.data(), s.y = p.y.data(), s.theta = p.theta.data();
  s.vx = p.vx.data(), s.vy = p.vy.data(), s.omega = p.omega.data();
  s.fx = p.fx.data(), s.fy = p.fy.data(), s.torque = p.torque.data();
  s.inv_mass = p.inv_mass.data(), s.inv_inertia = p.inv_inertia.data(), s.radius = p.radius.data();
  s.x_at_build = x_at_build, s.y_at_build = y_at_build;
  s.dt = dt;
  s.periodic = box.periodic_x, s.x_min = box.x_min, s.width = box.width;
  return s;
}

// Particles [begin, end); returns their largest squared displacement since the build.
double kick_drift(const KickDrift& s, std::size_t begin, std::size_t end);

// The same over the particles index[0, count), one at a time.
double kick_drift_indexed(const KickDrift& s, const std::uint32_t* index, std::size_t count);

}  // namespace crater::sim
