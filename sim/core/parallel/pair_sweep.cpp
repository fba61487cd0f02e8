// The vectorised pair sweep (pair_sweep.hpp). Highway compiles this file once
// per x86 target (foreach_target.h re-includes it) and HWY_DYNAMIC_DISPATCH
// picks the best one the CPU supports at the first call.
//
// Each lane is one pair, computed exactly as accumulate_contact_forces does
// for one pair (same operations in the same order; no contraction, see
// sim/CMakeLists.txt), with the kernel's branches as masks: a pair that is
// not touching gets zero force, its spring forgotten and, with the ledger,
// the trapezoid of the step it opened in.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "sim/core/parallel/pair_sweep.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep

#include "hwy/highway.h"
#include "sim/core/parallel/pair_sweep.hpp"

HWY_BEFORE_NAMESPACE();
namespace crater::sim::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Three vectors' lanes as consecutive triples (x0 y0 z0 x1 y1 z1 ...).
template <class D, class V>
HWY_INLINE void store_slots(D d, V x, V y, V z, double* out) {
  if constexpr (hn::MaxLanes(d) >= 2) {
    hn::StoreInterleaved3(x, y, z, d, out);
  } else {
    out[0] = hn::GetLane(x), out[1] = hn::GetLane(y), out[2] = hn::GetLane(z);
  }
}

// Slots begin .. end in vectors of tag d (a full vector, or one lane for the tail).
template <class Policy, class D>
HWY_INLINE void sweep_range(D d, const PairSweep& s, std::size_t begin, std::size_t end) {
  using V = hn::Vec<D>;
  const hn::RebindToSigned<D> di;
  const hn::Rebind<std::int32_t, D> d32;
  const std::size_t lanes = hn::Lanes(d);
  const V period = hn::Set(d, s.period), half = hn::Set(d, s.half_period), neg_half = hn::Set(d, -s.half_period);
  const V kn = hn::Set(d, s.kn), neg_kt = hn::Set(d, -s.kt), gn = hn::Set(d, s.gamma_n), gt = hn::Set(d, s.gamma_t);
  const V mu = hn::Set(d, s.mu), dt = hn::Set(d, s.dt), one = hn::Set(d, 1.0);
  const V inv_kt = hn::Set(d, s.kt > 0.0 ? 1.0 / s.kt : 0.0);
  const V half_kn = hn::Set(d, 0.5 * s.kn), half_kt = hn::Set(d, 0.5 * s.kt);
  const V dashpot_work = hn::Set(d, s.gamma_n * s.dt * (1.0 - 0.5 * s.gamma_n * s.dt));
  const V zero = hn::Zero(d);

  for (std::size_t k = begin; k + lanes <= end; k += lanes) {
    const auto oi = hn::PromoteTo(di, hn::LoadU(d32, reinterpret_cast<const std::int32_t*>(s.owner + k)));
    const auto oj = hn::PromoteTo(di, hn::LoadU(d32, reinterpret_cast<const std::int32_t*>(s.partner + k)));
    const V xi = hn::GatherIndex(d, s.x, oi), yi = hn::GatherIndex(d, s.y, oi);
    const V vxi = hn::GatherIndex(d, s.vx, oi), vyi = hn::GatherIndex(d, s.vy, oi);
    const V si = hn::GatherIndex(d, s.spin, oi);
    const V xj = hn::GatherIndex(d, s.x, oj), yj = hn::GatherIndex(d, s.y, oj);
    const V vxj = hn::GatherIndex(d, s.vx, oj), vyj = hn::GatherIndex(d, s.vy, oj);
    const V sj = hn::GatherIndex(d, s.spin, oj);

    V dx = hn::Sub(xi, xj);
    dx = hn::IfThenElse(hn::Gt(dx, half), hn::Sub(dx, period), dx);
    dx = hn::IfThenElse(hn::Lt(dx, neg_half), hn::Add(dx, period), dx);
    const V dy = hn::Sub(yi, yj);
    const V rsum = hn::LoadU(d, s.rsum + k);
    const V d2 = hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy));
    const auto touching = hn::Lt(d2, hn::Mul(rsum, rsum));
    const V dist = hn::Sqrt(d2);
    const V inv_d = hn::Div(one, dist);
    const V nx = hn::Mul(dx, inv_d), ny = hn::Mul(dy, inv_d);
    const V delta = hn::Sub(rsum, dist);
    const V m_eff = hn::LoadU(d, s.m_eff + k);
    const V rvx = hn::Sub(vxi, vxj), rvy = hn::Sub(vyi, vyj);
    const V vn = hn::Add(hn::Mul(rvx, nx), hn::Mul(rvy, ny));

    V fn = hn::Mul(kn, delta);
    if constexpr (Policy::normal_damping) fn = hn::Sub(fn, hn::Mul(hn::Mul(gn, m_eff), vn));
    V fxk = hn::Mul(fn, nx), fyk = hn::Mul(fn, ny);

    V ft = zero;
    if constexpr (Policy::friction) {
      const V tx = hn::Neg(ny), ty = nx;
      const V vt = hn::Sub(hn::Add(hn::Mul(rvx, tx), hn::Mul(rvy, ty)), hn::Add(si, sj));
      const V xi_old = hn::LoadU(d, s.history + k);
      V xi_new = hn::Add(xi_old, hn::Mul(vt, dt));
      V damp = zero;
      if constexpr (Policy::tangential_damping) damp = hn::Mul(hn::Mul(gt, m_eff), vt);
      ft = hn::Sub(hn::Mul(neg_kt, xi_new), damp);
      const V cap = hn::Mul(mu, hn::Abs(fn));
      const auto sliding = hn::Gt(hn::Abs(ft), cap);
      ft = hn::IfThenElse(sliding, hn::CopySign(cap, ft), ft);
      xi_new = hn::IfThenElse(sliding, hn::Mul(hn::Neg(hn::Add(ft, damp)), inv_kt), xi_new);
      hn::StoreU(hn::IfThenElseZero(touching, xi_new), d, s.history + k);
      fxk = hn::Add(fxk, hn::Mul(ft, tx));
      fyk = hn::Add(fyk, hn::Mul(ft, ty));
      ft = hn::IfThenElseZero(touching, ft);
      if constexpr (Policy::ledger) {
        V work_force = hn::Mul(half_kt, hn::Add(xi_old, xi_new));
        if constexpr (Policy::tangential_damping) work_force = hn::Add(work_force, hn::Mul(hn::Mul(gt, m_eff), vt));
        const V in_contact = hn::Sub(hn::Mul(hn::Mul(work_force, vt), dt),
                                     hn::Mul(half_kt, hn::Sub(hn::Mul(xi_new, xi_new), hn::Mul(xi_old, xi_old))));
        // A spring that opens this step: ½ k_t ξ_old (v_t dt + ξ_old), zero if there was none.
        const V opening = hn::Mul(hn::Mul(half_kt, xi_old), hn::Add(hn::Mul(vt, dt), xi_old));
        hn::StoreU(hn::IfThenElse(touching, in_contact, opening), d, s.tangential_work + k);
        hn::StoreU(hn::IfThenElseZero(touching, hn::Mul(hn::Mul(half_kt, xi_new), xi_new)), d, s.elastic + k);
      }
    }
    store_slots(d, hn::IfThenElseZero(touching, fxk), hn::IfThenElseZero(touching, fyk), ft, s.force + 3 * (k - s.force_first));
    if constexpr (Policy::ledger) {
      const V spring = hn::IfThenElseZero(touching, hn::Mul(hn::Mul(half_kn, delta), delta));
      if constexpr (Policy::friction) {
        hn::StoreU(hn::Add(spring, hn::LoadU(d, s.elastic + k)), d, s.elastic + k);
      } else {
        hn::StoreU(spring, d, s.elastic + k);
        hn::StoreU(zero, d, s.tangential_work + k);
      }
      V normal = zero;
      if constexpr (Policy::normal_damping) normal = hn::Mul(hn::Mul(hn::Mul(dashpot_work, m_eff), vn), vn);
      hn::StoreU(hn::IfThenElseZero(touching, normal), d, s.normal_work + k);
    }
  }
}

template <class Policy>
void sweep_policy(const PairSweep& s, std::size_t begin, std::size_t end) {
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  const std::size_t bulk = begin + (end - begin) / lanes * lanes;
  sweep_range<Policy>(d, s, begin, bulk);
  sweep_range<Policy>(hn::CappedTag<double, 1>(), s, bulk, end);  // the tail, one lane at a time
}

void SweepPairs(int bits, const PairSweep& s, std::size_t begin, std::size_t end) {
  switch (bits) {
#define CRATER_SWEEP_CASE(B)                                                                                  \
  case B:                                                                                                     \
    return sweep_policy<KernelPolicy<((B) & 8) != 0, ((B) & 4) != 0, ((B) & 2) != 0, ((B) & 1) != 0>>(s, begin, \
                                                                                                      end);
    CRATER_SWEEP_CASE(0) CRATER_SWEEP_CASE(1) CRATER_SWEEP_CASE(2) CRATER_SWEEP_CASE(3)
    CRATER_SWEEP_CASE(8) CRATER_SWEEP_CASE(9) CRATER_SWEEP_CASE(10) CRATER_SWEEP_CASE(11)
    CRATER_SWEEP_CASE(12) CRATER_SWEEP_CASE(13) CRATER_SWEEP_CASE(14) CRATER_SWEEP_CASE(15)
#undef CRATER_SWEEP_CASE
    default:
      return;  // tangential damping without friction is never selected (KernelChoice)
  }
}

const char* TargetName() { return hwy::TargetName(HWY_TARGET); }

}  // namespace crater::sim::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace crater::sim {
HWY_EXPORT(SweepPairs);
HWY_EXPORT(TargetName);

void sweep_pairs(KernelChoice kernel, const PairSweep& s, std::size_t begin, std::size_t end) {
  if (end > begin) HWY_DYNAMIC_DISPATCH(SweepPairs)(kernel.index(), s, begin, end);
}

const char* pair_sweep_target() { return HWY_DYNAMIC_DISPATCH(TargetName)(); }
}  // namespace crater::sim
#endif
