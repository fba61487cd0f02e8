// The vectorised pass 2 (particle_sums.hpp). Highway compiles this file once
// per x86 target, as pair_sweep.cpp; it is compiled without floating-point
// contraction so that every target gives the scalar operations' bits.
#include <algorithm>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "sim/core/parallel/particle_sums.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "sim/core/parallel/kick_drift-inl.h"
#include "sim/core/parallel/particle_sums.hpp"

HWY_BEFORE_NAMESPACE();
namespace crater::sim::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Lanes [lane, lane + Lanes(d)) of group g; returns `worst` raised by their
// squared displacements if the next kick-drift is fused.
template <class D>
HWY_INLINE hn::Vec<D> sum_lanes(D d, const ParticleSums& s, std::size_t g, std::size_t lane, hn::Vec<D> worst) {
  using V = hn::Vec<D>;
  const hn::RebindToSigned<D> di;
  const hn::Rebind<std::int32_t, D> d32;
  constexpr std::size_t G = ParticleSums::kGroup;
  const std::size_t p = g * G + lane;
  const std::uint32_t first = s.group_start[g], rounds = (s.group_start[g + 1] - first) / G;
  const auto one = hn::Set(di, 1);
  V sx = hn::Zero(d), sy = hn::Zero(d), st = hn::Zero(d);
  for (std::uint32_t r = 0; r < rounds; ++r) {
    const auto e = hn::PromoteTo(di, hn::LoadU(d32, reinterpret_cast<const std::int32_t*>(s.entry + first + r * G + lane)));
    const auto slot = hn::ShiftRight<1>(e);
    const auto at = hn::Add(hn::ShiftLeft<1>(slot), slot);  // 3 slot
    const V flip = hn::BitCast(d, hn::ShiftLeft<63>(hn::And(e, one)));
    sx = hn::Add(sx, hn::Xor(hn::GatherIndex(d, s.slot_force, at), flip));
    sy = hn::Add(sy, hn::Xor(hn::GatherIndex(d, s.slot_force + 1, at), flip));
    st = hn::Add(st, hn::GatherIndex(d, s.slot_force + 2, at));
  }
  const V torque = hn::Mul(hn::Neg(hn::LoadU(d, s.radius + p)), st);
  if (s.out) {
    double* out = reinterpret_cast<double*>(s.out + p);
    if constexpr (hn::MaxLanes(d) >= 2) {
      hn::StoreInterleaved4(sx, sy, torque, hn::Zero(d), d, out);
    } else {
      out[0] = hn::GetLane(sx), out[1] = hn::GetLane(sy), out[2] = hn::GetLane(torque), out[3] = 0.0;
    }
  }
  if (const ClosingKick* k = s.closing) {
    // As ClosingKick::apply, operation for operation.
    const V im = hn::LoadU(d, k->inv_mass + p);
    const V weight = hn::Mul(hn::Neg(hn::LoadU(d, k->mass + p)), hn::Set(d, k->gravity));
    const V fy = hn::Add(sy, hn::IfThenElseZero(hn::Gt(im, hn::Zero(d)), weight));
    const V kick = hn::Set(d, k->kick);
    const V vx = hn::Add(hn::LoadU(d, k->vx + p), hn::Mul(hn::Mul(kick, sx), im));
    const V vy = hn::Add(hn::LoadU(d, k->vy + p), hn::Mul(hn::Mul(kick, fy), im));
    const V omega =
        hn::Add(hn::LoadU(d, k->omega + p), hn::Mul(hn::Mul(kick, torque), hn::LoadU(d, k->inv_inertia + p)));
    if (s.next) {
      // The next step's kick-drift takes this step's force and half-kicked
      // velocity as they are, kick_drift's own code on the same inputs: the
      // same bits. Nobody reads F between the two kicks (World::can_chain)
      // and the next step's pass 2 writes it afresh, so it is not stored:
      // 24 bytes a particle written, and as many read for ownership, saved.
      worst = kick_drift_values(d, *s.next, p, worst, sx, fy, torque, vx, vy, omega);
    } else {
      hn::StoreU(sx, d, k->fx + p);
      hn::StoreU(fy, d, k->fy + p);
      hn::StoreU(torque, d, k->torque + p);
      hn::StoreU(vx, d, k->vx + p);
      hn::StoreU(vy, d, k->vy + p);
      hn::StoreU(omega, d, k->omega + p);
    }
  }
  return worst;
}

double SumParticles(const ParticleSums& s, std::size_t g_begin, std::size_t g_end) {
  constexpr std::size_t G = ParticleSums::kGroup;
  const hn::ScalableTag<double> d;
  const hn::CappedTag<double, 1> d1;
  const std::size_t lanes = hn::Lanes(d);
  auto worst = hn::Zero(d);
  auto tail = hn::Zero(d1);
  for (std::size_t g = g_begin; g < g_end; ++g) {
    const std::size_t here = std::min(G, s.particles - g * G);
    std::size_t lane = 0;
    if (G % lanes == 0)
      for (; lane + lanes <= here; lane += lanes) worst = sum_lanes(d, s, g, lane, worst);
    for (; lane < here; ++lane) tail = sum_lanes(d1, s, g, lane, tail);  // a short last group
  }
  return std::max(hn::GetLane(hn::MaxOfLanes(d, worst)), hn::GetLane(tail));
}

}  // namespace crater::sim::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace crater::sim {
HWY_EXPORT(SumParticles);

double sum_particles(const ParticleSums& s, std::size_t g_begin, std::size_t g_end) {
  return g_end > g_begin ? HWY_DYNAMIC_DISPATCH(SumParticles)(s, g_begin, g_end) : 0.0;
}
}  // namespace crater::sim
#endif
