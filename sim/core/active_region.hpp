#pragma once
// The active region: which grains are frozen. A bed struck by a ball moves
// in a region a few ball diameters across; the grains far below and beside it
// sit at rest for the whole run. A frozen grain is out of the step loop (not
// integrated; its pairs with other still particles are evaluated once per
// neighbour-list build, not per step), while every pair with a moving
// particle is computed as usual, so the moving grains feel the frozen ones
// exactly as before. It is the DEM analogue of Box2D's sleeping islands.
//
// Rules (Effects::freeze_* thresholds, checked by World):
//  - a free grain freezes when, at two successive checks, it and every
//    neighbour within the skin (the ball included) move slower than
//    freeze_speed and it is in balance: its contact force plus its weight
//    (and its torque over its radius) within thaw_force_fraction of the
//    contact forces it carries (Σ k_n δ, at least its weight), the measure a
//    thaw by force uses. A grain momentarily slow but pushed (a grain released
//    at rest in free fall, one at the turning point of a bounce) is not at
//    rest and must not be held. Its velocity is set to zero and its kinetic
//    energy booked in the ledger's frozen_kinetic channel, so the ledger
//    still closes;
//  - driven wall grains are never still, whatever their velocity now: they
//    count as moving for every grain near them (none within the quiet layers
//    freezes), and a frozen grain that comes to list one (a wall moved up to
//    it) thaws at the end of that step, since a pair with a wall would
//    otherwise sit in the dormant list, evaluated once while the wall moves;
//  - it thaws, at the step it happens, when a listed neighbour moves faster
//    than thaw_speed or its total contact force has changed since it froze by
//    more than thaw_force_fraction of the contact forces it carried then
//    (Σ k_n δ over its contacts, at least its weight): a grain deep in the
//    bed carries tens of its weight, and their ordinary fluctuation must not
//    thaw it.
// Tangential springs of frozen pairs are kept (in the dormant pair list).
#include <cstdint>
#include <utility>
#include <vector>

#include "sim/core/contact_kernel.hpp"
#include "sim/core/energy_ledger.hpp"

namespace crater::sim {

struct ActiveRegionStats {
  std::size_t frozen = 0;                  // grains frozen now
  std::uint64_t freezes = 0, thaws = 0;    // events, counted per grain
  std::uint64_t thaws_by_force = 0;        // of which its contact force changed (the rest: a fast neighbour)
  std::uint64_t rebuilds = 0;              // neighbour-list builds that freezing or thawing asked for
  double frozen_particle_steps = 0.0;      // Σ over steps of the number of frozen grains
};

struct ActiveRegion {
  std::vector<std::uint8_t> frozen;        // by particle index
  std::vector<std::uint8_t> quiet_checks;  // successive checks a grain was found quiet
  std::vector<double> ref_fx, ref_fy;      // its contact force when it froze
  std::vector<double> ref_scale;           // Σ|F_n| of its contacts then (at least its weight)
  std::vector<std::uint32_t> moving;       // every particle not frozen, ascending
  // Pairs of the per-step lists with exactly one frozen member: (frozen, other).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> frontier;
  std::vector<std::uint32_t> frontier_grains;  // their frozen members, once each
  std::vector<std::uint32_t> wall_touched;     // frozen grains with a dormant pair with a wall grain
  std::vector<KernelForce> dormant_force;      // what the dormant pairs exert, by index
  PerClass dormant_elastic{};                  // their stored energy
  std::uint64_t next_check_step = 0;
  ActiveRegionStats stats;

  bool any() const { return stats.frozen > 0; }
  const std::uint8_t* mask() const { return any() ? frozen.data() : nullptr; }
  // Nothing frozen, sized for n particles.
  void clear(std::size_t n);
  // One more particle, not frozen (a ball placed on a frozen bed).
  void append();
  // Follows a reordering of the particles (new index k holds old order[k]).
  void permute(const std::vector<std::uint32_t>& order);
};

}  // namespace crater::sim
