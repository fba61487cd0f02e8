#pragma once
// Ordinary least squares for a straight line y = intercept + slope x, with the
// textbook standard errors (residual variance over n − 2 degrees of freedom).
// Shared by the figures: ξ is a line in log–log, d0(D_b) and a(v0) are
// lines in linear axes.
#include <cmath>
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace crater::figures {

struct LineFit {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double slope = nan, intercept = nan;
  double slope_stderr = nan, intercept_stderr = nan;  // NaN with fewer than three points
  double r2 = nan;                                    // 1 when every y is equal
  std::size_t n = 0;
  bool ok() const { return std::isfinite(slope); }
};

// NaN fields (n still set) with fewer than two points or all x equal.
inline LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit f;
  f.n = std::min(x.size(), y.size());
  if (f.n < 2) return f;
  const double n = static_cast<double>(f.n);
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < f.n; ++i) mx += x[i], my += y[i];
  mx /= n;
  my /= n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;  // centred sums: stable when x sits far from 0
  for (std::size_t i = 0; i < f.n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (!(sxx > 0.0)) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  double ssr = 0.0;  // from the residuals themselves, not syy − slope·sxy, which cancels for good fits
  for (std::size_t i = 0; i < f.n; ++i) {
    const double r = y[i] - f.intercept - f.slope * x[i];
    ssr += r * r;
  }
  f.r2 = syy > 0.0 ? 1.0 - ssr / syy : 1.0;
  if (f.n > 2) {
    const double s2 = ssr / (n - 2.0);
    f.slope_stderr = std::sqrt(s2 / sxx);
    f.intercept_stderr = std::sqrt(s2 * (1.0 / n + mx * mx / sxx));
  }
  return f;
}

}  // namespace crater::figures
