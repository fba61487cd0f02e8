#include "sim/protocols/bed_structure.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <fmt/core.h>
#include "sim/core/parallel/thread_pool.hpp"
#include "sim/protocols/surface.hpp"

namespace crater::sim {

namespace {

// Particles binned in square cells of side `cell` (periodic in x when the box
// is), for searches around a point out to a few cells. A projectile is not
// binned (it would need a search as wide as itself from every grain): around()
// visits the few of them directly.
class CellGrid {
 public:
  CellGrid(const Particles& p, const Box& box, double cell) : p_(p), box_(box) {
    double ylo = HUGE_VAL, yhi = -HUGE_VAL, xlo = HUGE_VAL, xhi = -HUGE_VAL;
    for (std::size_t i = 0; i < p.size(); ++i) {
      ylo = std::min(ylo, p.y[i]), yhi = std::max(yhi, p.y[i]);
      xlo = std::min(xlo, p.x[i]), xhi = std::max(xhi, p.x[i]);
    }
    if (p.size() == 0) ylo = yhi = xlo = xhi = 0.0;
    if (box.periodic_x) {
      x0_ = box.x_min;
      nx_ = std::max(1, static_cast<int>(std::floor(box.width / cell)));
      cw_ = box.width / nx_;
    } else {
      x0_ = xlo;
      nx_ = static_cast<int>(std::floor((xhi - xlo) / cell)) + 1;
      cw_ = cell;
    }
    y0_ = ylo;
    ch_ = cell;
    ny_ = static_cast<int>(std::floor((yhi - ylo) / cell)) + 1;
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    std::vector<std::size_t> cell_of(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] == Kind::Projectile) {
        projectiles_.push_back(static_cast<std::uint32_t>(i));
        continue;
      }
      cell_of[i] = index(column(p.x[i]), row(p.y[i]));
      ++start_[cell_of[i] + 1];
    }
    for (std::size_t c = 0; c + 1 < start_.size(); ++c) start_[c + 1] += start_[c];
    items_.resize(start_.back());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] != Kind::Projectile) items_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }

  // Calls f(j, dx, dy) (minimum image, from the point to particle j) for every
  // particle in the cells within `rings` cells of the point's cell, and for
  // every projectile.
  template <class F>
  void around(double x, double y, int rings, F&& f) const {
    for (std::uint32_t j : projectiles_) f(j, box_.wrap_dx(p_.x[j] - x), p_.y[j] - y);
    const int cx = column(x), cy = row(y);
    const int span_x = box_.periodic_x ? std::min(rings, (nx_ - 1) / 2) : rings;
    for (int gy = std::max(0, cy - rings); gy <= std::min(ny_ - 1, cy + rings); ++gy)
      for (int ox = -span_x; ox <= span_x; ++ox) {
        int gx = cx + ox;
        if (box_.periodic_x) {
          gx = ((gx % nx_) + nx_) % nx_;
        } else if (gx < 0 || gx >= nx_) {
          continue;
        }
        const std::size_t c = index(gx, gy);
        for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) {
          const std::uint32_t j = items_[k];
          f(j, box_.wrap_dx(p_.x[j] - x), p_.y[j] - y);
        }
      }
  }
  double cell() const { return std::min(cw_, ch_); }
  // Every cell is searched with this many rings.
  int rings_for_all() const { return std::max(nx_, ny_); }

 private:
  int column(double x) const { return std::clamp(static_cast<int>(std::floor((x - x0_) / cw_)), 0, nx_ - 1); }
  int row(double y) const { return std::clamp(static_cast<int>(std::floor((y - y0_) / ch_)), 0, ny_ - 1); }
  std::size_t index(int gx, int gy) const { return static_cast<std::size_t>(gy) * nx_ + gx; }

  const Particles& p_;
  const Box& box_;
  double x0_ = 0, y0_ = 0, cw_ = 1, ch_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::size_t> start_;
  std::vector<std::uint32_t> items_;
  std::vector<std::uint32_t> projectiles_;
};

double largest_radius(const Particles& p) {
  double r = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] != Kind::Projectile) r = std::max(r, p.radius[i]);
  return r;
}

bool is_free_grain(const Particles& p, std::size_t i) { return p.kind[i] == Kind::Grain; }

}  // namespace

GrainStructure grain_structure(const Particles& p, const Box& box, int threads) {
  const std::size_t n = p.size();
  GrainStructure g;
  g.contacts.assign(n, 0);
  g.neighbours.assign(n, 0);
  g.local_packing.assign(n, 0.0);
  g.psi6.assign(n, 0.0);
  g.overlap.assign(n, 0.0);
  if (n == 0) return g;
  // Cells large enough for the ψ6 cutoff of the two largest grains (the
  // ball is visited directly), searched out to the kernel's 3 widths.
  const double r_max = largest_radius(p);
  const double cutoff_reach = kNeighbourFactor * 2.0 * r_max;
  const CellGrid grid(p, box, std::max(cutoff_reach, 0.5));
  const int rings_kernel = static_cast<int>(std::ceil(3.0 * kCoarseWidth / grid.cell()));
  const double norm = 1.0 / (2.0 * std::numbers::pi * kCoarseWidth * kCoarseWidth);
  const double inv_2w2 = 1.0 / (2.0 * kCoarseWidth * kCoarseWidth);
  std::vector<std::complex<double>> psi(n, {0.0, 0.0});
  // Each grain writes only its own outputs, and each range of grains its own
  // list of ψ6 partners, joined in grain order: any thread count gives the
  // same bits.
  const std::size_t min_items = items_per_thread();
  std::vector<std::vector<std::uint32_t>> partners(static_cast<std::size_t>(parallel_tasks(threads, n, min_items)));
  parallel_for(threads, n, min_items, [&](std::size_t begin, std::size_t end, int t) {
    std::vector<std::uint32_t>& partner = partners[static_cast<std::size_t>(t)];
    for (std::size_t i = begin; i < end; ++i) {
      if (!is_free_grain(p, i)) continue;
      const std::size_t first = partner.size();
      double phi = 0.0;
      grid.around(p.x[i], p.y[i], std::max(1, rings_kernel), [&](std::uint32_t j, double dx, double dy) {
        const double d2 = dx * dx + dy * dy;
        phi += std::numbers::pi * p.radius[j] * p.radius[j] * norm * std::exp(-d2 * inv_2w2);
        if (j == i) return;
        const double sum = p.radius[i] + p.radius[j];
        if (d2 >= kNeighbourFactor * kNeighbourFactor * sum * sum) return;
        const double d = std::sqrt(d2);
        if (d < sum) {
          ++g.contacts[i];
          g.overlap[i] = std::max(g.overlap[i], sum - d);
        }
        if (p.kind[j] == Kind::Projectile) return;  // the ball's curved face is no lattice neighbour
        partner.push_back(j);
        // exp(6iθ) = ((dx + i dy)/d)^6, without the trigonometry.
        const std::complex<double> z{dx / d, dy / d}, z2 = z * z;
        psi[i] += z2 * z2 * z2;
      });
      g.local_packing[i] = phi;
      g.neighbours[i] = static_cast<int>(partner.size() - first);
      if (g.neighbours[i] >= 2) psi[i] /= static_cast<double>(g.neighbours[i]);
      else psi[i] = 0.0;
      g.psi6[i] = std::abs(psi[i]);
    }
  });
  std::vector<std::uint32_t> row_start(n + 1, 0), partner;  // ψ6 neighbours of each free grain, in grain order
  for (std::size_t i = 0; i < n; ++i) row_start[i + 1] = row_start[i] + static_cast<std::uint32_t>(g.neighbours[i]);
  partner.reserve(row_start[n]);
  for (const std::vector<std::uint32_t>& part : partners) partner.insert(partner.end(), part.begin(), part.end());
  // Crystalline: ordered, and in phase with its neighbours (a patch, not a
  // grain whose few neighbours happen to sit 60° apart).
  g.crystalline.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (g.psi6[i] <= kCrystallineThreshold) continue;
    int bonds = 0;
    for (auto k = row_start[i]; k < row_start[i + 1]; ++k)
      bonds += std::real(psi[i] * std::conj(psi[partner[k]])) > kCrystallineBond ? 1 : 0;
    g.crystalline[i] = bonds >= kCrystallineBonds ? 1 : 0;
  }
  return g;
}

Void largest_void(const Particles& p, const Box& box, double y_lo, double y_hi, double resolution) {
  Void best;
  if (p.size() == 0 || !(y_hi > y_lo)) return best;
  const double r_max = largest_radius(p);
  const CellGrid grid(p, box, std::max(2.0 * r_max, 0.5));
  const double x_lo = box.periodic_x ? box.x_min : *std::min_element(p.x.begin(), p.x.end());
  const double x_hi = box.periodic_x ? box.x_min + box.width : *std::max_element(p.x.begin(), p.x.end());
  for (double y = y_lo; y <= y_hi; y += resolution) {
    for (double x = x_lo + 0.5 * resolution; x < x_hi; x += resolution) {
      // Distance from (x, y) to the nearest disk edge (negative inside a
      // disk). Searching k rings of cells finds every centre within k·cell,
      // so the answer is final once it is below k·cell − r_max.
      double nearest = HUGE_VAL;
      for (int rings = 1;; ++rings) {
        grid.around(x, y, rings, [&](std::uint32_t j, double dx, double dy) {
          nearest = std::min(nearest, std::sqrt(dx * dx + dy * dy) - p.radius[j]);
        });
        if (nearest <= rings * grid.cell() - r_max || rings >= grid.rings_for_all()) break;
      }
      if (nearest > 0.5 * best.diameter) best = Void{2.0 * nearest, x, y};
    }
  }
  return best;
}

StructureDiagnostics structure_diagnostics(const Particles& p, const Box& box, const GrainStructure& g) {
  StructureDiagnostics d;
  int crystalline = 0, rattlers = 0;
  double psi_sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!is_free_grain(p, i)) continue;
    ++d.grains;
    crystalline += g.crystalline[i];
    if (g.contacts[i] < kRattlerContacts) ++rattlers;
    psi_sum += g.psi6[i];
  }
  if (d.grains == 0) return d;
  d.crystalline_fraction = static_cast<double>(crystalline) / d.grains;
  d.rattler_fraction = static_cast<double>(rattlers) / d.grains;
  d.mean_psi6 = psi_sum / d.grains;

  const double floor = floor_top(p);
  const double surface = surface_stats(surface_profile(p, box), box).mean;
  d.largest_void = largest_void(p, box, floor + 2.0, surface - 2.0);

  // φ(y) in 5 d_g slabs of the bulk, each disk counted in the slab of its centre.
  constexpr double kSlab = 5.0, kAway = 10.0;
  const double lo = floor + kAway, hi = surface - kAway;
  d.packing_slabs = std::max(0, static_cast<int>(std::floor((hi - lo) / kSlab)));
  if (d.packing_slabs > 0) {
    std::vector<double> area(static_cast<std::size_t>(d.packing_slabs), 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!is_free_grain(p, i)) continue;
      const int s = static_cast<int>(std::floor((p.y[i] - lo) / kSlab));
      if (s >= 0 && s < d.packing_slabs) area[static_cast<std::size_t>(s)] += std::numbers::pi * p.radius[i] * p.radius[i];
    }
    double sum = 0.0, sum2 = 0.0, mn = HUGE_VAL, mx = -HUGE_VAL;
    for (double a : area) {
      const double phi = a / (box.width * kSlab);
      sum += phi, sum2 += phi * phi, mn = std::min(mn, phi), mx = std::max(mx, phi);
    }
    const double mean = sum / d.packing_slabs;
    d.packing_spread = std::sqrt(std::max(0.0, sum2 / d.packing_slabs - mean * mean));
    d.packing_range = mx - mn;
  }

  if (d.crystalline_fraction > kWarnCrystalline)
    d.warnings.push_back(fmt::format(
        "{:.0f} % of the grains sit in hexagonal patches (|psi6| > {:g}; limit {:.0f} %): the nearly monodisperse "
        "grains have crystallised; widen bed.diameter_min..max or pour with more friction (preparation.pour_mu)",
        100 * d.crystalline_fraction, kCrystallineThreshold, 100 * kWarnCrystalline));
  if (d.rattler_fraction > kWarnRattlers)
    d.warnings.push_back(fmt::format(
        "{:.1f} % of the grains are rattlers (fewer than {} contacts; limit {:.0f} %): the bed has not settled "
        "under its weight; lengthen the relaxation (preparation.max_relax_time)",
        100 * d.rattler_fraction, kRattlerContacts, 100 * kWarnRattlers));
  if (d.largest_void.diameter > kWarnVoid)
    d.warnings.push_back(fmt::format(
        "a void {:.2f} d_g across at ({:.1f}, {:.1f}) (limit {:g} d_g): a loose pocket a grain fits in; press "
        "harder or tap more (preparation.wall_pressure, preparation.taps)",
        d.largest_void.diameter, d.largest_void.x, d.largest_void.y, kWarnVoid));
  if (d.packing_range > kWarnPackingRange)
    d.warnings.push_back(fmt::format(
        "the packing varies by {:.3f} between 5 d_g slabs of the bulk (limit {:g}): the compaction did not reach "
        "the whole depth; raise preparation.wall_pressure or the number of taps",
        d.packing_range, kWarnPackingRange));
  return d;
}

}  // namespace crater::sim
