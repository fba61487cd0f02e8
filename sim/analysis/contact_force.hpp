#pragma once
// The force one contact of the walk (contact_walk.hpp) exerts on its row
// particle i, as a vector, with the branch vector from its partner j to i:
// what a stress needs and the walk's magnitudes (k_n δ, |k_t ξ|) do not say.
//
// In the kernel's frame (contact_kernel.hpp): n = (x_i − x_j)/|x_i − x_j|,
// t = ẑ × n, f_i = F_n n + F_t t with
//   F_n = k_n δ − γ_n m_eff v_n      (the dashpot if effects.normal_damping)
//   F_t = −k_t ξ − γ_t m_eff v_t     (with friction; the dashpot if tangential_damping)
// ξ is the spring the last step stored, already truncated to the Coulomb cap,
// so −k_t ξ is the tangential force that step applied (exactly, for γ_t = 0).
// The dashpots are evaluated from the state's full-step velocities, not the
// half-step ones the step's force pass saw: they differ by O(dt · a). The
// static part, which carries the stress of a bed at rest, is exact.
#include "sim/core/contact_walk.hpp"
#include "sim/core/effects.hpp"
#include "sim/core/particles.hpp"

namespace crater::sim {

struct ContactVector {
  double fx = 0.0, fy = 0.0;  // total contact force on i from j
  double rx = 0.0, ry = 0.0;  // branch vector x_i − x_j (across the periodic seam when shorter)
};

inline ContactVector contact_vector(const ListedPair& c, const Particles& p, const Effects& effects) {
  const ContactLaw& law = *c.law;
  ContactVector out;
  out.rx = -c.dx;
  out.ry = -c.dy;
  const double nx = out.rx / c.distance, ny = out.ry / c.distance;
  const double tx = -ny, ty = nx;
  const double inv_mass_sum = p.inv_mass[c.i] + p.inv_mass[c.j];
  const double m_eff = inv_mass_sum > 0.0 ? 1.0 / inv_mass_sum : 0.0;
  const double rvx = p.vx[c.i] - p.vx[c.j], rvy = p.vy[c.i] - p.vy[c.j];
  double fn = law.kn * c.overlap;
  if (effects.normal_damping) fn -= law.gamma_n * m_eff * (rvx * nx + rvy * ny);
  double ft = 0.0;
  if (effects.friction) {
    ft = -law.kt * c.xi;
    if (effects.tangential_damping) {
      const double vt = rvx * tx + rvy * ty - (p.omega[c.i] * p.radius[c.i] + p.omega[c.j] * p.radius[c.j]);
      ft -= law.gamma_t * m_eff * vt;
    }
  }
  out.fx = fn * nx + ft * tx;
  out.fy = fn * ny + ft * ty;
  return out;
}

}  // namespace crater::sim
