#pragma once
// Pass 1 of the contact forces (contact_forces.hpp): every listed pair on its
// own, over a flat range of pair slots, vectorised across pairs with Highway
// and dispatched at run time to the best vector unit the CPU has (AVX-512,
// AVX2, SSE4, ...), so a binary built here runs anywhere x86-64 does.
//
// A pair writes only its own slots (force on its row particle i, tangential
// force, spring ξ, ledger terms), never a particle's: the sweep has no
// scatter, any split of the range across threads gives the same numbers, and
// pass 2 sums each particle's pairs in a fixed order. The physics is
// contact_kernel.hpp's, operation for operation (the file is compiled
// without floating-point contraction), so every vector width gives the same
// bits as the scalar reference kernel for each pair.
#include <cstddef>
#include <cstdint>

#include "sim/core/effects.hpp"

namespace crater::sim {

struct PairSweep {
  const std::uint32_t* owner = nullptr;    // i of slot k (the row particle)
  const std::uint32_t* partner = nullptr;  // j of slot k
  double* history = nullptr;               // ξ of slot k, advanced in place
  // The particles' state, by index (Particles' own arrays).
  const double* x = nullptr;
  const double* y = nullptr;
  const double* vx = nullptr;
  const double* vy = nullptr;
  const double* spin = nullptr;            // ω r of each particle, its rim speed (the kernel's ω_i r_i)
  const double* rsum = nullptr;            // r_i + r_j of slot k (radii change only with the lists)
  const double* m_eff = nullptr;           // 1/(1/m_i + 1/m_j) of slot k, as the kernel computes it
  double period = 0.0, half_period = 0.0;  // minimum image in x (0 and +inf: open box)
  double kn = 0, kt = 0, gamma_n = 0, gamma_t = 0, mu = 0, dt = 0;
  // Per slot, three doubles (one access in pass 2): the contact force on i
  // (on j it is the opposite) and F_t (the torques are −r F_t on both). With
  // the ledger, the slot's dashpot work, tangential dissipation and stored energy.
  double* force = nullptr;
  std::size_t force_first = 0;  // slot k's force is at force[3 (k - force_first)] (where it waits: sweep_schedule.hpp)
  double* normal_work = nullptr;
  double* tangential_work = nullptr;
  double* elastic = nullptr;
};

// Slots [begin, end) with the kernel compiled for `kernel`'s effects.
void sweep_pairs(KernelChoice kernel, const PairSweep& s, std::size_t begin, std::size_t end);

// The vector unit sweep_pairs dispatches to on this machine ("AVX3", "AVX2", ...).
const char* pair_sweep_target();

}  // namespace crater::sim
