#include "sim/analysis/kernel_stamp.hpp"

#include <algorithm>
#include <cmath>

namespace crater::sim {

namespace {
// The lattice columns whose centres lie within `cut` of [a, b] along one axis.
void cells_reached(double a, double b, double origin, double h, double cut, long& first, long& last) {
  first = static_cast<long>(std::ceil((a - cut - origin) / h - 0.5));
  last = static_cast<long>(std::floor((b + cut - origin) / h - 0.5));
}
// g[a] = exp(−(d0 + a h)² inv) with two exponentials, not one per cell:
// successive ratios exp(−(2 d h + h²) inv) shrink by exp(−2 h² inv) each step
// (a few ulps over a stamp's couple of dozen cells).
void gaussian_row(double d0, double h, double inv, std::vector<double>& g) {
  double value = std::exp(-d0 * d0 * inv), ratio = std::exp(-(2.0 * d0 * h + h * h) * inv);
  const double shrink = std::exp(-2.0 * h * h * inv);
  for (double& v : g) {
    v = value;
    value *= ratio;
    ratio *= shrink;
  }
}

}  // namespace

void Patch::reset(const Lattice& lat, double ax, double ay, double bx, double by) {
  long c1 = 0, r1 = 0;
  cells_reached(std::min(ax, bx), std::max(ax, bx), lat.x0, lat.hx, lat.cut, c0, c1);
  cells_reached(std::min(ay, by), std::max(ay, by), lat.y0, lat.hy, lat.cut, r0, r1);
  columns = static_cast<int>(std::max(0L, c1 - c0 + 1));
  rows = static_cast<int>(std::max(0L, r1 - r0 + 1));
  value.assign(static_cast<std::size_t>(columns) * rows, 0.0);
}

void Patch::add_point(const Lattice& lat, double px, double py, double factor) {
  long k0 = 0, k1 = 0, l0 = 0, l1 = 0;
  cells_reached(px, px, lat.x0, lat.hx, lat.cut, k0, k1);
  cells_reached(py, py, lat.y0, lat.hy, lat.cut, l0, l1);
  k0 = std::max(k0, c0), k1 = std::min(k1, c0 + columns - 1);
  l0 = std::max(l0, r0), l1 = std::min(l1, r0 + rows - 1);
  if (k1 < k0 || l1 < l0) return;
  const int nk = static_cast<int>(k1 - k0 + 1), nl = static_cast<int>(l1 - l0 + 1);
  const double cut2 = lat.cut * lat.cut;
  // Offsets of the cell centres from the point, per column and per row.
  ex_.resize(nk);
  ey_.resize(nl);
  for (int a = 0; a < nk; ++a) ex_[a] = lat.x0 + (static_cast<double>(k0 + a) + 0.5) * lat.hx - px;
  for (int b = 0; b < nl; ++b) ey_[b] = lat.y0 + (static_cast<double>(l0 + b) + 0.5) * lat.hy - py;
  // Each row's cells within the cut are one run of columns [first_, last_):
  // the loops below then have no test per cell.
  first_.resize(nl);
  last_.resize(nl);
  for (int b = 0; b < nl; ++b) {
    int lo = 0, hi = nk;
    while (lo < hi && ex_[lo] * ex_[lo] + ey_[b] * ey_[b] >= cut2) ++lo;
    while (hi > lo && ex_[hi - 1] * ex_[hi - 1] + ey_[b] * ey_[b] >= cut2) --hi;
    first_[b] = lo, last_[b] = hi;
  }
  scratch_.resize(static_cast<std::size_t>(nk) * nl);
  double sum = 0.0;
  if (lat.kernel == CgKernel::Gaussian) {
    // Separable: exp(−(dx² + dy²)/2w²) = exp(−dx²/2w²) exp(−dy²/2w²), one
    // exponential per column and per row instead of one per cell. The
    // analytic constant cancels in the lattice normalisation.
    const double inv = 1.0 / (2.0 * lat.width * lat.width);
    gx_.resize(nk);
    gy_.resize(nl);
    gaussian_row(ex_[0], lat.hx, inv, gx_);
    gaussian_row(ey_[0], lat.hy, inv, gy_);
    for (int b = 0; b < nl; ++b) {
      double* out = scratch_.data() + static_cast<std::size_t>(b) * nk;
      const double g = gy_[b];
      double row = 0.0;
      for (int a = first_[b]; a < last_[b]; ++a) {
        out[a] = gx_[a] * g;
        row += out[a];
      }
      sum += row;
    }
  } else {
    const double inv_c = 1.0 / lat.cut;
    for (int b = 0; b < nl; ++b) {
      double* out = scratch_.data() + static_cast<std::size_t>(b) * nk;
      const double dy2 = ey_[b] * ey_[b];
      double row = 0.0;
      for (int a = first_[b]; a < last_[b]; ++a) {
        const double u = std::sqrt(ex_[a] * ex_[a] + dy2) * inv_c, m = 1.0 - u;
        out[a] = (1.0 + 3.0 * u) * m * m * m;
        row += out[a];
      }
      sum += row;
    }
  }
  if (sum <= 0.0) return;
  const double scale = factor / (sum * lat.hx * lat.hy);
  for (int b = 0; b < nl; ++b) {
    double* dst = value.data() + static_cast<std::size_t>(l0 - r0 + b) * columns + (k0 - c0);
    const double* src = scratch_.data() + static_cast<std::size_t>(b) * nk;
    for (int a = first_[b]; a < last_[b]; ++a) dst[a] += scale * src[a];
  }
}

}  // namespace crater::sim
