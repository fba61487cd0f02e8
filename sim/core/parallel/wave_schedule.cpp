#include "sim/core/parallel/wave_schedule.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace crater::sim {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// A run of grain slots a wave sweeps, by its place in the thread's sweep order.
struct RingRun {
  std::uint32_t begin, end, seq;
};

std::uint32_t u32(std::size_t v) { return static_cast<std::uint32_t>(v); }

// Thread t's share of the large slots, swept before.
void sweep_large_share(SweepSchedule& s, std::size_t pl, std::size_t t, std::size_t T) {
  const std::size_t lb = pl * t / T, le = pl * (t + 1) / T;
  if (le > lb) s.before[t].push_back({SweepStep::LargeSlots, u32(lb), u32(le), u32(lb)});
}

// fn(q, r) for each maximal run [q, r) of rows in [begin, end) whose `before` mark is `mark`.
template <class Fn>
void for_each_run(const std::vector<std::uint8_t>& before, std::size_t begin, std::size_t end, std::uint8_t mark,
                  Fn&& fn) {
  for (std::size_t q = begin; q < end;) {
    if (before[q] != mark) {
      ++q;
      continue;
    }
    std::size_t r = q;
    while (r < end && before[r] == mark) ++r;
    fn(q, r);
    q = r;
  }
}

}  // namespace

SweepSchedule plan_waves(const PairList& g, std::size_t pl, const std::vector<std::uint8_t>& large, std::size_t n,
                         std::size_t group, std::size_t T, std::size_t rows_per_wave) {
  const std::size_t pg = g.pairs();
  const std::size_t groups = (n + group - 1) / group;
  const auto group_of_thread = [&](std::size_t t) { return groups * t / T; };
  const auto first_of_thread = [&](std::size_t t) { return std::min(n, group_of_thread(t) * group); };

  SweepSchedule s;
  s.before.resize(T);
  s.after.resize(T);
  // The buffer: the large slots, the zero slot, the grain slots swept
  // before, then each thread's ring.
  place_large_slots(s, pg, pl);
  std::size_t next_free = pl + 1;

  // A row is swept before if it reads another thread's particle or is a large grain's.
  std::vector<std::uint8_t> before(n, 0);
  // Each particle's last wave-swept row that reads it (kNone: none), and the
  // earliest place in its thread's sweep order of a wave-swept slot it sums.
  std::vector<std::uint32_t> last_reader(n, kNone), first_slot(n, kNone);
  std::vector<std::uint32_t> seq(pg, kNone);
  for (std::size_t t = 0; t < T; ++t) {
    const std::size_t P = first_of_thread(t), Q = first_of_thread(t + 1);
    std::uint32_t order = 0;
    for (std::size_t q = P; q < Q; ++q) {
      bool shared = large[q] != 0;
      for (std::size_t k = g.row_start[q]; k < g.row_start[q + 1]; ++k) {
        const std::uint32_t j = g.partner[k];
        if (!large[q] && j <= q)
          throw std::logic_error("plan_sweeps: the row of grain " + std::to_string(q) + " lists partner " +
                                 std::to_string(j) + ", not after it");
        shared = shared || j < P || j >= Q;
      }
      before[q] = shared ? 1 : 0;
      if (shared) continue;
      const auto note = [&](std::uint32_t p, std::uint32_t k) {
        last_reader[p] = last_reader[p] == kNone ? u32(q) : std::max(last_reader[p], u32(q));
        first_slot[p] = std::min(first_slot[p], seq[k]);
      };
      for (std::size_t k = g.row_start[q]; k < g.row_start[q + 1]; ++k) {
        seq[k] = order++;
        note(u32(q), u32(k));
        note(g.partner[k], u32(k));
      }
    }
  }

  // Before: each thread's runs of shared rows, packed, and its share of the large slots.
  for (std::size_t t = 0; t < T; ++t) {
    for_each_run(before, first_of_thread(t), first_of_thread(t + 1), 1, [&](std::size_t q, std::size_t r) {
      const std::uint32_t b = g.row_start[q], e = g.row_start[r];
      if (e == b) return;
      s.before[t].push_back({SweepStep::GrainSlots, b, e, u32(next_free)});
      for (std::uint32_t k = b; k < e; ++k) s.place[k] = u32(next_free + (k - b));
      next_free += e - b;
    });
    sweep_large_share(s, pl, t, T);
  }

  // The waves: sweep a wave's rows, then sum every group from the last one
  // summed on whose particles no unswept row reads.
  for (std::size_t t = 0; t < T; ++t) {
    const std::size_t P = first_of_thread(t), Q = first_of_thread(t + 1);
    const std::size_t g_end = group_of_thread(t + 1);
    std::size_t g_next = group_of_thread(t);
    std::vector<RingRun> runs;
    std::vector<SweepStep> steps;  // the sums, and each sweep as an index into runs
    std::uint32_t swept = 0;       // slots swept so far, in sweep order
    std::size_t ring = 0;          // the most slots a sum needs kept
    const auto sum_ready = [&](std::size_t rows_swept) {
      const std::size_t from = g_next;
      std::uint32_t earliest = kNone;
      for (; g_next < g_end; ++g_next) {
        bool ready = true;
        std::uint32_t need = kNone;
        for (std::size_t p = g_next * group; p < std::min(n, g_next * group + group); ++p) {
          ready = ready && (last_reader[p] == kNone || last_reader[p] < rows_swept);
          need = std::min(need, first_slot[p]);
        }
        if (!ready) break;
        earliest = std::min(earliest, need);
      }
      if (g_next == from) return;
      steps.push_back({SweepStep::SumGroups, u32(from), u32(g_next), 0});
      if (earliest != kNone) ring = std::max<std::size_t>(ring, swept - earliest);
    };
    for (std::size_t c = P; c < Q;) {
      const std::size_t wave_end = std::min(Q, c + rows_per_wave);
      for_each_run(before, c, wave_end, 0, [&](std::size_t q, std::size_t r) {
        const std::uint32_t b = g.row_start[q], e = g.row_start[r];
        if (e == b) return;
        steps.push_back({SweepStep::GrainSlots, u32(runs.size()), 0, 0});
        runs.push_back({b, e, swept});
        swept += e - b;
      });
      sum_ready(wave_end);
      c = wave_end;
    }
    sum_ready(Q);  // every row is swept now
    if (g_next != g_end) throw std::logic_error("plan_sweeps: a group was never ready");
    // The ring: slot number m of the sweep order waits at ring place m mod R.
    const std::size_t R = std::min<std::size_t>(swept, (ring + 7) / 8 * 8);
    const std::size_t base = next_free;
    next_free += R;
    s.ring_slots += R;
    for (std::size_t q = P; q < Q; ++q)
      if (!before[q])
        for (std::size_t k = g.row_start[q]; k < g.row_start[q + 1]; ++k) s.place[k] = u32(base + seq[k] % R);
    // Sweeps only read the particles, so the first wave's (all up to the
    // first sum) go before too: this thread has work while another sweeps
    // its rows that read across, which are few but slow (their particles
    // were just written on the other core).
    bool summed = false;
    for (const SweepStep& step : steps) {
      if (step.kind == SweepStep::SumGroups) {
        s.after[t].push_back(step);
        summed = true;
        continue;
      }
      const RingRun& run = runs[step.begin];
      // A run that wraps round the ring is swept in two pieces.
      for (std::uint32_t b = run.begin; b < run.end;) {
        const std::size_t at = (run.seq + (b - run.begin)) % R;
        const std::uint32_t e = u32(std::min<std::size_t>(run.end, b + (R - at)));
        (summed ? s.after[t] : s.before[t]).push_back({SweepStep::GrainSlots, b, e, u32(base + at)});
        b = e;
      }
    }
  }
  s.buffer_slots = next_free;
  return s;
}

}  // namespace crater::sim
