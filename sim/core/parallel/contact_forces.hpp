#pragma once
// World's per-step contact forces, in two passes that are fast and give the
// same bits on any number of threads:
//  1. sweep_pairs (pair_sweep.hpp) over the flat pair slots of the grain and
//     projectile lists: each slot's force, F_t, spring and ledger terms;
//  2. per particle, the sum of its slots' forces in a fixed order: its own
//     row of the grain list, then the slots it is the partner of, then its
//     projectile rows' (each ascending), from an entry list made once per
//     neighbour-list build; vectorised across particles (particle_sums.hpp)
//     and followed there by the closing half kick and, within World::run,
//     the next step's kick-drift.
// The passes run in pieces any thread may take or, on beds larger than the
// caches, in waves over each thread's range of particles, so that the slot
// forces wait in cache rather than in memory (sweep_schedule.hpp chooses).
// No result depends on which thread did which
// slot or particle: a run is bit for bit the same on 1, 2 or 64 threads, and
// on every vector unit. The ledger's sums are taken per block of kPairBlock
// slots (book_block), then over blocks in order.
// (The scalar accumulate_contact_forces of contact_kernel.hpp is the
// reference it is tested against, and still evaluates the dormant pairs.)
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/core/box.hpp"
#include "sim/core/closing_kick.hpp"
#include "sim/core/contact_kernel.hpp"
#include "sim/core/contact_law.hpp"
#include "sim/core/effects.hpp"
#include "sim/core/energy_ledger.hpp"
#include "sim/core/parallel/kick_drift.hpp"
#include "sim/core/neighbour_list.hpp"
#include "sim/core/parallel/sweep_schedule.hpp"

namespace crater::sim {

// What one evaluation of the contact forces is asked for.
struct ForcePass {
  KernelChoice kernel;               // the terms computed (the scene's effects)
  const Box* box = nullptr;
  const Material* material = nullptr;
  double dt = 0.0;                   // springs advance by v_t dt (0: the state's own forces, nothing advances)
  int threads = 1;
  LedgerSums* ledger = nullptr;      // with the ledger: dissipation added, elastic added to what is there
  KernelForce* out = nullptr;        // each particle's contact force and torque; null when the closing kick is all that needs them
  const ClosingKick* closing = nullptr;  // the closing half kick, in pass 2
  const KickDrift* next = nullptr;   // the next step's kick-drift behind it (needs `closing`)
  bool rim_speeds_stored = false;    // spin_buffer already holds each particle's ω r (the kick-drift wrote it)
};

class ContactForces {
 public:
  static constexpr std::size_t kPairBlock = kLedgerBlock;  // sweep_schedule.hpp: its pieces are whole blocks
  static constexpr std::size_t kWaveRows = 512;  // particles a wave (sweep_schedule.hpp)

  // Waves of `wave_rows` particles (0: never; pieces always) where
  // waves_pay (sweep_schedule.hpp).
  explicit ContactForces(std::size_t wave_rows = kWaveRows) : wave_rows_(wave_rows) {}

  // The contact force and torque on each particle of p (pass.out), the
  // springs of `lists` advanced, the ledger's channels, and as asked the
  // closing half kick and the next step's kick-drift behind it, returning
  // the latter's largest squared displacement since the build (else 0).
  // Follows the lists' structure by their generation, so it can be called every step.
  double compute(NeighbourList& lists, const Particles& p, const ForcePass& pass);

  // Where the kick-drift stores the rim speeds ω r the sweep reads (n particles).
  double* spin_buffer(std::size_t n) {
    spin_.resize(n);
    return spin_.data();
  }

  // The rim speeds ω r the last compute's sweep read, by particle.
  const std::vector<double>& rim_speeds() const { return spin_; }

  // The schedule of the last compute: who swept and summed what, where the forces waited.
  const SweepSchedule& schedule() const { return schedule_; }

  // Bytes held (for memory-per-grain reports).
  std::size_t bytes() const;

 private:
  void index(const NeighbourList& lists, const Particles& p, int tasks);

  std::size_t wave_rows_;
  std::uint64_t generation_ = ~std::uint64_t{0};
  std::size_t particles_ = 0;
  SweepSchedule schedule_;                                    // who sweeps and sums what, and where forces wait
  std::vector<std::uint32_t> owner_grains_, owner_large_;  // row particle of each slot
  std::vector<std::uint8_t> slot_class_;                     // ContactClass of each slot (grains, then large)
  std::vector<std::uint32_t> other_class_;                    // the slots not grain-grain, ascending
  std::vector<std::uint32_t> group_start_;                    // pass 2's entries, by group (ParticleSums)
  std::vector<std::uint32_t> entry_;
  std::vector<double> m_eff_;                                 // of each slot (masses change only with the lists)
  std::vector<double> rsum_;                                  // r_i + r_j of each slot (radii too)
  std::vector<double> spin_;                                  // ω r of each particle, this step
  std::vector<double> slot_force_;                            // fx, fy, F_t of each slot, at schedule_.place
  std::vector<double> normal_work_, tangential_work_, elastic_;
  struct BlockSums {
    PerClass normal{}, tangential{}, elastic{};
  };
  std::vector<BlockSums> block_sums_;
  std::vector<double> worst_of_;  // each thread's largest displacement in the fused kick-drift
  void book_block(std::size_t begin, std::size_t end, BlockSums& sums) const;  // the ledger terms of slots [begin, end)
};

}  // namespace crater::sim
