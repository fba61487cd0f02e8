#pragma once
// World's per-step contact forces, in two passes that are fast and give the
// same bits on any number of threads:
//  1. sweep_pairs (pair_sweep.hpp) over the flat pair slots of the grain and
//     projectile lists, cut into fixed blocks of kPairBlock slots that the
//     threads share: each slot's force, F_t, spring and ledger terms;
//  2. per particle, the sum of its slots' forces in a fixed order: its own
//     row of the grain list (contiguous slots, ascending), then the slots it
//     is the partner of and its projectile rows' (ascending), from an
//     incidence list made once per neighbour-list build.
// No result depends on which thread did which block or particle: a run is
// bit for bit the same on 1, 2 or 64 threads, and on every vector unit. The
// ledger's sums are taken per block in slot order, then over blocks in order.
// (The scalar accumulate_contact_forces of contact_kernel.hpp is the
// reference it is tested against, and still evaluates the dormant pairs.)
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/core/box.hpp"
#include "sim/core/contact_kernel.hpp"
#include "sim/core/contact_law.hpp"
#include "sim/core/energy_ledger.hpp"
#include "sim/core/neighbour_list.hpp"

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

class ContactForces {
 public:
  static constexpr std::size_t kPairBlock = 1024;

  // The contact force and torque on each particle of p into out[0, p.size()),
  // the springs of `lists` advanced, and with `sums` the ledger's channels
  // (dissipation added, elastic added to what is there); with `closing`, the
  // closing half kick too. Follows the lists' structure by their
  // generation, so it can be called every step.
  void compute(int kernel_bits, NeighbourList& lists, const Particles& p, const Box& box, const Material& material,
               double dt, int threads, LedgerSums* sums, KernelForce* out, const ClosingKick* closing = nullptr);

  // Bytes held (for memory-per-grain reports).
  std::size_t bytes() const;

 private:
  void index(const NeighbourList& lists, const Particles& p);

  std::uint64_t generation_ = ~std::uint64_t{0};
  std::size_t particles_ = 0;
  std::vector<std::uint32_t> owner_grains_, owner_large_;  // row particle of each slot
  std::vector<std::uint8_t> slot_class_;                     // ContactClass of each slot (grains, then large)
  std::vector<std::uint32_t> incidence_start_;                // its other entries: [start[p], start[p+1])
  std::vector<std::uint32_t> incidence_;                      // slot << 1 | (p is the partner j)
  std::vector<double> m_eff_;                                 // of each slot (masses change only with the lists)
  std::vector<double> slot_force_;                            // fx, fy, F_t of each slot
  std::vector<double> normal_work_, tangential_work_, elastic_;
  struct BlockSums {
    PerClass normal{}, tangential{}, elastic{};
  };
  std::vector<BlockSums> block_sums_;
};

}  // namespace crater::sim
