#include "sim/analysis/coarse_grain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "sim/analysis/contact_force.hpp"
#include "sim/analysis/gauss_legendre.hpp"
#include "sim/analysis/kernel_stamp.hpp"
#include "sim/core/contact_walk.hpp"
#include "sim/core/parallel/thread_pool.hpp"

namespace crater::sim {

namespace {

constexpr double kMaxCells = 1e8;

// The kernel's standard deviation along one axis, which sets how many
// quadrature points a branch needs: w for the Gaussian; for Lucy
// ⟨r²⟩ = (5/28) c², so sqrt(5/56) c ≈ 0.30 c.
double kernel_scale(const CgSpec& spec) {
  return spec.kernel == CgKernel::Gaussian ? spec.width : std::sqrt(5.0 / 56.0) * spec.width;
}

// Nodes every half standard deviation along the branch (two at least): four
// times as many change the stress by no more than the lattice normalisation's
// own jitter (docs/fields.md).
int quadrature_points(double length, double scale) {
  const double n = 2.0 + std::ceil(2.0 * length / scale);
  return static_cast<int>(std::clamp(n, 2.0, 64.0));
}

void check(bool ok, const char* key, const std::string& why) {
  if (!ok) throw std::invalid_argument(fmt::format("coarse graining: {} {}", key, why));
}

// Adds a patch, times one coefficient per field, into the grid's N
// interleaved sums (cell k's at [N k, N k + N): one cache line takes all of a
// cell's updates), in rows [row_lo, row_hi) only (one thread's band), its
// columns wrapped by the period (if any) and clipped to the window.
class Grid {
 public:
  Grid(std::size_t nx, long period) : nx_(nx), period_(period) {}

  template <std::size_t N>
  void deposit(const Patch& patch, std::vector<double>& sums, const double (&coef)[N], long row_lo, long row_hi) {
    // Each patch column's grid column, once (−1: outside the window).
    column_.resize(static_cast<std::size_t>(patch.columns));
    for (int a = 0; a < patch.columns; ++a) {
      long col = patch.c0 + a;
      if (period_ > 0) col = ((col % period_) + period_) % period_;
      column_[a] = col >= 0 && col < static_cast<long>(nx_) ? col : -1;
    }
    for (int b = 0; b < patch.rows; ++b) {
      const long row = patch.r0 + b;
      if (row < row_lo || row >= row_hi) continue;
      const double* v = patch.value.data() + static_cast<std::size_t>(b) * patch.columns;
      const std::size_t base = static_cast<std::size_t>(row) * nx_;
      for (int a = 0; a < patch.columns; ++a) {
        if (v[a] == 0.0 || column_[a] < 0) continue;
        double* out = sums.data() + N * (base + static_cast<std::size_t>(column_[a]));
        for (std::size_t f = 0; f < N; ++f) out[f] += coef[f] * v[a];
      }
    }
  }

 private:
  std::size_t nx_;
  long period_;
  std::vector<long> column_;
};

}  // namespace

double kernel_cut(const CgSpec& spec) { return spec.kernel == CgKernel::Gaussian ? 3.0 * spec.width : spec.width; }

CgSpec covering_spec(const World& world, CgKernel kernel, double width, double margin) {
  CgSpec spec;
  spec.kernel = kernel;
  spec.width = width;
  const double reach = kernel_cut(spec) + margin;
  const Particles& p = world.particles();
  const Box& box = world.config().box;
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  for (std::size_t i = 0; i < p.size(); ++i) {
    xlo = std::min(xlo, p.x[i]), xhi = std::max(xhi, p.x[i]);
    ylo = std::min(ylo, p.y[i]), yhi = std::max(yhi, p.y[i]);
  }
  if (p.size() == 0) xlo = xhi = ylo = yhi = 0.0;
  spec.x_min = box.periodic_x ? box.x_min : xlo - reach;
  spec.x_max = box.periodic_x ? box.x_min + box.width : xhi + reach;
  spec.y_min = ylo - reach;
  spec.y_max = yhi + reach;
  return spec;
}

std::vector<CgFields::Named> CgFields::named() const {
  return {{"packing", &packing},       {"density", &density},       {"momentum_x", &momentum_x},
          {"momentum_y", &momentum_y}, {"velocity_x", &velocity_x}, {"velocity_y", &velocity_y},
          {"kinetic_xx", &kinetic_xx}, {"kinetic_xy", &kinetic_xy}, {"kinetic_yy", &kinetic_yy},
          {"contact_xx", &contact_xx}, {"contact_xy", &contact_xy}, {"contact_yy", &contact_yy},
          {"stress_xx", &stress_xx},   {"stress_xy", &stress_xy},   {"stress_yy", &stress_yy},
          {"pressure", &pressure},     {"shear", &shear}};
}

CgFields compute_fields(const World& world, const CgSpec& spec) {
  const Box& box = world.config().box;
  check(std::isfinite(spec.width) && spec.width > 0.0, "width", fmt::format("must be positive, not {}", spec.width));
  const double cut = kernel_cut(spec);
  const double h = spec.spacing == 0.0 ? 0.25 * spec.width : spec.spacing;
  check(std::isfinite(h) && h > 0.0 && h <= 0.5 * cut, "spacing",
        fmt::format("must be positive and at most half the kernel's reach {}, not {}", cut, h));
  check(std::isfinite(spec.x_min) && std::isfinite(spec.x_max) && spec.x_max > spec.x_min, "x_min, x_max",
        fmt::format("must be finite with x_min < x_max, not [{}, {}]", spec.x_min, spec.x_max));
  check(std::isfinite(spec.y_min) && std::isfinite(spec.y_max) && spec.y_max > spec.y_min, "y_min, y_max",
        fmt::format("must be finite with y_min < y_max, not [{}, {}]", spec.y_min, spec.y_max));
  const double span_x = spec.x_max - spec.x_min, span_y = spec.y_max - spec.y_min;
  long period = 0;
  double hx = h;
  if (box.periodic_x) {
    check(span_x <= box.width * (1.0 + 1e-12), "x_min, x_max",
          fmt::format("span {} is wider than the periodic box ({})", span_x, box.width));
    period = std::max(1L, std::lround(box.width / h));
    hx = box.width / static_cast<double>(period);
  }
  // A window a whole number of cells wide (to 10⁻⁹ of a cell) is not given one more for rounding.
  const double cols = std::ceil(span_x / hx - 1e-9), rows = std::ceil(span_y / h - 1e-9);
  check(cols * rows <= kMaxCells, "spacing", fmt::format("gives {} × {} cells, more than {}", cols, rows, kMaxCells));

  CgFields f;
  f.nx = static_cast<std::size_t>(cols);
  f.ny = static_cast<std::size_t>(rows);
  if (period > 0) f.nx = std::min(f.nx, static_cast<std::size_t>(period));
  f.x0 = spec.x_min;
  f.y0 = spec.y_min;
  f.hx = hx;
  f.hy = h;
  const std::size_t n = f.size();
  for (std::vector<double>* v : {&f.packing, &f.density, &f.momentum_x, &f.momentum_y, &f.velocity_x, &f.velocity_y,
                                 &f.kinetic_xx, &f.kinetic_xy, &f.kinetic_yy, &f.contact_xx, &f.contact_xy,
                                 &f.contact_yy, &f.stress_xx, &f.stress_xy, &f.stress_yy, &f.pressure, &f.shear})
    v->assign(n, 0.0);
  // Area, mass, momentum and Σ m v ⊗ v per cell; then −f ⊗ r.
  std::vector<double> moments(7 * n, 0.0), virial(3 * n, 0.0);

  const Lattice lat{f.x0, f.y0, f.hx, f.hy, spec.kernel, spec.width, cut};
  const Particles& p = world.particles();

  // The contacts' branches, x_i to x_j, with −f ⊗ r and their quadrature:
  // gathered once, stamped by every band they reach.
  struct Branch {
    double x, y, dx, dy;
    int nodes;
    double xx, xy, yy;
  };
  std::vector<Branch> branches;
  std::vector<Quadrature> rules(65);
  const double scale = kernel_scale(spec);
  const Effects& effects = world.config().effects;
  for_each_contact(world, [&](const ListedPair& c) {
    const ContactVector cv = contact_vector(c, p, effects);
    const int q = quadrature_points(c.distance, scale);
    if (rules[q].s.empty()) rules[q] = gauss_legendre(q);
    // σ_xy is the symmetric part of −f ⊗ r: one tangential contact is not
    // symmetric, the sum over a grain's contacts is once its torques balance
    // (the rest is a couple stress, which a single σ_xy cannot hold).
    branches.push_back({p.x[c.i], p.y[c.i], c.dx, c.dy, q, -cv.fx * cv.rx, -0.5 * (cv.fx * cv.ry + cv.fy * cv.rx),
                        -cv.fy * cv.ry});
  });

  // Bands of rows, each summed by one thread over every particle and branch
  // in order: a cell's sums do not depend on how the bands are shared out,
  // so any thread count gives the same bits.
  const int threads = std::max(1, spec.threads);
  const std::size_t bands = threads == 1 ? 1 : std::min<std::size_t>(f.ny, 4 * static_cast<std::size_t>(threads));
  parallel_for(threads, bands, 1, [&](std::size_t first, std::size_t last, int) {
    Patch patch;
    Grid grid(f.nx, period);
    for (std::size_t band = first; band < last; ++band) {
      const long lo = static_cast<long>(f.ny * band / bands), hi = static_cast<long>(f.ny * (band + 1) / bands);
      // A point reaches the band if within the cut of its rows' centres (a cell's slack).
      const double y_lo = f.y0 + static_cast<double>(lo) * f.hy - cut, y_hi = f.y0 + static_cast<double>(hi) * f.hy + cut;
      // The particles: area, mass, momentum and the second moment Σ m v ⊗ v.
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.y[i] < y_lo || p.y[i] > y_hi) continue;
        patch.reset(lat, p.x[i], p.y[i], p.x[i], p.y[i]);
        patch.add_point(lat, p.x[i], p.y[i], 1.0);
        const double m = p.mass[i], vx = p.vx[i], vy = p.vy[i];
        const double coef[] = {std::numbers::pi * p.radius[i] * p.radius[i], m, m * vx, m * vy, m * vx * vx,
                               m * vx * vy, m * vy * vy};
        grid.deposit(patch, moments, coef, lo, hi);
      }
      // The contacts: −f ⊗ r times the kernel integrated along the branch
      // from x_i (s = 0) to x_j (s = 1), by Gauss–Legendre.
      for (const Branch& b : branches) {
        if (std::max(b.y, b.y + b.dy) < y_lo || std::min(b.y, b.y + b.dy) > y_hi) continue;
        patch.reset(lat, b.x, b.y, b.x + b.dx, b.y + b.dy);
        const Quadrature& rule = rules[b.nodes];
        for (int k = 0; k < b.nodes; ++k)
          patch.add_point(lat, b.x + rule.s[k] * b.dx, b.y + rule.s[k] * b.dy, rule.weight[k]);
        const double coef[] = {b.xx, b.xy, b.yy};
        grid.deposit(patch, virial, coef, lo, hi);
      }
    }
  });

  for (std::size_t k = 0; k < n; ++k) {
    const double* m = moments.data() + 7 * k;
    f.packing[k] = m[0], f.density[k] = m[1], f.momentum_x[k] = m[2], f.momentum_y[k] = m[3];
    f.contact_xx[k] = virial[3 * k], f.contact_xy[k] = virial[3 * k + 1], f.contact_yy[k] = virial[3 * k + 2];
    const double rho = f.density[k];
    if (rho > 0.0) {
      f.velocity_x[k] = f.momentum_x[k] / rho;
      f.velocity_y[k] = f.momentum_y[k] / rho;
      // −Σ m (v − V)(v − V) φ = −(Σ m v v φ − p p / ρ).
      f.kinetic_xx[k] = -(m[4] - f.momentum_x[k] * f.momentum_x[k] / rho);
      f.kinetic_xy[k] = -(m[5] - f.momentum_x[k] * f.momentum_y[k] / rho);
      f.kinetic_yy[k] = -(m[6] - f.momentum_y[k] * f.momentum_y[k] / rho);
    }
    f.stress_xx[k] = f.kinetic_xx[k] + f.contact_xx[k];
    f.stress_xy[k] = f.kinetic_xy[k] + f.contact_xy[k];
    f.stress_yy[k] = f.kinetic_yy[k] + f.contact_yy[k];
    f.pressure[k] = -0.5 * (f.stress_xx[k] + f.stress_yy[k]);
    const double half_diff = 0.5 * (f.stress_xx[k] - f.stress_yy[k]);
    f.shear[k] = std::sqrt(half_diff * half_diff + f.stress_xy[k] * f.stress_xy[k]);
  }
  return f;
}

}  // namespace crater::sim
