#pragma once
// The pair force kernel, one instantiation per combination of effects.
//
// Conventions (2D): for a pair (i, j), n = (r_i − r_j)/|r_i − r_j| points from
// j to i, t = ẑ × n = (−n_y, n_x). The relative velocity of i's contact point
// with respect to j's is
//   v_rel = (v_i − v_j) − (ω_i r_i + ω_j r_j) t,
// with v_n = v_rel·n (< 0 when approaching) and v_t = v_rel·t. The force on i is
// F_n n + F_t t, on j its opposite; both torques are −r F_t.
//
// Ledger bookkeeping per contact and step (dt, half-step velocities, as the
// forces see them):
//   normal:     D^n += γ_n m_eff v_n² dt (1 − γ_n dt/2)   (work of the dashpot)
//   tangential: D^t += F̄_t-work − Δ(½ k_t ξ²),   F̄_t = k_t (ξ_old+ξ_new)/2 + γ_t m_eff v_t
// so a stuck, undamped spring dissipates exactly nothing, a sliding one
// dissipates ½ k_t (ξ_old+ξ_new)·(slip), and a spring that opens (ξ_new = 0)
// gives D^t its stored ½ k_t ξ_old² plus the trapezoid's ½ k_t ξ_old v_t dt:
// the last force still acts over the first half of the step it opens in.
// The dashpot's force −γ_n m_eff v_n acts in the two half kicks around the
// step, so its work is that force times the full-step v_n, which its own half
// kick has already cut to v_n (1 − γ_n dt/2) (1/m_i + 1/m_j = 1/m_eff); the
// other forces' half kicks change v_n by ±, Σ δ Δδ → 0 over a contact. Without
// the factor the channel is over-booked by γ_n dt/2 (10% at kMaxDampingStep).
#include <cmath>
#include <cstdint>

#include "sim/core/box.hpp"
#include "sim/core/contact_law.hpp"
#include "sim/core/energy_ledger.hpp"
#include "sim/core/pair_list.hpp"
#include "sim/core/particles.hpp"

namespace crater::sim {

// What the kernel reads of one particle, packed into one cache line: a pair
// then touches one line of its partner instead of seven arrays.
struct alignas(64) KernelBody {
  double x, y, vx, vy, omega, radius, inv_mass, pad;
};
// What it writes: contact force and torque.
struct alignas(32) KernelForce {
  double fx, fy, torque, pad;
};

template <class Policy>
void accumulate_contact_forces(PairList& list, const KernelBody* __restrict body,
                               KernelForce* __restrict force, const Kind* __restrict kind,
                               const Box& box, const ContactLaw& law, double dt,
                               LedgerSums* sums) {
  const std::uint32_t* __restrict partner = list.partner.data();
  const std::uint32_t* __restrict row_start = list.row_start.data();
  double* __restrict hist = list.history.data();

  // Minimum image without a branch on the box kind: an open box never wraps.
  const double period = box.periodic_x ? box.width : 0.0;
  const double half_period = box.periodic_x ? 0.5 * box.width : HUGE_VAL;
  const double kn = law.kn, kt = law.kt, gn = law.gamma_n, gt = law.gamma_t, mu = law.mu;
  const double inv_kt = kt > 0.0 ? 1.0 / kt : 0.0;
  const double dashpot_work = gn * dt * (1.0 - 0.5 * gn * dt);  // D^n per m_eff v_n²

  const std::size_t rows = list.rows();
  for (std::size_t r = 0; r < rows; ++r) {
    const std::uint32_t i = list.row_particle[r];
    const std::uint32_t k_end = row_start[r + 1];
    std::uint32_t k = row_start[r];
    if (k == k_end) continue;
    const KernelBody& bi = body[i];
    const double xi = bi.x, yi = bi.y, vxi = bi.vx, vyi = bi.vy, wi = bi.omega, ri = bi.radius;
    const double imi = bi.inv_mass;
    double fxi = 0.0, fyi = 0.0, ti = 0.0;
    for (; k < k_end; ++k) {
      const std::uint32_t j = partner[k];
      const KernelBody& bj = body[j];
      double dx = xi - bj.x;
      dx = dx > half_period ? dx - period : dx;
      dx = dx < -half_period ? dx + period : dx;
      const double dy = yi - bj.y;
      const double rsum = ri + bj.radius;
      const double d2 = dx * dx + dy * dy;
      if (d2 >= rsum * rsum) {
        if constexpr (Policy::friction) {
          if constexpr (Policy::ledger) {
            const double h = hist[k];
            if (h != 0.0) {
              // The step's trapezoid with ξ_new = 0 (see the top of the file).
              const double inv_d = 1.0 / std::sqrt(d2);
              const double tx = -dy * inv_d, ty = dx * inv_d;
              const double vt = (vxi - bj.vx) * tx + (vyi - bj.vy) * ty - (wi * ri + bj.omega * bj.radius);
              sums->tangential_dissipation[static_cast<int>(contact_class(kind[i], kind[j]))] +=
                  0.5 * kt * h * (vt * dt + h);
            }
          }
          hist[k] = 0.0;  // the contact opened: its spring is forgotten
        }
        continue;
      }
      const double dist = std::sqrt(d2);
      const double inv_d = 1.0 / dist;
      const double nx = dx * inv_d, ny = dy * inv_d;
      const double delta = rsum - dist;
      const double m_eff = 1.0 / (imi + bj.inv_mass);
      const double rvx = vxi - bj.vx, rvy = vyi - bj.vy;
      const double vn = rvx * nx + rvy * ny;

      double fn = kn * delta;
      if constexpr (Policy::normal_damping) fn -= gn * m_eff * vn;
      double fxk = fn * nx, fyk = fn * ny;

      [[maybe_unused]] double xi_old = 0.0, xi_new = 0.0, vt = 0.0;
      if constexpr (Policy::friction) {
        const double tx = -ny, ty = nx;
        const double rj = bj.radius;
        vt = rvx * tx + rvy * ty - (wi * ri + bj.omega * rj);
        xi_old = hist[k];
        xi_new = xi_old + vt * dt;
        double damp = 0.0;
        if constexpr (Policy::tangential_damping) damp = gt * m_eff * vt;
        double ft = -kt * xi_new - damp;
        const double cap = mu * std::fabs(fn);
        if (std::fabs(ft) > cap) {
          // Sliding: the force sits on the Coulomb cap and the spring is
          // truncated to what the cap can hold.
          ft = std::copysign(cap, ft);
          xi_new = -(ft + damp) * inv_kt;
        }
        hist[k] = xi_new;
        fxk += ft * tx;
        fyk += ft * ty;
        ti -= ri * ft;
        force[j].torque -= rj * ft;
      }
      fxi += fxk;
      fyi += fyk;
      force[j].fx -= fxk;
      force[j].fy -= fyk;

      if constexpr (Policy::ledger) {
        const int c = static_cast<int>(contact_class(kind[i], kind[j]));
        if constexpr (Policy::normal_damping) sums->normal_dissipation[c] += dashpot_work * m_eff * vn * vn;
        sums->elastic[c] += 0.5 * kn * delta * delta;
        if constexpr (Policy::friction) {
          double work_force = 0.5 * kt * (xi_old + xi_new);
          if constexpr (Policy::tangential_damping) work_force += gt * m_eff * vt;
          sums->tangential_dissipation[c] +=
              work_force * vt * dt - 0.5 * kt * (xi_new * xi_new - xi_old * xi_old);
          sums->elastic[c] += 0.5 * kt * xi_new * xi_new;
        }
      }
    }
    force[i].fx += fxi;
    force[i].fy += fyi;
    force[i].torque += ti;
  }
}

}  // namespace crater::sim
