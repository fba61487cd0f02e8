// The kick-drift of one vector of particles, per Highway target: included by
// kick_drift.cpp (the loop over every particle) and particle_sums.cpp (the
// next step's kick-drift fused behind the closing kick, World::run), so both
// run the very same operations. Highway's per-target include guard: this
// file is re-included once per target by foreach_target.h.
#if defined(CRATER_SIM_CORE_KICK_DRIFT_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef CRATER_SIM_CORE_KICK_DRIFT_INL_H_
#undef CRATER_SIM_CORE_KICK_DRIFT_INL_H_
#else
#define CRATER_SIM_CORE_KICK_DRIFT_INL_H_
#endif

#include "hwy/highway.h"
#include "sim/core/parallel/kick_drift.hpp"

HWY_BEFORE_NAMESPACE();
namespace crater::sim::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Particles [i, i + Lanes(d)) with force (fx, fy, torque) and velocity
// (vx, vy, omega) given: kicked, drifted, their rim speed ω r stored if
// s.spin is set; returns the running maximum `worst` of their squared
// displacements since the build. Operation for operation kick_drift_indexed.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V kick_drift_values(D d, const KickDrift& s, std::size_t i, V worst, V fx, V fy, V torque, V vx, V vy,
                               V omega) {
  const V dt = hn::Set(d, s.dt), h = hn::Set(d, 0.5 * s.dt);
  const V vxn = hn::Add(vx, hn::Mul(hn::Mul(h, fx), hn::LoadU(d, s.inv_mass + i)));
  const V vyn = hn::Add(vy, hn::Mul(hn::Mul(h, fy), hn::LoadU(d, s.inv_mass + i)));
  const V wn = hn::Add(omega, hn::Mul(hn::Mul(h, torque), hn::LoadU(d, s.inv_inertia + i)));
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
  if (s.spin) hn::StoreU(hn::Mul(wn, hn::LoadU(d, s.radius + i)), d, s.spin + i);
  const V ddy = hn::Sub(yn, hn::LoadU(d, s.y_at_build + i));
  return hn::Max(worst, hn::Add(hn::Mul(ddx, ddx), hn::Mul(ddy, ddy)));
}

// The same with the force and velocity read from s (kick_drift's loop).
template <class D>
HWY_INLINE hn::Vec<D> kick_drift_lanes(D d, const KickDrift& s, std::size_t i, hn::Vec<D> worst) {
  return kick_drift_values(d, s, i, worst, hn::LoadU(d, s.fx + i), hn::LoadU(d, s.fy + i), hn::LoadU(d, s.torque + i),
                           hn::LoadU(d, s.vx + i), hn::LoadU(d, s.vy + i), hn::LoadU(d, s.omega + i));
}

}  // namespace crater::sim::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
