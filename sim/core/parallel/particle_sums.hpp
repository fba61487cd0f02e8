#pragma once
// Pass 2 of the contact forces (contact_forces.hpp): each particle's force as
// the sum of its pair slots in a fixed order, then the closing half kick,
// vectorised across particles with Highway like the pair sweep
// (pair_sweep.hpp) and dispatched at run time.
//
// The particles go in groups of kGroup consecutive indices. A group's
// entries are laid out round by round, kGroup lanes a round: round r holds
// each particle's r-th slot, and a particle with fewer slots than the
// group's most is padded with the zero slot. Adding +0.0 or −0.0 to a sum
// that starts at +0.0 changes no bit, so each particle gets exactly the
// scalar sum of its slots in its order, on any vector width: the layout does
// not depend on the vector unit (a narrower one takes a group in parts).
#include <cstddef>
#include <cstdint>

#include "sim/core/closing_kick.hpp"
#include "sim/core/contact_kernel.hpp"
#include "sim/core/parallel/kick_drift.hpp"

namespace crater::sim {

struct ParticleSums {
  static constexpr std::size_t kGroup = 8;  // the widest vector of doubles (AVX-512)

  // Group g's entries are entry[group_start[g] .. group_start[g+1]), kGroup a round.
  const std::uint32_t* group_start = nullptr;
  const std::uint32_t* entry = nullptr;   // slot << 1 | (the particle is the slot's partner j: force negated)
  const double* slot_force = nullptr;     // fx, fy, F_t per slot; the zero slot last
  const double* radius = nullptr;         // torque = −r ΣF_t
  KernelForce* out = nullptr;             // the contact forces, if wanted
  const ClosingKick* closing = nullptr;   // the closing half kick, if wanted
  // With the closing kick, the next step's opening kick and drift right
  // behind it, while the particle's state is in cache (World::run); this
  // step's forces are then the next step's F in v += ½dt F/m, taken from
  // registers: the particles' fx, fy, torque are left as they were (the
  // next step's pass 2 writes them before anyone reads them).
  const KickDrift* next = nullptr;
  std::size_t particles = 0;
};

// Groups [g_begin, g_end); with `next`, returns their largest squared
// displacement since the build (as kick_drift), else 0.
double sum_particles(const ParticleSums& s, std::size_t g_begin, std::size_t g_end);

}  // namespace crater::sim
