#pragma once
// The waves (sweep_schedule.hpp chooses them for beds larger than the
// caches): each thread goes through its particles in waves: it sweeps the
// rows of a wave, then sums (and kicks, and drifts) every particle whose
// slots are all swept, and the forces wait in a ring that later waves
// overwrite, a few hundred kilobytes that stay in cache.
//
// This is safe because a small grain's row lists only partners after it
// (NeighbourList), so once the rows up to i are swept, every slot of i is,
// and no later row reads i's state, which its sum then changes. Rows that
// read another thread's particles, a large grain's row (its partners are
// anywhere) and the projectile rows are swept first, by all threads, before
// any particle moves ("before"), and their forces are kept in place; each
// thread's first wave is swept then too (sweeps only read particles).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/core/pair_list.hpp"
#include "sim/core/parallel/sweep_schedule.hpp"

namespace crater::sim {

// Waves of `rows_per_wave` particles on T threads (plan_sweeps' arguments).
SweepSchedule plan_waves(const PairList& grains, std::size_t large_slots, const std::vector<std::uint8_t>& large,
                         std::size_t particles, std::size_t group, std::size_t T, std::size_t rows_per_wave);

}  // namespace crater::sim
