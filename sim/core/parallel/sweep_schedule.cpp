#include "sim/core/parallel/sweep_schedule.hpp"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>

#include "sim/core/parallel/wave_schedule.hpp"

namespace crater::sim {

namespace {

std::atomic<std::size_t> g_slots_for_waves{32768};

std::uint32_t u32(std::size_t v) { return static_cast<std::uint32_t>(v); }

// Items [0, n) cut into pieces of `piece`, thread t starting on the t-th
// share of the pieces: push(t, begin, end) for each, in order.
template <class Push>
void share_pieces(std::size_t n, std::size_t piece, std::size_t T, Push&& push) {
  const std::size_t pieces = (n + piece - 1) / piece;
  for (std::size_t t = 0; t < T; ++t)
    for (std::size_t q = pieces * t / T; q < pieces * (t + 1) / T; ++q)
      push(t, q * piece, std::min(n, (q + 1) * piece));
}

}  // namespace

void place_large_slots(SweepSchedule& s, std::size_t pg, std::size_t pl) {
  s.place.assign(pg + pl + 1, 0);
  for (std::size_t k = 0; k < pl; ++k) s.place[pg + k] = u32(k);
  s.place[pg + pl] = u32(pl);
}

SweepSchedule plan_pieces(std::size_t pg, std::size_t pl, std::size_t groups, std::size_t T) {
  SweepSchedule s;
  s.before.resize(T);
  s.after.resize(T);
  s.pieces = true;
  place_large_slots(s, pg, pl);
  for (std::size_t k = 0; k < pg; ++k) s.place[k] = u32(pl + 1 + k);
  const std::size_t pieces = kPiecesPerThread * T;
  const std::size_t blocks = std::clamp<std::size_t>(pg / (pieces * kLedgerBlock), 1, kMaxBlocksPerPiece);
  share_pieces(pg, blocks * kLedgerBlock, T, [&](std::size_t t, std::size_t b, std::size_t e) {
    s.before[t].push_back({SweepStep::GrainSlots, u32(b), u32(e), u32(pl + 1 + b)});
  });
  share_pieces(pl, kLedgerBlock, T, [&](std::size_t t, std::size_t b, std::size_t e) {
    s.before[t].push_back({SweepStep::LargeSlots, u32(b), u32(e), u32(b)});
  });
  share_pieces(groups, std::max<std::size_t>(1, groups / pieces), T, [&](std::size_t t, std::size_t b, std::size_t e) {
    s.after[t].push_back({SweepStep::SumGroups, u32(b), u32(e), 0});
  });
  s.buffer_slots = pg + pl + 1;
  return s;
}

std::size_t slots_for_waves() { return g_slots_for_waves.load(std::memory_order_relaxed); }
void set_slots_for_waves(std::size_t slots) { g_slots_for_waves.store(slots); }

bool waves_pay(std::size_t slots, int tasks) {
  return slots >= slots_for_waves() * static_cast<std::size_t>(std::max(tasks, 1));
}

SweepSchedule plan_sweeps(const PairList& g, std::size_t large_slots, const std::vector<std::uint8_t>& large,
                          std::size_t n, std::size_t group, int threads, std::size_t rows_per_wave) {
  if (g.rows() != n || large.size() != n)
    throw std::logic_error("plan_sweeps: " + std::to_string(g.rows()) + " rows and " + std::to_string(large.size()) +
                           " large marks for " + std::to_string(n) + " particles");
  const std::size_t groups = (n + group - 1) / group;
  const std::size_t T = std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), groups));
  if (rows_per_wave == 0) return plan_pieces(g.pairs(), large_slots, groups, T);
  return plan_waves(g, large_slots, large, n, group, T, rows_per_wave);
}

}  // namespace crater::sim
