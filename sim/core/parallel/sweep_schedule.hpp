#pragma once
// When each thread sweeps which pair slots and sums which particles, and
// where each slot's force waits in between (ContactForces::compute).
//
// Sweeping every slot and then summing every particle sends the slot forces
// (24 bytes a slot, 70 a grain) out to memory and back each step once the
// bed is larger than the caches: the 320,000-grain bed ran a fifth slower
// per grain than one in L2. So each thread goes through its particles in
// waves: it sweeps the rows of a wave, then sums (and kicks, and drifts)
// every particle whose slots are all swept, and the forces wait in a ring
// that later waves overwrite, a few hundred kilobytes that stay in cache.
//
// This is safe because a small grain's row lists only partners after it
// (NeighbourList), so once the rows up to i are swept, every slot of i is,
// and no later row reads i's state, which its sum then changes. Rows that
// read another thread's particles, a large grain's row (its partners are
// anywhere) and the projectile rows are swept first, by all threads, before
// any particle moves ("before"), and their forces are kept in place; each
// thread's first wave is swept then too (sweeps only read particles). The
// schedule only moves where forces wait, not what is computed or in which
// order it is summed: the same bits for any number of threads.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/core/pair_list.hpp"

namespace crater::sim {

struct SweepStep {
  enum Kind : std::uint8_t { GrainSlots, LargeSlots, SumGroups };
  Kind kind;
  // Slots [begin, end) of the grain or large list, their forces stored from
  // buffer slot `at` on; or the particle groups [begin, end) (ParticleSums).
  std::uint32_t begin, end, at;
};

struct SweepSchedule {
  std::vector<std::vector<SweepStep>> before;  // per thread: what it sweeps before any particle moves
  std::vector<std::vector<SweepStep>> waves;   // per thread: its waves, after every thread's `before`
  // Buffer slot of each grain slot, then of each large slot, then of the
  // zero slot (which pads pass 2's rounds).
  std::vector<std::uint32_t> place;
  std::size_t buffer_slots = 0;  // slots the force buffer must hold
  std::size_t ring_slots = 0;    // of which in the threads' rings
  // Without waves every force stays in place, so any thread may run any
  // step of a phase (parallel_steal): thread t's lists are only where it
  // starts. Each sweep step is then whole ledger blocks of its list
  // (kLedgerBlock), which the thread books as soon as it has swept them.
  bool any_thread = false;
  std::size_t threads() const { return waves.size(); }
};

// The ledger's sums are taken per block of this many slots of a list
// (ContactForces::kPairBlock is this one constant). The two passes' steps:
// grain slots in pieces of one or more blocks (from slot 0 of their list),
// large slots a block a step, particle groups in pieces too. About kPiecesPerThread pieces a thread, so that a thread
// that finishes early finds pieces left to take, and at most 4 blocks
// (about 20 us of sweeping), so that taking one costs nothing beside it.
inline constexpr std::size_t kLedgerBlock = 1024;
inline constexpr std::size_t kPiecesPerThread = 8;

// Below this many pair slots a thread (default 32,768: 0.75 MB of forces,
// which wait in its L2 anyway) ContactForces runs the two passes one after
// the other instead, each in pieces shared among the threads: on two
// threads 10–15 % faster at 5,000 grains and 2–4 % at 20,000, where a
// wave's cross-thread rows cost more than the ring saves. The tests lower
// it to 0 to run waves on small scenes.
std::size_t slots_for_waves();
void set_slots_for_waves(std::size_t slots);

// `rows_per_wave` particles a wave (0: no waves, the two passes one after
// the other: every slot swept before, every sum after, in pieces any
// thread may take); the particles are cut into `threads`
// contiguous ranges of whole groups of `group` (ParticleSums::kGroup);
// large[i] marks the large particles. Throws std::logic_error if a small
// grain's row lists a partner before it.
SweepSchedule plan_sweeps(const PairList& grains, std::size_t large_slots, const std::vector<std::uint8_t>& large,
                          std::size_t particles, std::size_t group, int threads, std::size_t rows_per_wave);

}  // namespace crater::sim
