// The vectorised kick and drift (kick_drift.hpp), compiled once per x86
// target without floating-point contraction, as pair_sweep.cpp.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "sim/core/parallel/kick_drift.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "sim/core/parallel/kick_drift-inl.h"
#include "sim/core/parallel/kick_drift.hpp"

HWY_BEFORE_NAMESPACE();
namespace crater::sim::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

double KickDriftRange(const KickDrift& s, std::size_t begin, std::size_t end) {
  const hn::ScalableTag<double> d;
  const hn::CappedTag<double, 1> d1;
  const std::size_t lanes = hn::Lanes(d);
  auto worst = hn::Zero(d);
  std::size_t i = begin;
  for (; i + lanes <= end; i += lanes) worst = kick_drift_lanes(d, s, i, worst);
  auto tail = hn::Zero(d1);
  for (; i < end; ++i) tail = kick_drift_lanes(d1, s, i, tail);
  return std::max(hn::GetLane(hn::MaxOfLanes(d, worst)), hn::GetLane(tail));
}

}  // namespace crater::sim::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <algorithm>

namespace crater::sim {
HWY_EXPORT(KickDriftRange);

double kick_drift_indexed(const KickDrift& s, const std::uint32_t* index, std::size_t count) {
  const double dt = s.dt, h = 0.5 * dt;
  const double lo = s.x_min, hi = s.x_min + s.width, width = s.width, half = 0.5 * s.width;
  double worst = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = index[k];
    const double vxn = s.vx[i] + h * s.fx[i] * s.inv_mass[i];
    const double vyn = s.vy[i] + h * s.fy[i] * s.inv_mass[i];
    const double wn = s.omega[i] + h * s.torque[i] * s.inv_inertia[i];
    double xn = s.x[i] + dt * vxn;
    double ddx;
    if (s.periodic) {
      xn = xn >= hi ? xn - width : xn;
      xn = xn < lo ? xn + width : xn;
      xn = xn >= hi ? lo : xn;  // a hair left of lo: xn + width rounds to hi (as Box::wrap_x)
      ddx = xn - s.x_at_build[i];
      ddx = ddx > half ? ddx - width : ddx;  // the minimum image, as Box::wrap_dx
      ddx = ddx < -half ? ddx + width : ddx;
    } else {
      ddx = xn - s.x_at_build[i];
    }
    const double yn = s.y[i] + dt * vyn;
    s.vx[i] = vxn;
    s.vy[i] = vyn;
    s.omega[i] = wn;
    s.x[i] = xn;
    s.y[i] = yn;
    s.theta[i] += dt * wn;
    if (s.spin) s.spin[i] = wn * s.radius[i];
    const double ddy = yn - s.y_at_build[i];
    worst = std::max(worst, ddx * ddx + ddy * ddy);
  }
  return worst;
}

double kick_drift(const KickDrift& s, std::size_t begin, std::size_t end) {
  return end > begin ? HWY_DYNAMIC_DISPATCH(KickDriftRange)(s, begin, end) : 0.0;
}
}  // namespace crater::sim
#endif
