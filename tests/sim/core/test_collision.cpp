// Head-on collision of two frictionless disks against the analytic linear
// spring-dashpot solution: δ'' + γ_n δ' + (k_n/m_eff) δ = 0, so the contact
// lasts t_c = π/ω with ω = sqrt(k_n/m_eff − γ_n²/4) and the normal restitution
// is e = exp(−γ_n t_c/2).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/world.hpp"
#include "tests/support/scenes.hpp"

using namespace crater::sim;

namespace {

struct Outcome {
  double restitution;
  double duration;
};

// Two unit disks approach along x at relative speed v; contact start and end
// are interpolated linearly between steps from the sign change of the overlap.
Outcome collide(double gamma_n, double dt_fraction, double v) {
  WorldConfig cfg;
  cfg.box.periodic_x = false;
  cfg.effects = Effects{.gravity = false, .normal_damping = gamma_n > 0, .friction = false};
  cfg.material.grain.gamma_n = gamma_n;
  cfg.material.projectile = cfg.material.grain;
  World probe(cfg);
  probe.add(Kind::Grain, 0, 0, 0.5);
  probe.add(Kind::Grain, 2, 0, 0.5);
  cfg.step.dt = dt_fraction * probe.collision_time();
  World w(cfg);
  const auto a = w.add(Kind::Grain, -0.5 - 0.01, 0.0, 0.5);
  const auto b = w.add(Kind::Grain, 0.5 + 0.01, 0.0, 0.5);
  w.particles().vx[a] = 0.5 * v;
  w.particles().vx[b] = -0.5 * v;
  const crater::test::ContactTimes c = crater::test::time_head_on_contact(w, a, b, 100000);
  w.run(10);  // well apart: the relative velocity is final
  const double v_after = w.particles().vx[b] - w.particles().vx[a];
  return {v_after / v, c.duration()};
}

}  // namespace

// The dashpot switches on abruptly when a contact opens mid-step, so the error
// depends on where in a step the contact begins (varied here through v): it is
// O(dt/t_c). At the default dt = t_c/50 and finer the contact is resolved to 1%;
// at the accepted limit t_c/10 to 3% (contact_law.hpp).
TEST(Collision, RestitutionAndDurationMatchAnalyticWithinOnePercent) {
  const ContactLaw law;  // k_n = 2e5, γ_n = 50 defaults
  const double m_eff = 0.5;
  const double tc = collision_time(law, m_eff);
  const double e = restitution_coefficient(law, m_eff);
  EXPECT_NEAR(tc, 4.97e-3, 1e-5);  // t_c = π/√(k_n/m_eff − γ_n²/4) ≈ 5·10⁻³ for the default law
  for (double fraction : {0.01, 0.02}) {
    for (double v : {0.1, 0.37, 1.0, 3.3, 10.0}) {
      const Outcome o = collide(law.gamma_n, fraction, v);
      EXPECT_NEAR(o.restitution, e, 0.01 * e) << "dt = " << fraction << " t_c, v = " << v;
      EXPECT_NEAR(o.duration, tc, 0.01 * tc) << "dt = " << fraction << " t_c, v = " << v;
    }
  }
}

TEST(Collision, CoarsestAcceptedStepStaysWithinThreePercent) {
  const ContactLaw law;
  const double tc = collision_time(law, 0.5);
  const double e = restitution_coefficient(law, 0.5);
  for (double fraction : {0.05, kMaxTimeStepFraction}) {
    for (double v : {0.1, 0.37, 1.0, 3.3, 10.0}) {
      const Outcome o = collide(law.gamma_n, fraction, v);
      EXPECT_NEAR(o.restitution, e, 0.03 * e) << "dt = " << fraction << " t_c, v = " << v;
      EXPECT_NEAR(o.duration, tc, 0.03 * tc) << "dt = " << fraction << " t_c, v = " << v;
    }
  }
}

TEST(Collision, UndampedCollisionIsElastic) {
  for (double v : {0.1, 1.0, 10.0}) {
    const Outcome o = collide(0.0, 0.02, v);
    EXPECT_NEAR(o.restitution, 1.0, 1e-3);
    EXPECT_NEAR(o.duration, collision_time(ContactLaw{.gamma_n = 0.0}, 0.5), 0.01 * 4.97e-3);
  }
}

TEST(Collision, StrongerDampingLowersRestitutionAsPredicted) {
  for (double gamma : {100.0, 300.0}) {
    ContactLaw law;
    law.gamma_n = gamma;
    const double e = restitution_coefficient(law, 0.5);
    for (double v : {0.37, 1.0, 3.3}) {
      const Outcome o = collide(gamma, 0.01, v);
      EXPECT_NEAR(o.restitution, e, 0.01 * e) << "gamma_n = " << gamma << ", v = " << v;
    }
  }
}
