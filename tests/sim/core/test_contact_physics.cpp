// Contact physics against analytic results (item 5: tests that
// assert physics, not definitions). Each test compares what the integrated
// contact law does to a disk, or to a pair of disks, with what mechanics says
// it must do, within a stated tolerance, so each can fail:
//  - the normal dashpot's ledger channel equals the kinetic energy a binary
//    collision loses, ½ m_eff v_n² (1 − e²), with e measured;
//  - an oblique collision with friction and spin follows rigid-body impact
//    theory in the sliding regime (Coulomb impulse μ J_n) and the linear
//    tangential spring's solution in the sticking regime, and keeps the
//    angular momentum about the contact point;
//  - a stuck, undamped tangential spring stores ½ k_t ξ² and gives it back;
//  - the ledger's closure residual shrinks with dt at the order we measure.
//
// Units: grain diameter, grain mass, sqrt(d_g/g). A unit grain has r = ½,
// m = 1 and I = ½ m r² = 1/8 (a uniform disk). Gravity is off in every
// collision here, so nothing but the contact acts.
//
// The "flat floor" of the oblique tests is a fixed disk of radius 10⁴ (as in
// test_rolling.cpp): its normal is ŷ to 10⁻⁶ over the few 10⁻³ a grain slides
// during one contact, and as it is immobile the pair's m_eff is the grain's m.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "sim/core/world.hpp"
#include "tests/support/scenes.hpp"

using namespace crater::sim;

namespace {

constexpr double kRadius = 0.5;      // unit grain
constexpr double kMass = 1.0;        // kGrainDensity · π r²
constexpr double kInertia = 0.125;   // ½ m r², what Particles::add gives a disk
constexpr double kFloorRadius = 1.0e4;
constexpr auto kGG = static_cast<int>(ContactClass::GrainGrain);
constexpr auto kGF = static_cast<int>(ContactClass::GrainFloor);

WorldConfig collision_config(const ContactLaw& law, double dt) {
  WorldConfig cfg;
  cfg.box.periodic_x = false;
  cfg.material.grain = law;
  cfg.material.projectile = law;
  cfg.effects = Effects{.gravity = false,
                        .normal_damping = law.gamma_n > 0.0,
                        .friction = true,
                        .tangential_damping = law.gamma_t > 0.0,
                        .energy_ledger = true};
  cfg.step.dt = dt;
  return cfg;
}

// ---------------------------------------------------------------------------
// Two free unit disks, head-on along x at relative speed v.
struct HeadOn {
  double restitution;          // measured: separation speed / approach speed
  double normal_dissipation;   // ledger, grain–grain normal dashpot
};

HeadOn head_on(const ContactLaw& law, double v, double dt) {
  World w(collision_config(law, dt));
  const auto a = w.add(Kind::Grain, -kRadius - 0.003, 0.0, kRadius);
  const auto b = w.add(Kind::Grain, kRadius + 0.003, 0.0, kRadius);
  w.particles().vx[a] = 0.5 * v;
  w.particles().vx[b] = -0.5 * v;
  w.reset_ledger();
  // Through the contact and well apart again (t_c is 5·10⁻³ for these laws).
  while (w.time() < 0.006 / v + 3.0 * collision_time(law, 0.5)) w.step();
  const Particles& p = w.particles();
  return {(p.vx[w.index_of(1)] - p.vx[w.index_of(0)]) / v, w.energy().normal_dissipation[kGG]};
}

// ---------------------------------------------------------------------------
// A unit disk bouncing off the flat floor: it arrives with normal speed u
// (downwards, −ŷ) and tangential speed w (+x̂), without spin, so the slip of
// its contact point, s = v_x + ω r (ω > 0 counter-clockwise, the contact
// point below the centre), starts at w.
struct Bounce {
  double vx, vy, omega;          // after separation
  double normal_dissipation;     // ledger, grain–floor
  double tangential_dissipation;
  double kinetic0, kinetic1;
  double max_spring_energy = 0;  // largest ½ k_t ξ² during the contact
  double max_energy_error = 0;   // largest |K + E_elastic − K0| during the contact
  double max_elastic_error = 0;  // largest |E_elastic − (½ k_n δ² + ½ k_t ξ²)|
  double contact_time = 0;
  double slip() const { return vx + omega * kRadius; }
};

Bounce bounce(const ContactLaw& law, double u, double w_t, double dt) {
  World w(collision_config(law, dt));
  w.add(Kind::Fixed, 0.0, -kFloorRadius, kFloorRadius);
  const double gap = 0.002;
  const auto id = static_cast<std::uint32_t>(w.add(Kind::Grain, 0.0, kRadius + gap, kRadius));
  EXPECT_NEAR(w.particles().mass[id], kMass, 1e-12);
  EXPECT_NEAR(w.particles().inertia[id], kInertia, 1e-12);
  w.particles().vx[id] = w_t;
  w.particles().vy[id] = -u;
  w.reset_ledger();
  Bounce out{};
  out.kinetic0 = w.energy().kinetic();
  bool touched = false;
  for (int s = 0; s < 1'000'000; ++s) {
    w.step();
    const Particles& p = w.particles();
    const auto d = w.index_of(id);
    const double overlap = kRadius + kFloorRadius - std::hypot(p.x[d], p.y[d] + kFloorRadius);
    if (overlap > 0.0) {
      touched = true;
      out.contact_time += dt;
      const EnergyReport e = w.energy();
      double spring = 0.0;  // the one listed pair's ½ k_t ξ²
      for (double xi : w.neighbours().grains().history) spring += 0.5 * law.kt * xi * xi;
      out.max_spring_energy = std::max(out.max_spring_energy, spring);
      out.max_energy_error =
          std::max(out.max_energy_error, std::fabs(e.kinetic() + e.elastic_total() - out.kinetic0));
      out.max_elastic_error = std::max(
          out.max_elastic_error, std::fabs(e.elastic[kGF] - (0.5 * law.kn * overlap * overlap + spring)));
    } else if (touched) {
      break;
    }
  }
  w.run(10);  // free flight: nothing changes any more
  const Particles& p = w.particles();
  const auto d = w.index_of(id);
  const EnergyReport e = w.energy();
  out.vx = p.vx[d];
  out.vy = p.vy[d];
  out.omega = p.omega[d];
  out.normal_dissipation = e.normal_dissipation[kGF];
  out.tangential_dissipation = e.tangential_dissipation[kGF];
  out.kinetic1 = e.kinetic();
  return out;
}

// Angular momentum of the disk about the contact point (rigid-body impact
// theory: the contact point's displacement during the impact is neglected):
// L_C = I ω + m (r_C × v) with r_C = (0, r) from the contact point to the
// centre, so L_C = I ω − m r v_x. The contact force acts at C, so L_C cannot
// change: I Δω = m r Δv_x, i.e. Δω = J_t r / I with J_t = m Δv_x. (In the
// run the grain slides ~0.005 along the R = 10⁴ floor, tilting its normal by
// ~5·10⁻⁷, which turns that fraction of J_n ≈ 2 into tangential impulse:
// measured |ΔL_C| ≈ 5·10⁻⁷, asserted below 5·10⁻⁶. A lever arm or torque
// off by the overlap δ ~ 3·10⁻³ would show as δ J_t ~ 5·10⁻⁴.)
constexpr double kAngularMomentumTolerance = 5e-6;
double angular_momentum_about_contact(double vx, double omega) {
  return kInertia * omega - kMass * kRadius * vx;
}

// dt as a fraction of the grain–grain collision time of `law`.
double step_for(const ContactLaw& law, double fraction) { return fraction * collision_time(law, 0.5); }

}  // namespace

// ---------------------------------------------------------------------------
// 1. What the normal dashpot dissipates in one binary collision.
//
// Two grains approach at v_n and separate at e v_n: in the centre-of-mass
// frame the kinetic energy falls from ½ m_eff v_n² to ½ m_eff e² v_n², and
// with no tangential motion, no gravity and no overlap left, the only place it can go
// is the normal dashpot. So the ledger's grain–grain normal channel must hold
// ½ m_eff v_n² (1 − e²), with e the MEASURED restitution: this is energy
// conservation for the integrated run, and fails if the dashpot's work is
// booked at the wrong velocity, with the wrong mass or the wrong dt: booked
// as γ_n m_eff v_n² dt, ignoring that the dashpot's own half kick slows the
// pair before its force has done its work, it was γ_n dt/2 too large (1.55%
// at γ_n = 300, dt = t_c/50: this test failed). Measured at dt = t_c/50 and
// t_c/100: within 0.03% for γ_n = 50 and 300; we ask 1%. Separately, the
// measured e must equal the analytic e = exp(−γ_n t_c/2) of the linear
// spring-dashpot (contact_law.hpp), to 1% at dt = t_c/100 (the onset is
// resolved to O(dt/t_c): measured −0.03% at γ_n = 50, +0.7% at γ_n = 300;
// at t_c/50 the strong dashpot is 1.8% off, so test_collision.cpp, too,
// checks γ_n = 300 at t_c/100).
TEST(ContactPhysics, BinaryCollisionDissipatesHalfMeffVnSquaredTimesOneMinusESquared) {
  for (double gamma_n : {50.0, 300.0}) {
    ContactLaw law;
    law.gamma_n = gamma_n;
    const double m_eff = 0.5;
    const double e_analytic = restitution_coefficient(law, m_eff);
    for (double fraction : {0.02, 0.01}) {
      for (double v : {0.3, 1.0, 3.0}) {
        const HeadOn h = head_on(law, v, step_for(law, fraction));
        const double expected = 0.5 * m_eff * v * v * (1.0 - h.restitution * h.restitution);
        EXPECT_NEAR(h.normal_dissipation, expected, 0.01 * expected)
            << "γ_n = " << gamma_n << ", dt = " << fraction << " t_c, v = " << v;
        if (fraction <= 0.01) {
          EXPECT_NEAR(h.restitution, e_analytic, 0.01 * e_analytic) << "γ_n = " << gamma_n << ", v = " << v;
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------
// 3a. Oblique collision, sliding regime.
//
// Rigid-body impact with Coulomb friction (Walton 1993; Foerster et al. 1994,
// Phys. Fluids 6, 1108): if the contact point slips in one direction for the
// whole impact, the tangential impulse is J_t = −μ J_n (J_n = m u (1+e) the
// normal impulse, opposing the slip). For a disk on an immobile floor:
//   Δv_x = J_t/m,   Δω = r J_t / I,   Δs = Δv_x + r Δω = J_t (1/m + r²/I) = 3 J_t/m,
// so the slip ends at s' = w − 3 μ (1+e) u, which must stay ≥ 0 (sliding
// throughout) — here w = u = 1, μ = 0.1: s' = 0.4 undamped. The Cundall-Strack
// spring must reach the cap at once for this to hold from the first step:
// k_t w > μ k_n u, i.e. w/u > 3.5 μ, true here. With the normal dashpot the
// normal force turns tensile just before separation (F_n = k_n δ − γ_n m v_n,
// v_n > 0) and the cap is μ|F_n|, so ∫|F_t| exceeds μ J_n by twice the tensile
// impulse, ≈ (γ_n m)² e u / k_n ≈ 0.3% of J_n for the defaults: inside the
// 1% we ask. Measured: |J_t|/(μ J_n) = 0.99999 undamped, 1.0043 damped; spin
// within 0.5% and final slip within 0.003 of the analytic values.
TEST(ContactPhysics, SlidingObliqueCollisionFollowsCoulombImpulse) {
  for (double gamma_n : {0.0, 50.0}) {
    ContactLaw law;
    law.gamma_n = gamma_n;
    law.mu = 0.1;
    const double u = 1.0, w = 1.0;
    const Bounce b = bounce(law, u, w, step_for(law, 0.01));
    const double e = b.vy / u;
    const double e_analytic = restitution_coefficient(law, kMass);
    EXPECT_NEAR(e, e_analytic, 0.01 * e_analytic) << "γ_n = " << gamma_n;
    const double jn = kMass * (b.vy + u);  // normal impulse, measured
    const double jt = kMass * (b.vx - w);  // tangential impulse on the grain
    EXPECT_NEAR(jt, -law.mu * jn, 0.01 * law.mu * jn) << "γ_n = " << gamma_n;
    // The spin the impulse gives, Δω = J_t r / I (here from the analytic J_t).
    const double jt_analytic = -law.mu * kMass * u * (1.0 + e_analytic);
    EXPECT_NEAR(b.omega, jt_analytic * kRadius / kInertia, 0.01 * std::fabs(jt_analytic * kRadius / kInertia));
    // Still slipping forwards at the end: gross slip throughout.
    const double slip_analytic = w - 3.0 * law.mu * (1.0 + e_analytic) * u;
    EXPECT_GT(b.slip(), 0.0);
    EXPECT_NEAR(b.slip(), slip_analytic, 0.01 * w) << "γ_n = " << gamma_n;
    // Angular momentum about the contact point is conserved.
    EXPECT_NEAR(angular_momentum_about_contact(b.vx, b.omega), angular_momentum_about_contact(w, 0.0),
                kAngularMomentumTolerance);
  }
}

// ---------------------------------------------------------------------------
// 3b. Oblique collision, sticking regime.
//
// With μ so large that the Coulomb cap is never reached, the contact point is
// tied to the floor by the linear spring F_t = −k_t ξ, ξ̇ = s (no tangential
// damping). The slip obeys ṡ = F_t/m_t with the tangential effective mass
//   1/m_t = 1/m + r²/I   (from Δs = J_t (1/m + r²/I) above; = 3/m for a disk),
// so ξ̈ = −(k_t/m_t) ξ: a tangential oscillation at ω_t = sqrt(3 k_t/m),
// independent of the normal motion, with s(t) = w cos(ω_t t). It lasts as
// long as the normal contact, t_c = π/ω_n (undamped normal, ω_n = sqrt(k_n/m)),
// and the slip leaves reversed: s' = w cos(ω_t t_c) = −β w with the
// tangential restitution
//   β = −cos(π sqrt(3 k_t/k_n)) = −cos(π sqrt(6/7)) = 0.9727   (k_t = 2/7 k_n).
// (Cf. Schäfer, Dippel & Wolf 1996 for the linear-spring contact; for spheres
// I = 2/5 m r² gives 1 + m r²/I = 7/2, and k_t = 2/7 k_n makes ω_t = ω_n.)
// The tangential impulse is J_t = m_t (s' − w) = −m_t w (1 + β), hence
// Δv_x = J_t/m and Δω = J_t r / I. When δ → 0 at separation the cap μ k_n δ
// falls below k_t |ξ| for an instant (≈ k_t ξ/(μ k_n u) ~ 10⁻⁷ here): that
// slip releases the ½ k_t ξ(t_c)² = ½ m_t w² sin²(ω_t t_c) still in the spring
// to the tangential channel, which must then hold exactly what the slip mode
// lost, ½ m_t (w² − s'²) (1%; measured 0.02%), and the analytic value to 10%:
// the contact's end is resolved to a step, a phase error up to ω_t dt = 0.01
// that sin²(ω_t t_c) (sin = 0.23) amplifies to ±9% (β only to ±0.25%).
// Measured at dt = t_c/200: β = 0.9745 (+0.16%), Δv_x and Δω +0.1%,
// released energy −5.7%, t_c +0.06%.
TEST(ContactPhysics, StickingObliqueCollisionFollowsLinearTangentialSpring) {
  ContactLaw law;  // k_t = 2/7 k_n
  law.gamma_n = 0.0;
  law.mu = 1.0e3;
  const double u = 1.0, w = 1.0;
  const Bounce b = bounce(law, u, w, step_for(law, 0.005));
  const double m_t = 1.0 / (1.0 / kMass + kRadius * kRadius / kInertia);
  ASSERT_NEAR(m_t, kMass / 3.0, 1e-15);
  const double omega_t = std::sqrt(law.kt / m_t);
  const double tc = std::numbers::pi * std::sqrt(kMass / law.kn);
  const double beta = -std::cos(omega_t * tc);
  ASSERT_NEAR(beta, -std::cos(std::numbers::pi * std::sqrt(6.0 / 7.0)), 1e-12);
  EXPECT_NEAR(b.contact_time, tc, 0.01 * tc);
  // The slip reverses (tangential restitution β > 0): the regime boundary.
  EXPECT_LT(b.slip(), 0.0);
  EXPECT_NEAR(-b.slip() / w, beta, 0.01 * beta);
  const double jt = -m_t * w * (1.0 + beta);
  EXPECT_NEAR(b.vx - w, jt / kMass, 0.01 * std::fabs(jt / kMass));
  EXPECT_NEAR(b.omega, jt * kRadius / kInertia, 0.01 * std::fabs(jt * kRadius / kInertia));
  EXPECT_NEAR(angular_momentum_about_contact(b.vx, b.omega), angular_momentum_about_contact(w, 0.0),
                kAngularMomentumTolerance);
  // The normal motion is untouched by the tangential one: e = 1.
  EXPECT_NEAR(b.vy / u, 1.0, 1e-3);
  // What the opening spring releases (5% of the tangential kinetic energy ½ m_t w²).
  const double lost = 0.5 * m_t * (w * w - b.slip() * b.slip());
  EXPECT_NEAR(b.tangential_dissipation, lost, 0.01 * lost);
  const double released = 0.5 * m_t * w * w * std::pow(std::sin(omega_t * tc), 2);
  EXPECT_NEAR(b.tangential_dissipation, released, 0.1 * released);
}

// Across the regimes (J_n = 2 m u here, no dashpot, w = u): the friction
// impulse can exceed neither the Coulomb bound μ J_n nor the sticking value
// J_stick = m_t w (1 + β) of the test above (a spring that never slips gives
// the most a linear spring can), so |J_t| ≤ min(μ J_n, J_stick). It meets
// the Coulomb bound while the contact slides throughout, which rigid-body
// theory puts at w ≥ 3 μ (1+e) u, μ ≤ 1/6 (final slip w − 6 μ u ≥ 0), and
// approaches J_stick as μ grows. Measured: |J_t| = μ J_n to 10⁻⁵ up to
// μ = 1/4 (the spring stays on its falling cap even after the slip reverses),
// 1% below the bound at μ = 0.3, then 0.647, 0.655, 0.657 for μ = 0.5, 1, 2
// against J_stick = 0.6577.
TEST(ContactPhysics, FrictionImpulseIsBoundedByCoulombAndBySticking) {
  const double u = 1.0, w = 1.0;
  ContactLaw law;
  law.gamma_n = 0.0;
  const double m_t = kMass / 3.0;
  const double beta = -std::cos(std::numbers::pi * std::sqrt(3.0 * law.kt / law.kn));
  const double j_stick = m_t * w * (1.0 + beta);
  for (double mu : {0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5, 1.0, 2.0}) {
    law.mu = mu;
    const Bounce b = bounce(law, u, w, step_for(law, 0.01));
    const double jn = kMass * (b.vy + u), jt = std::fabs(kMass * (b.vx - w));
    EXPECT_LE(jt, std::min(mu * jn, j_stick) * (1.0 + 1e-3)) << "μ = " << mu;
    if (mu < 1.0 / 6.0) {
      EXPECT_NEAR(jt, mu * jn, 0.01 * mu * jn) << "μ = " << mu << " (sliding throughout)";
      EXPECT_NEAR(b.slip(), w - 6.0 * mu * u, 0.01 * w) << "μ = " << mu;
    }
    if (mu >= 1.0) {
      EXPECT_NEAR(jt, j_stick, 0.01 * j_stick) << "μ = " << mu;
    }
  }
}

// ---------------------------------------------------------------------------
// 4. A stuck tangential spring stores energy and returns it.
//
// For a disk, choosing k_t = k_n/3 makes ω_t = sqrt(3 k_t/m) = ω_n: the
// tangential oscillation completes its half period exactly when the normal
// contact ends, so ξ(t) = (w/ω_n) sin(ω_n t) and δ(t) = (u/ω_n) sin(ω_n t)
// vanish together. Their ratio is constant, k_t |ξ| / (k_n δ) = w/(3u), so
// with μ > w/(3u) (we take μ = 100) the contact sticks throughout, even as
// δ → 0. With no normal and no tangential damping nothing dissipates, so:
//  - during the contact K + ½ k_n δ² + ½ k_t ξ² = K0 (the ledger's elastic
//    energy must include the spring: at mid-contact it holds ½ m_t w², 1/6
//    of K0 here, far beyond the tolerance),
//  - at mid-contact the slip is zero and the spring holds all the tangential
//    mode's energy, ½ k_t ξ_max² = ½ m_t w²,
//  - the tangential channel stays at zero,
//  - after separation the slip is exactly reversed (β = 1) and the kinetic
//    energy, translational + rotational, is K0 again.
// Tolerances: the step is t_c/200 (ω dt = 0.011); velocity Verlet's energy
// error on a linear spring is O((ω dt)²) ≈ 10⁻⁴, so 2·10⁻⁴ K0 during the
// contact and after it, and the tangential channel below 2·10⁻⁵ K0 (a slip,
// or a spring left loaded at the end, would put a good part of ½ m_t w² =
// 0.17 K0 there); the sampled peak of ½ k_t ξ² to 1%. Measured: peak
// 0.166668 (analytic 1/6), energy error 1.5·10⁻⁵ K0, D^t 3.8·10⁻⁶ K0,
// K_after − K0 = −4.8·10⁻⁶ K0, slip after −0.99999 w.
TEST(ContactPhysics, StuckTangentialSpringStoresAndReturnsEnergy) {
  ContactLaw law;
  law.kt = law.kn / 3.0;
  law.gamma_n = 0.0;
  law.gamma_t = 0.0;
  law.mu = 100.0;
  const double u = 1.0, w = 1.0;
  const Bounce b = bounce(law, u, w, step_for(law, 0.005));
  const double m_t = kMass / 3.0;
  const double k0 = b.kinetic0;
  ASSERT_NEAR(k0, 0.5 * kMass * (u * u + w * w), 1e-12);
  EXPECT_NEAR(b.max_spring_energy, 0.5 * m_t * w * w, 0.01 * 0.5 * m_t * w * w);
  EXPECT_LT(b.max_elastic_error, 1e-9 * k0) << "the ledger's elastic energy is ½ k_n δ² + ½ k_t ξ²";
  EXPECT_LT(b.max_energy_error, 2e-4 * k0);
  EXPECT_LT(std::fabs(b.tangential_dissipation), 2e-5 * k0);
  EXPECT_EQ(b.normal_dissipation, 0.0);
  EXPECT_NEAR(b.kinetic1, k0, 2e-4 * k0);
  EXPECT_NEAR(b.slip(), -w, 1e-3 * w);
  EXPECT_NEAR(b.vy, u, 1e-3 * u);
}

// ---------------------------------------------------------------------------
// 5. The ledger's closure residual shrinks with dt.
//
// A damped, frictional pile of 200 grains falls onto a floor and partly
// settles (2 time units: thousands of collisions, sliding and sticking
// contacts). The residual is integration error, so it must vanish as dt → 0.
// Velocity Verlet is second order for smooth forces, but a contact (and its
// dashpot) switches on mid-step, an O(dt) error per collision
// (Tuley et al. 2010): we expect an order between 1 and 2. Measured (max
// |residual| over the run, dt = t_c/25 … t_c/200, seven seeds): ratios
// 1.8–4.0 per halving, fitted order 1.31–1.44 (1.34 for this seed; the
// residual is 3·10⁻⁴ of the dissipated energy at t_c/50). We assert each
// halving cuts the residual by ≥ 1.6 and the fitted order is ≥ 1.1. Chaos
// makes single ratios noisy (with 100 grains one fell to 1.3), hence 200.
// A channel booked with a relative error of even 10⁻³ leaves a residual floor
// that stops shrinking and fails this; before the two ledger corrections of
// the ledger corrections (the dashpot's own half kick, the opening spring's last half step)
// it was 1.6 here, from two first-order errors of opposite sign cancelling at
// coarse steps (the residual itself 2–5 times larger).
TEST(ContactPhysics, ClosureResidualShrinksWithTimeStep) {
  const double T = 2.0;
  std::vector<double> dts, residuals;
  for (double dt : {2.0e-4, 1.0e-4, 5.0e-5, 2.5e-5}) {
    WorldConfig cfg;
    cfg.box = Box{.periodic_x = true, .x_min = 0.0, .width = 20.0};
    cfg.effects = Effects{.gravity = true, .normal_damping = true, .friction = true, .energy_ledger = true};
    cfg.step.dt = dt;
    World w(cfg);
    crater::test::add_floor(w, 0.0);
    crater::test::add_lattice_grains(w, 200, 0.9, 1.1, 0.05, 0.5, 7u);
    w.reset_ledger();
    const auto per_sample = static_cast<std::uint64_t>(std::llround(0.01 / dt));
    double worst = 0.0;
    while (w.time() < T - 0.5 * dt) {
      w.run(per_sample);
      worst = std::max(worst, std::fabs(w.energy().residual));
    }
    const EnergyReport e = w.energy();
    // Real dissipation in both channels, so both are under test.
    ASSERT_GT(e.normal_dissipation[kGG], 0.2 * e.dissipated());
    ASSERT_GT(e.tangential_dissipation[kGG], 0.2 * e.dissipated());
    dts.push_back(dt);
    residuals.push_back(worst);
    std::printf("dt = %.2e: max |residual| = %.4e of %.3f dissipated\n", dt, worst, e.dissipated());
  }
  for (std::size_t k = 1; k < dts.size(); ++k)
    EXPECT_GE(residuals[k - 1] / residuals[k], 1.6) << "dt " << dts[k - 1] << " → " << dts[k];
  // Least-squares slope of log residual against log dt.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(dts.size());
  for (std::size_t k = 0; k < dts.size(); ++k) {
    const double x = std::log(dts[k]), y = std::log(residuals[k]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double order = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  std::printf("measured order of the closure residual in dt: %.2f\n", order);
  EXPECT_GE(order, 1.1);
}
