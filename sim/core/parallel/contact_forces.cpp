#include "sim/core/parallel/contact_forces.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/core/parallel/pair_sweep.hpp"
#include "sim/core/parallel/particle_sums.hpp"
#include "sim/core/parallel/thread_pool.hpp"

namespace crater::sim {

void ContactForces::index(const NeighbourList& lists, const Particles& p, int tasks) {
  const std::size_t n = p.size();
  const Kind* kind = p.kind.data();
  const double* inv_mass = p.inv_mass.data();
  const PairList& g = lists.grains();
  const PairList& l = lists.large();
  const std::size_t pg = g.pairs(), pl = l.pairs(), slots = pg + pl;
  const auto owners = [](const PairList& list, std::vector<std::uint32_t>& owner) {
    owner.resize(list.pairs());
    for (std::size_t r = 0; r < list.rows(); ++r)
      std::fill(owner.begin() + list.row_start[r], owner.begin() + list.row_start[r + 1], list.row_particle[r]);
  };
  owners(g, owner_grains_);
  owners(l, owner_large_);
  slot_class_.resize(slots);
  m_eff_.resize(slots);
  rsum_.resize(slots);
  // What a slot's pair is made of, fixed until the next build: its class,
  // effective mass and contact distance (the grain list's slots, then the large).
  const auto describe = [&](const PairList& list, const std::vector<std::uint32_t>& owner, std::size_t offset) {
    for (std::size_t k = 0; k < list.pairs(); ++k) {
      const std::uint32_t i = owner[k], j = list.partner[k];
      slot_class_[offset + k] = static_cast<std::uint8_t>(contact_class(kind[i], kind[j]));
      m_eff_[offset + k] = 1.0 / (inv_mass[i] + inv_mass[j]);
      rsum_[offset + k] = p.radius[i] + p.radius[j];
    }
  };
  describe(g, owner_grains_, 0);
  describe(l, owner_large_, pg);
  other_class_.clear();
  for (std::size_t k = 0; k < slots; ++k)
    if (slot_class_[k] != static_cast<std::uint8_t>(ContactClass::GrainGrain))
      other_class_.push_back(static_cast<std::uint32_t>(k));
  // Grain rows are every particle's, in order (NeighbourList::build), so a
  // particle's own slots are its row.
  if (g.rows() != n)
    throw std::logic_error("ContactForces: the grain list has " + std::to_string(g.rows()) + " rows for " +
                           std::to_string(n) + " particles (lists not rebuilt after a change of particles)");
  constexpr std::size_t G = ParticleSums::kGroup;
  schedule_ = plan_sweeps(g, pl, lists.large_marks(), n, G, tasks, waves_pay(slots, tasks) ? wave_rows_ : 0);
  const std::vector<std::uint32_t>& place = schedule_.place;
  // Each particle's entries, in the order pass 2 sums them: its own row, the
  // grain slots it is the partner of, then the projectile rows' (ascending),
  // laid out by group and round (ParticleSums), padded with the zero slot;
  // each names where its slot's force waits.
  std::vector<std::uint32_t> count(n, 0);
  for (std::size_t q = 0; q < n; ++q) count[q] = g.row_start[q + 1] - g.row_start[q];
  for (std::size_t k = 0; k < pg; ++k) ++count[g.partner[k]];
  for (std::size_t k = 0; k < pl; ++k) ++count[owner_large_[k]], ++count[l.partner[k]];
  const std::size_t groups = (n + G - 1) / G;
  group_start_.assign(groups + 1, 0);
  for (std::size_t q = 0; q < groups; ++q) {
    const auto most = *std::max_element(count.begin() + q * G, count.begin() + std::min(n, q * G + G));
    group_start_[q + 1] = group_start_[q] + static_cast<std::uint32_t>(G * most);
  }
  entry_.assign(group_start_[groups], place[slots] << 1);  // the zero slot
  std::fill(count.begin(), count.end(), 0);
  const auto add = [&](std::size_t q, std::size_t k, std::uint32_t partner) {
    entry_[group_start_[q / G] + G * count[q]++ + q % G] = place[k] << 1 | partner;
  };
  for (std::size_t k = 0; k < pg; ++k) add(owner_grains_[k], k, 0u);
  for (std::size_t k = 0; k < pg; ++k) add(g.partner[k], k, 1u);
  for (std::size_t k = 0; k < pl; ++k) add(owner_large_[k], pg + k, 0u), add(l.partner[k], pg + k, 1u);
  slot_force_.assign(3 * schedule_.buffer_slots, 0.0);  // the zero slot stays zero
  generation_ = lists.generation();
  particles_ = n;
}

void ContactForces::book_block(std::size_t begin, std::size_t end, BlockSums& sums) const {
  // Grain-grain slots (nearly all) into eight partial sums per channel, slot
  // begin + 8m + l into partial l, then the eight in order; the other
  // classes' slots (floor, walls, projectile) one by one in slot order. The
  // same bits on any machine, and no chain of additions through one memory
  // cell (summing slot by slot into sums[class] cost a sixth of a ledger
  // step). A slot of another class adds +0 to a partial, which changes no
  // bit of a sum that starts at +0.
  constexpr std::size_t L = 8;
  constexpr auto grain = static_cast<std::uint8_t>(ContactClass::GrainGrain);
  double normal[L] = {}, tangential[L] = {}, elastic[L] = {};
  const std::uint8_t* cls = slot_class_.data();
  const double* nw = normal_work_.data();
  const double* tw = tangential_work_.data();
  const double* el = elastic_.data();
  const auto add = [&](std::size_t at, std::size_t l) {
    const bool mine = cls[at] == grain;
    normal[l] += mine ? nw[at] : 0.0;
    tangential[l] += mine ? tw[at] : 0.0;
    elastic[l] += mine ? el[at] : 0.0;
  };
  std::size_t k = begin;
  for (; k + L <= end; k += L)
    for (std::size_t l = 0; l < L; ++l) add(k + l, l);
  for (std::size_t l = 0; k < end; ++k, ++l) add(k, l);  // the block's last, short run
  constexpr int g = static_cast<int>(ContactClass::GrainGrain);
  for (std::size_t l = 0; l < L; ++l) {
    sums.normal[g] += normal[l];
    sums.tangential[g] += tangential[l];
    sums.elastic[g] += elastic[l];
  }
  const auto first = std::lower_bound(other_class_.begin(), other_class_.end(), begin);
  for (auto it = first; it != other_class_.end() && *it < end; ++it) {
    const int c = cls[*it];
    sums.normal[c] += nw[*it];
    sums.tangential[c] += tw[*it];
    sums.elastic[c] += el[*it];
  }
}

double ContactForces::compute(NeighbourList& lists, const Particles& particles, const ForcePass& pass) {
  const Box& box = *pass.box;
  const Material& material = *pass.material;
  const double dt = pass.dt;
  const int threads = pass.threads;
  LedgerSums* sums = pass.ledger;
  if (pass.next && !pass.closing) throw std::logic_error("ContactForces: the fused kick-drift needs the closing kick");
  const std::size_t n = particles.size();
  const int tasks = parallel_tasks(threads, n, items_per_thread());  // as parallel_for shares out the particles
  if (generation_ != lists.generation() || particles_ != n || static_cast<int>(schedule_.threads()) != tasks)
    index(lists, particles, tasks);
  PairList& g = lists.grains();
  PairList& l = lists.large();
  const std::size_t pg = g.pairs(), pl = l.pairs();
  const bool ledger = pass.kernel.ledger;
  if (ledger)
    for (auto* v : {&normal_work_, &tangential_work_, &elastic_}) v->resize(pg + pl);

  const auto sweep_of = [&](PairList& list, const std::vector<std::uint32_t>& owner, const ContactLaw& law,
                            std::size_t offset) {
    PairSweep s;
    s.owner = owner.data();
    s.partner = list.partner.data();
    s.history = list.history.data();
    s.x = particles.x.data();
    s.y = particles.y.data();
    s.vx = particles.vx.data();
    s.vy = particles.vy.data();
    s.spin = spin_.data();
    s.rsum = rsum_.data() + offset;
    s.period = box.periodic_x ? box.width : 0.0;
    s.half_period = box.periodic_x ? 0.5 * box.width : HUGE_VAL;
    s.kn = law.kn, s.kt = law.kt, s.gamma_n = law.gamma_n, s.gamma_t = law.gamma_t, s.mu = law.mu, s.dt = dt;
    s.m_eff = m_eff_.data() + offset;
    if (ledger) {
      s.normal_work = normal_work_.data() + offset;
      s.tangential_work = tangential_work_.data() + offset;
      s.elastic = elastic_.data() + offset;
    }
    return s;
  };
  // Each particle's rim speed ω r, once, instead of both factors gathered per
  // pair (the same product the kick-drift stores when it is fresh).
  if (!pass.rim_speeds_stored || spin_.size() != n) {
    spin_.resize(n);
    const double* omega = particles.omega.data();
    const double* radius = particles.radius.data();
    double* spin = spin_.data();
    parallel_for(threads, n, items_per_thread(), [&](std::size_t begin, std::size_t end, int) {
      for (std::size_t i = begin; i < end; ++i) spin[i] = omega[i] * radius[i];
    });
  }
  const PairSweep sweeps[2] = {sweep_of(g, owner_grains_, material.grain, 0),
                               sweep_of(l, owner_large_, material.projectile, pg)};
  ParticleSums sum;  // pass 2: each particle's slots in a fixed order, then the closing kick
  sum.group_start = group_start_.data();
  sum.entry = entry_.data();
  sum.slot_force = slot_force_.data();
  sum.radius = particles.radius.data();
  sum.out = pass.out;
  sum.closing = pass.closing;
  sum.next = pass.next;
  sum.particles = n;
  const auto sweep = [&](const SweepStep& step) {
    PairSweep s = sweeps[step.kind == SweepStep::LargeSlots ? 1 : 0];
    s.force = slot_force_.data() + 3 * std::size_t{step.at};
    s.force_first = step.begin;
    sweep_pairs(pass.kernel, s, step.begin, step.end);
  };
  const auto run = [&](const std::vector<SweepStep>& steps) {
    double worst = 0.0;
    for (const SweepStep& step : steps) {
      if (step.kind == SweepStep::SumGroups)
        worst = std::max(worst, sum_particles(sum, step.begin, step.end));
      else
        sweep(step);
    }
    return worst;
  };
  // The ledger's blocks: the grain list's, then the large list's.
  const std::size_t blocks_g = (pg + kPairBlock - 1) / kPairBlock;
  const std::size_t blocks = blocks_g + (pl + kPairBlock - 1) / kPairBlock;
  const auto book = [&](std::size_t ub) {
    const bool large = ub >= blocks_g;
    const std::size_t first = (large ? ub - blocks_g : ub) * kPairBlock;
    const std::size_t last = std::min(first + kPairBlock, large ? pl : pg);
    const std::size_t offset = large ? pg : 0;
    book_block(offset + first, offset + last, block_sums_[ub]);
  };
  if (ledger) block_sums_.assign(blocks, BlockSums{});
  const auto T = static_cast<int>(schedule_.threads());
  worst_of_.assign(schedule_.threads(), 0.0);
  if (schedule_.pieces) {
    // Two passes, every force in place: a thread that is done with its own
    // pieces takes the others' (parallel_steal). A sweep piece is whole
    // ledger blocks, booked while its work terms are still in cache.
    const auto& before = schedule_.before;
    const auto& after = schedule_.after;
    parallel_steal(
        T, [&](std::size_t v) { return before[v].size(); },
        [&](int, std::size_t v, std::size_t k) {
          const SweepStep& step = before[v][k];
          sweep(step);
          if (!ledger) return;
          const std::size_t first = step.kind == SweepStep::LargeSlots ? blocks_g : 0;
          for (std::size_t b = step.begin / kPairBlock; b * kPairBlock < step.end; ++b) book(first + b);
        });
    parallel_steal(
        T, [&](std::size_t v) { return after[v].size(); },
        [&](int t, std::size_t v, std::size_t k) {
          const SweepStep& step = after[v][k];
          double& worst = worst_of_[static_cast<std::size_t>(t)];
          worst = std::max(worst, sum_particles(sum, step.begin, step.end));
        });
  } else {
    // Before any particle moves: every thread's rows read across threads,
    // its share of the projectile slots and its first wave's sweeps; then
    // each thread's waves (the end of a parallel_for is the barrier).
    parallel_for(T, schedule_.threads(), 1, [&](std::size_t begin, std::size_t end, int) {
      for (std::size_t t = begin; t < end; ++t) run(schedule_.before[t]);
    });
    parallel_for(T, schedule_.threads(), 1, [&](std::size_t begin, std::size_t end, int) {
      for (std::size_t t = begin; t < end; ++t) worst_of_[t] = run(schedule_.after[t]);
    });
    if (ledger)
      parallel_for(threads, blocks, std::max<std::size_t>(1, items_per_thread() / kPairBlock),
                   [&](std::size_t b_begin, std::size_t b_end, int) {
                     for (std::size_t ub = b_begin; ub < b_end; ++ub) book(ub);
                   });
  }
  if (ledger)
    for (const BlockSums& bs : block_sums_)  // over the blocks in order: the same bits on any threads
      for (int c = 0; c < kNumContactClasses; ++c) {
        sums->normal_dissipation[c] += bs.normal[c];
        sums->tangential_dissipation[c] += bs.tangential[c];
        sums->elastic[c] += bs.elastic[c];
      }
  return *std::max_element(worst_of_.begin(), worst_of_.end());  // the same whatever the cut
}

std::size_t ContactForces::bytes() const {
  const auto b = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t plan = b(schedule_.place);
  for (const auto* side : {&schedule_.before, &schedule_.after})
    for (const auto& steps : *side) plan += b(steps);
  return b(owner_grains_) + b(owner_large_) + b(slot_class_) + b(other_class_) + b(group_start_) + b(entry_) + b(m_eff_) + b(rsum_) + b(spin_) +
         b(slot_force_) + b(normal_work_) + b(tangential_work_) + b(elastic_) + b(block_sums_) + b(worst_of_) + plan;
}

}  // namespace crater::sim
