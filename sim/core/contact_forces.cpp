#include "sim/core/contact_forces.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/core/pair_sweep.hpp"
#include "sim/core/thread_pool.hpp"

namespace crater::sim {

void ContactForces::index(const NeighbourList& lists, const Particles& p) {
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
  for (std::size_t k = 0; k < pg; ++k) {
    const std::uint32_t i = owner_grains_[k], j = g.partner[k];
    slot_class_[k] = static_cast<std::uint8_t>(contact_class(kind[i], kind[j]));
    m_eff_[k] = 1.0 / (inv_mass[i] + inv_mass[j]);
  }
  for (std::size_t k = 0; k < pl; ++k) {
    const std::uint32_t i = owner_large_[k], j = l.partner[k];
    slot_class_[pg + k] = static_cast<std::uint8_t>(contact_class(kind[i], kind[j]));
    m_eff_[pg + k] = 1.0 / (inv_mass[i] + inv_mass[j]);
  }
  // Grain rows are every particle's, in order (NeighbourList::build), so a
  // particle's own slots are its row: pass 2 reads them from row_start.
  if (g.rows() != n)
    throw std::logic_error("ContactForces: the grain list has " + std::to_string(g.rows()) + " rows for " +
                           std::to_string(n) + " particles (lists not rebuilt after a change of particles)");
  // The rest, in ascending slot order (the order pass 2 sums them in): the
  // grain slots each particle is the partner of, then the projectile rows'.
  incidence_start_.assign(n + 1, 0);
  for (std::size_t k = 0; k < pg; ++k) ++incidence_start_[g.partner[k] + 1];
  for (std::size_t k = 0; k < pl; ++k) ++incidence_start_[owner_large_[k] + 1], ++incidence_start_[l.partner[k] + 1];
  for (std::size_t q = 0; q < n; ++q) incidence_start_[q + 1] += incidence_start_[q];
  incidence_.resize(incidence_start_[n]);
  std::vector<std::uint32_t> fill(incidence_start_.begin(), incidence_start_.end() - 1);
  for (std::size_t k = 0; k < pg; ++k) incidence_[fill[g.partner[k]]++] = static_cast<std::uint32_t>(k << 1 | 1u);
  for (std::size_t k = 0; k < pl; ++k) {
    incidence_[fill[owner_large_[k]]++] = static_cast<std::uint32_t>((pg + k) << 1);
    incidence_[fill[l.partner[k]]++] = static_cast<std::uint32_t>((pg + k) << 1 | 1u);
  }
  slot_force_.resize(3 * slots);
  generation_ = lists.generation();
  particles_ = n;
}

void ContactForces::compute(int kernel_bits, NeighbourList& lists, const Particles& particles, const Box& box,
                            const Material& material, double dt, int threads, LedgerSums* sums, KernelForce* out,
                            const ClosingKick* closing) {
  const std::size_t n = particles.size();
  if (generation_ != lists.generation() || particles_ != n) index(lists, particles);
  PairList& g = lists.grains();
  PairList& l = lists.large();
  const std::size_t pg = g.pairs(), pl = l.pairs();
  const bool ledger = (kernel_bits & 1) != 0;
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
    s.omega = particles.omega.data();
    s.radius = particles.radius.data();
    s.period = box.periodic_x ? box.width : 0.0;
    s.half_period = box.periodic_x ? 0.5 * box.width : HUGE_VAL;
    s.kn = law.kn, s.kt = law.kt, s.gamma_n = law.gamma_n, s.gamma_t = law.gamma_t, s.mu = law.mu, s.dt = dt;
    s.m_eff = m_eff_.data() + offset;
    s.force = slot_force_.data() + 3 * offset;
    if (ledger) {
      s.normal_work = normal_work_.data() + offset;
      s.tangential_work = tangential_work_.data() + offset;
      s.elastic = elastic_.data() + offset;
    }
    return s;
  };
  const PairSweep sweeps[2] = {sweep_of(g, owner_grains_, material.grain, 0),
                               sweep_of(l, owner_large_, material.projectile, pg)};
  const std::size_t blocks_g = (pg + kPairBlock - 1) / kPairBlock;
  const std::size_t blocks = blocks_g + (pl + kPairBlock - 1) / kPairBlock;
  if (ledger) block_sums_.assign(blocks, BlockSums{});
  const double* slot = slot_force_.data();
  const std::uint32_t* own = g.row_start.data();
  const double* radius = particles.radius.data();
  const std::uint32_t* start = incidence_start_.data();
  const std::uint32_t* inc = incidence_.data();
  parallel_for(threads, blocks, std::max<std::size_t>(1, items_per_thread() / kPairBlock), [&](std::size_t b_begin, std::size_t b_end, int) {
    for (std::size_t ub = b_begin; ub < b_end; ++ub) {
      const bool large = ub >= blocks_g;
      const std::size_t first = (large ? ub - blocks_g : ub) * kPairBlock;
      const std::size_t last = std::min(first + kPairBlock, large ? pl : pg);
      sweep_pairs(kernel_bits, sweeps[large ? 1 : 0], first, last);
      if (ledger) {
        BlockSums& bs = block_sums_[ub];
        const std::size_t offset = large ? pg : 0;
        for (std::size_t k = offset + first; k < offset + last; ++k) {
          const int c = slot_class_[k];
          bs.normal[c] += normal_work_[k];
          bs.tangential[c] += tangential_work_[k];
          bs.elastic[c] += elastic_[k];
        }
      }
    }
  });
  // Pass 2: each particle's slots in a fixed order (the force on the
  // partner j is the opposite of the slot's; both torques are −r F_t).
  parallel_for(threads, n, items_per_thread(), [&](std::size_t p_begin, std::size_t p_end, int) {
    for (std::size_t p = p_begin; p < p_end; ++p) {
      double sx = 0.0, sy = 0.0, st = 0.0;
      for (std::uint32_t k = own[p]; k < own[p + 1]; ++k) {
        const double* f = slot + 3 * static_cast<std::size_t>(k);
        sx += f[0];
        sy += f[1];
        st += f[2];
      }
      for (std::uint32_t e = start[p]; e < start[p + 1]; ++e) {
        const double* f = slot + 3 * static_cast<std::size_t>(inc[e] >> 1);
        const double sign = (inc[e] & 1u) ? -1.0 : 1.0;
        sx += sign * f[0];
        sy += sign * f[1];
        st += f[2];
      }
      out[p] = KernelForce{sx, sy, -radius[p] * st, 0.0};
      if (closing) closing->apply(p, out[p]);
    }
  });
  if (ledger)
    for (const BlockSums& bs : block_sums_)
      for (int c = 0; c < kNumContactClasses; ++c) {
        sums->normal_dissipation[c] += bs.normal[c];
        sums->tangential_dissipation[c] += bs.tangential[c];
        sums->elastic[c] += bs.elastic[c];
      }
}

std::size_t ContactForces::bytes() const {
  const auto b = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return b(owner_grains_) + b(owner_large_) + b(slot_class_) + b(incidence_start_) + b(incidence_) + b(m_eff_) +
         b(slot_force_) + b(normal_work_) + b(tangential_work_) + b(elastic_) + b(block_sums_);
}

}  // namespace crater::sim
