// The release books nothing: a bed prepared under one law and struck under
// another starts its ledger from a state that already obeys the strike's law.
// Its springs are capped once, to the strike's Coulomb limit, before the
// reference is taken, so the first step books no friction for springs that
// were over the cap only because the bed was made with more friction.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/protocols/impact.hpp"
#include "tests/support/scenes.hpp"

namespace crater::sim {
namespace {

struct FirstStep {
  double residual = 0.0;  // closure residual after one step [m_g g d_g]
  double elastic = 0.0;   // elastic energy stored in the bed at the reference [m_g g d_g]
};

// One step of a ball-free strike on `bed` at grain friction `mu`, from the
// bed at rest, as run_impact starts it (velocities zeroed, ledger reset).
FirstStep first_step(const World& bed, double mu, double dt = 2.0e-4) {
  Material m;
  m.grain.mu = m.projectile.mu = mu;
  Effects e;
  e.energy_ledger = true;
  ImpactControl control;
  control.step.dt = dt;
  World w = impact_world(bed.state(), bed.config().box, m, e, control);
  Particles& p = w.particles();
  for (std::size_t i = 0; i < p.size(); ++i) p.vx[i] = p.vy[i] = p.omega[i] = 0.0;
  w.reset_ledger();
  FirstStep out;
  out.elastic = w.energy().elastic_total();
  w.step();
  out.residual = w.energy().residual;
  return out;
}

const World& bed_prepared_at_half() {
  static const World bed = test::prepared_bed(600, 20.0, 0, 8.0);  // μ = 0.5, the default material
  return bed;
}

// The bed's springs hold up to 0.5 k_n δ; at μ = 0.3 and 0.1 many are over
// the cap. Uncapped springs restored after the reference was taken made the
// first step book ½ k_t (ξ² − ξ_cap²) as friction: on this bed a residual of
// 7.4·10⁻³ (μ = 0.3) and 4.2·10⁻² (μ = 0.1) of the bed's elastic energy,
// the same at every dt, because it was a booking. What is left now is the
// first step's own velocity-Verlet energy error of a bed that starts to move
// (its capped forces no longer balance): (F₁² − F₀²) dt²/8m per grain, which
// falls as dt⁴ (measured: 16× per halving) down to roundoff. Asserted: at
// most 10⁻⁶ of the elastic energy at an impact's step (3.2·10⁻⁷ measured at
// μ = 0.1), at least an 8-fold fall per halving of dt (a booking would not
// fall at all), and at most 10⁻⁹ of it at dt = 2.5·10⁻⁵ (6.4·10⁻¹¹ measured).
TEST(Release, AStrikeWithLessFrictionThanTheBedWasMadeWithBooksNothingAtRelease) {
  for (const double mu : {0.5, 0.3, 0.1}) {
    const FirstStep at_impact_dt = first_step(bed_prepared_at_half(), mu, 2.0e-4);
    const FirstStep half = first_step(bed_prepared_at_half(), mu, 1.0e-4);
    const FirstStep fine = first_step(bed_prepared_at_half(), mu, 2.5e-5);
    ASSERT_GT(at_impact_dt.elastic, 0.0);
    EXPECT_LE(std::fabs(at_impact_dt.residual), 1e-6 * at_impact_dt.elastic)
        << "mu = " << mu << ": residual " << at_impact_dt.residual << " against elastic " << at_impact_dt.elastic;
    if (std::fabs(at_impact_dt.residual) > 1e-10 * at_impact_dt.elastic) {  // above roundoff: it must scale
      EXPECT_GE(std::fabs(at_impact_dt.residual), 8.0 * std::fabs(half.residual))
          << "mu = " << mu << ": the first step's residual does not fall with dt (" << at_impact_dt.residual
          << " at dt = 2e-4, " << half.residual << " at 1e-4): something is booked at release";
    }
    EXPECT_LE(std::fabs(fine.residual), 1e-9 * fine.elastic) << "mu = " << mu << " at dt = 2.5e-5";
  }
}

// The cap is applied once and kept: a spring the strike's law truncated is
// not restored, so its stored energy (and the force the bed feels) is what
// the law allows. With friction lowered to 0.1 the bed's tangential elastic
// energy falls, and no spring holds more than μ k_n δ.
TEST(Release, SpringsOverTheStrikesCapAreTruncatedToIt) {
  const World& bed = bed_prepared_at_half();
  Material m;
  m.grain.mu = m.projectile.mu = 0.1;
  Effects e;
  e.energy_ledger = true;
  ImpactControl control;
  control.step.dt = 2.0e-4;
  World w = impact_world(bed.state(), bed.config().box, m, e, control);
  for (std::size_t i = 0; i < w.particles().size(); ++i)  // at rest, as run_impact releases it
    w.particles().vx[i] = w.particles().vy[i] = w.particles().omega[i] = 0.0;
  w.evaluate_forces();
  const Particles& p = w.particles();
  const Box& box = w.config().box;
  std::size_t contacts = 0, over = 0;
  const PairList& list = w.neighbours().grains();
  for (std::size_t r = 0; r < list.rows(); ++r) {
    const std::uint32_t i = list.row_particle[r];
    for (std::uint32_t k = list.row_start[r]; k < list.row_start[r + 1]; ++k) {
      const std::uint32_t j = list.partner[k];
      const double dx = box.wrap_dx(p.x[i] - p.x[j]), dy = p.y[i] - p.y[j];
      const double delta = p.radius[i] + p.radius[j] - std::hypot(dx, dy);
      if (delta <= 0.0) {
        EXPECT_EQ(list.history[k], 0.0) << "an open pair keeps a spring";
        continue;
      }
      ++contacts;
      // At rest the cap is μ k_n δ (the dashpot sees no motion).
      // Within the roundoff of δ = r_i + r_j − |r_ij| (10⁻¹⁶ of a diameter).
      if (m.grain.kt * std::fabs(list.history[k]) > 0.1 * m.grain.kn * (delta + 1e-14)) ++over;
    }
  }
  EXPECT_GT(contacts, 500u);
  EXPECT_EQ(over, 0u) << over << " of " << contacts << " springs over the cap μ k_n δ";
}

}  // namespace
}  // namespace crater::sim
