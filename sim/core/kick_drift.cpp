// The vectorised kick and drift (kick_drift.hpp), compiled once per x86
// target without floating-point contraction, as pair_sweep.cpp.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "sim/core/kick_drift.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "sim/core/kick_drift.hpp"

HWY_BEFORE_NAMESPACE();
namespace crater::sim::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class D>
HWY_INLINE hn::Vec<D> kick_drift_lanes(D d, const KickDrift& s, std::size_t i, hn::Vec<D> worst) {
  using V = hn::Vec<D>;
  const V dt = hn::Set(d, s.dt), h = hn::Set(d, 0.5 * s.dt);
  const V vxn = hn::Add(hn::LoadU(d, s.vx + i), hn::Mul(hn::Mul(h, hn::LoadU(d, s.fx + i)), hn::LoadU(d, s.inv_mass + i)));
  const V vyn = hn::Add(hn::LoadU(d, s.vy + i), hn::Mul(hn::Mul(h, hn::LoadU(d, s.fy + i)), hn::LoadU(d, s.inv_mass + i)));
  const V wn = hn::Add(hn::LoadU(d, s.omega + i),
                       hn::Mul(hn::Mul(h, hn::LoadU(d, s.torque + i)), hn::LoadU(d, s.inv_inertia + i)));
  V xn = hn::Add(hn::LoadU(d, s.x + i), hn::Mul(dt, vxn));
  V ddx;
  if (s.periodic) {
    const V lo = hn::Set(d, s.x_min), hi = hn::Set(d, s.x_min + s.width), width = hn::Set(d, s.width);
    xn = hn::IfThenElse(hn::Ge(xn, hi), hn::Sub(xn, width), xn);
    xn = hn::IfThenElse(hn::Lt(xn, lo), hn::Add(xn, width), xn);
    xn = hn::IfThenElse(hn::Ge(xn, hi), lo, xn);  // a hair left of lo: xn + width rounds to hi (as Box::wrap_x)
    ddx = hn::Sub(xn, hn::LoadU(d, s.x_at_build + i));
    const V half = hn::Set(d, 0.5 * s.width);  // the minimum image, as Box::wrap_dx
    ddx = hn::IfThenElse(hn::Gt(ddx, half), hn::Sub(ddx, width), ddx);
    ddx = hn::IfThenElse(hn::Lt(ddx, hn::Neg(half)), hn::Add(ddx, width), ddx);
  } else {
    ddx = hn::Sub(xn, hn::LoadU(d, s.x_at_build + i));
  }
  const V yn = hn::Add(hn::LoadU(d, s.y + i), hn::Mul(dt, vyn));
  hn::StoreU(vxn, d, s.vx + i);
  hn::StoreU(vyn, d, s.vy + i);
  hn::StoreU(wn, d, s.omega + i);
  hn::StoreU(xn, d, s.x + i);
  hn::StoreU(yn, d, s.y + i);
  hn::StoreU(hn::Add(hn::LoadU(d, s.theta + i), hn::Mul(dt, wn)), d, s.theta + i);
  const V ddy = hn::Sub(yn, hn::LoadU(d, s.y_at_build + i));
  return hn::Max(worst, hn::Add(hn::Mul(ddx, ddx), hn::Mul(ddy, ddy)));
}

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
