#pragma once
// When each thread sweeps which pair slots and sums which particles, and
// where each slot's force waits in between (ContactForces::compute). Two
// schedules, chosen in one place (waves_pay):
//
//  - pieces (here): every slot swept, then every particle summed, each pass
//    cut into pieces any thread may take (parallel_steal), every force kept
//    in place. Cheapest while a thread's slot forces fit in its L2.
//  - waves (wave_schedule.hpp): each thread interleaves the passes over its
//    own particles, so the forces wait in a ring that stays in cache; on
//    beds larger than the caches sweeping then summing everything sends the
//    forces (24 bytes a slot, 70 a grain) out to memory and back each step.
//
// Either way, the schedule only moves where forces wait and who computes
// what, not what is computed or in which order it is summed: the same bits
// for any number of threads.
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
  // Per thread, after every thread's `before`: its waves of sweeps and sums,
  // or (pieces) its share of the sums.
  std::vector<std::vector<SweepStep>> after;
  // Buffer slot of each grain slot, then of each large slot, then of the
  // zero slot (which pads pass 2's rounds).
  std::vector<std::uint32_t> place;
  std::size_t buffer_slots = 0;  // slots the force buffer must hold
  std::size_t ring_slots = 0;    // of which in the threads' rings
  // Pieces: every force stays in place, so any thread may run any step of a
  // phase (parallel_steal): thread t's lists are only where it starts. Each
  // sweep step is then whole ledger blocks of its list (kLedgerBlock),
  // which the thread books as soon as it has swept them.
  bool pieces = false;
  std::size_t threads() const { return after.size(); }
};

// The ledger's sums are taken per block of this many slots of a list
// (ContactForces::kPairBlock is this one constant). The two passes' steps:
// grain slots in pieces of one or more blocks (from slot 0 of their list),
// large slots a block a step, particle groups in pieces too. About
// kPiecesPerThread pieces a thread, so that a thread that finishes early
// finds pieces left to take, and at most kMaxBlocksPerPiece blocks (about
// 20 us of sweeping), so that taking one costs nothing beside it.
inline constexpr std::size_t kLedgerBlock = 1024;
inline constexpr std::size_t kPiecesPerThread = 8;
inline constexpr std::size_t kMaxBlocksPerPiece = 4;

// The choice: waves when each of `tasks` threads has at least
// slots_for_waves() pair slots (default 32,768: 0.75 MB of forces, which
// wait in its L2 anyway), pieces below (on two threads 10–15 % faster at
// 5,000 grains and 2–4 % at 20,000, where a wave's cross-thread rows cost
// more than the ring saves). The tests lower the threshold to 0 to run
// waves on small scenes, the benchmark sets it either way.
bool waves_pay(std::size_t slots, int tasks);
std::size_t slots_for_waves();
void set_slots_for_waves(std::size_t slots);

// The two passes in pieces, for `pg` grain slots, `pl` large slots and
// `groups` particle groups on T threads.
SweepSchedule plan_pieces(std::size_t pg, std::size_t pl, std::size_t groups, std::size_t T);

// `rows_per_wave` particles a wave (0: pieces); the particles are cut into
// `threads` contiguous ranges of whole groups of `group`
// (ParticleSums::kGroup); large[i] marks the large particles. Throws
// std::logic_error if a small grain's row lists a partner before it.
SweepSchedule plan_sweeps(const PairList& grains, std::size_t large_slots, const std::vector<std::uint8_t>& large,
                          std::size_t particles, std::size_t group, int threads, std::size_t rows_per_wave);

// Both layouts put the large slots first, [0, pl), then the zero slot.
void place_large_slots(SweepSchedule& s, std::size_t pg, std::size_t pl);

}  // namespace crater::sim
