#pragma once
#include <cstddef>

#include "sim/core/contact_kernel.hpp"

namespace crater::sim {

// The closing half kick of velocity Verlet, done in pass 2 while each
// particle's force is at hand (World does it over the moving grains alone
// when some are frozen): F = contact + gravity on mobile particles, then
// v += kick F/m, ω += kick τ/I.
struct ClosingKick {
  double* fx;
  double* fy;
  double* torque;
  double* vx;
  double* vy;
  double* omega;
  const double* mass;
  const double* inv_mass;
  const double* inv_inertia;
  double gravity, kick;

  // Particle p, whose contact force and torque are f.
  void apply(std::size_t p, const KernelForce& f) const {
    const double im = inv_mass[p];
    fx[p] = f.fx;
    fy[p] = f.fy + (im > 0.0 ? -mass[p] * gravity : 0.0);
    torque[p] = f.torque;
    vx[p] += kick * fx[p] * im;
    vy[p] += kick * fy[p] * im;
    omega[p] += kick * torque[p] * inv_inertia[p];
  }
};

}  // namespace crater::sim
