#pragma once
// Cell list + Verlet skin, periodic in x.
//
// Two pair lists keep a large projectile from coarsening everybody's grid:
//  - `grains`: pairs of ordinary particles, found through a grid whose cells are
//    sized for the largest ordinary particle (2 r_max + skin);
//  - `large`: one row per projectile, filled by scanning only the grid cells
//    under its own footprint; its pairs with other large particles are checked
//    directly (there are few). Only these pairs take the projectile's law.
// A large grain (a disk much larger than the median that is not a
// projectile) is not binned either and is found the same way, but its pairs
// are grain pairs, in `grains`, under the grain law: the law of a pair
// follows the kinds of its particles, never their size.
// Pairs of two immobile particles are never listed. Pairs of two particles
// that are each immobile or frozen (the active region, active_region.hpp) go
// to a third list, `dormant`: their force is constant while both stay put,
// so it is evaluated once per build, not per step, and their springs are kept.
// A pair enters a list when
// its gap is below the skin, so the lists stay valid until some particle has
// moved by more than skin/2.
#include <cstdint>
#include <vector>

#include "sim/core/box.hpp"
#include "sim/core/pair_list.hpp"
#include "sim/core/particles.hpp"

namespace crater::sim {

struct NeighbourStats {
  std::uint64_t builds = 0;
  std::size_t grain_pairs = 0;
  std::size_t large_pairs = 0;
  std::size_t dormant_pairs = 0;
  std::size_t cells = 0;
  double cell_size = 0.0;
};

class NeighbourList {
 public:
  // A particle is "large" if it is a projectile or its radius exceeds this
  // multiple of the median radius.
  static constexpr double kLargeRadiusRatio = 4.0;

  explicit NeighbourList(double skin = 0.25) : skin_(skin) {}

  double skin() const { return skin_; }
  void set_skin(double skin);
  // Threads the build runs on; the lists are the same for any count.
  void set_threads(int threads) { threads_ = threads > 0 ? threads : 1; }

  // Rebuilds both lists around the current positions, carrying every
  // tangential spring of a pair that is still listed over to its new slot.
  // `frozen` (by index, or null: none) routes pairs of two still particles to
  // the dormant list. If the particles are in the order of the last build
  // (some may have been added after them), the springs are carried row by
  // row by index, in parallel; else through remember_springs (by id).
  void build(const Particles& p, const Box& box, const std::uint8_t* frozen = nullptr);
  // The same with springs remembered earlier (before the particles were permuted).
  void build(const Particles& p, const Box& box, const std::vector<SpringMemory>& springs,
             const std::uint8_t* frozen = nullptr);

  // Re-sorts the listed pairs between `grains` and `dormant` for a new
  // frozen mask (null: none), springs carried along, without looking for
  // pairs again: the particles have not moved since the lists were valid, so
  // the pairs are the same and only their list changes. O(pairs).
  void reroute(const Particles& p, const std::uint8_t* frozen);

  // Springs of the current lists keyed by stable ids (for rebuilds and checkpoints).
  std::vector<SpringMemory> remember_springs(const Particles& p) const;

  PairList& grains() { return grains_; }
  const PairList& grains() const { return grains_; }
  PairList& large() { return large_; }
  const PairList& large() const { return large_; }
  PairList& dormant() { return dormant_; }
  const PairList& dormant() const { return dormant_; }

  // Calls f(i, j, xi) for every listed pair of the three lists (i the row's
  // particle, j its partner, xi their tangential spring), for inspection:
  // the deepest overlap, health checks, a particle's contacts.
  template <class F>
  void for_each_pair(F&& f) const {
    for (const PairList* list : {&grains_, &large_, &dormant_})
      for (std::size_t r = 0; r < list->rows(); ++r)
        for (auto k = list->row_start[r]; k < list->row_start[r + 1]; ++k)
          f(list->row_particle[r], list->partner[k], list->history.empty() ? 0.0 : list->history[k]);
  }

  // Positions at the last build; the integrator measures displacement against them.
  const std::vector<double>& x_at_build() const { return x_ref_; }
  const std::vector<double>& y_at_build() const { return y_ref_; }
  // Squared displacement that triggers a rebuild: (skin/2)².
  double rebuild_threshold_sq() const { return 0.25 * skin_ * skin_; }

  const NeighbourStats& stats() const { return stats_; }
  // Changes whenever the lists' pairs or their order change (build, reroute):
  // what ContactForces' per-build index follows.
  std::uint64_t generation() const { return generation_; }
  const std::vector<std::uint32_t>& large_particles() const { return large_index_; }
  const std::vector<std::uint8_t>& large_marks() const { return is_large_; }  // by particle: 1 if large

  // Order of particles along the grid (row-major cells), for spatial sorting.
  std::vector<std::uint32_t> grid_order(const Particles& p, const Box& box);

 private:
  struct Grid {
    double x0 = 0, y0 = 0, cw = 1, ch = 1;
    int nx = 1, ny = 1;
    std::vector<std::uint32_t> start, items;  // counting-sorted cell contents
    int column(double x) const;
    int row(double y) const;
  };
  void classify(const Particles& p);
  void bin(const Particles& p, const Box& box);
  void build_grain_rows(const Particles& p, const Box& box, const std::uint8_t* frozen);
  // Row i's partners: those to list per step after `partner`, those of two still particles after `dormant`.
  void collect_row(const Particles& p, const Box& box, const std::uint8_t* frozen,
                   const std::vector<std::vector<int>>& stencil, std::uint32_t i, std::vector<std::uint32_t>& partner,
                   std::vector<std::uint32_t>& dormant) const;
  void build_structure(const Particles& p, const Box& box, const std::uint8_t* frozen);
  void finish_build(const Particles& p);
  // Springs of the lists before this build (same particle order) into the new slots.
  void carry_springs(const PairList& old_grains, const PairList& old_dormant, const PairList& old_large);
  void build_large_rows(const Particles& p, const Box& box);
  // The grains near large particle L, from the cells under its footprint.
  void scan_footprint(const Particles& p, const Box& box, std::uint32_t L, std::vector<std::uint32_t>& out) const;
  void restore_springs(const Particles& p, PairList& list,
                       const std::vector<SpringMemory>& memory) const;
  std::vector<int> neighbour_columns(int cx, const Box& box) const;

  double skin_;
  Grid grid_;
  std::vector<std::uint8_t> is_large_;
  std::vector<std::uint32_t> large_index_;
  double r_max_small_ = 0.5;
  PairList grains_, large_, dormant_;
  std::vector<double> x_ref_, y_ref_;
  std::vector<std::uint32_t> ids_at_build_;  // p.id at the last build: is the order still the same?
  int threads_ = 1;
  NeighbourStats stats_;
  std::uint64_t generation_ = 0;
};

}  // namespace crater::sim
