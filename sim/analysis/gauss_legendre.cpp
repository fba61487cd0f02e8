#include "sim/analysis/gauss_legendre.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace crater::sim {

Quadrature gauss_legendre(int n) {
  if (n < 1 || n > 256) throw std::invalid_argument("gauss_legendre: n must be in [1, 256]");
  Quadrature q;
  q.s.resize(n);
  q.weight.resize(n);
  for (int k = 0; k < (n + 1) / 2; ++k) {
    // Tricomi's first guess, then Newton on P_n(z) with the three-term recurrence.
    double z = std::cos(std::numbers::pi * (k + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int m = 2; m <= n; ++m) {
        const double p2 = ((2.0 * m - 1.0) * z * p1 - (m - 1.0) * p0) / m;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double step = p1 / dp;
      z -= step;
      if (std::abs(step) < 1e-16) break;
    }
    const double w = 2.0 / ((1.0 - z * z) * dp * dp);
    // On [0, 1]: s = (1 ∓ z)/2, weight w/2; the pair is symmetric about ½.
    q.s[k] = 0.5 * (1.0 - z);
    q.s[n - 1 - k] = 0.5 * (1.0 + z);
    q.weight[k] = q.weight[n - 1 - k] = 0.5 * w;
  }
  return q;
}

}  // namespace crater::sim
