// The core refuses a time step above kMaxTimeStepFraction · t_c and says why;
// the t_c it measures the step against is the contact duration measured on a
// head-on pair.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "sim/core/world.hpp"
#include "tests/support/scenes.hpp"

using namespace crater::sim;

namespace {

// Two frictionless disks of radii r_a and r_b (r_b < 0: a fixed grain of
// radius −r_b) closing head on at speed v without gravity, at a step of
// `fraction` of the analytic t_c: the measured contact duration, first
// overlap to separation, each crossing interpolated linearly between the two
// steps around it.
double measured_contact_duration(double gamma_n, double r_a, double r_b, double fraction, double v = 1.0) {
  const bool fixed = r_b < 0.0;
  const double rb = std::fabs(r_b);
  WorldConfig cfg;
  cfg.box.periodic_x = false;
  cfg.effects = Effects{.gravity = false, .normal_damping = gamma_n > 0.0, .friction = false};
  cfg.material.grain.gamma_n = gamma_n;
  cfg.material.projectile = cfg.material.grain;
  // The analytic value, written out here: t_c = π / sqrt(k_n/m_eff − γ_n²/4).
  const double ma = kGrainDensity * std::numbers::pi * r_a * r_a, mb = kGrainDensity * std::numbers::pi * rb * rb;
  const double m_eff = fixed ? ma : ma * mb / (ma + mb);
  const double tc = std::numbers::pi / std::sqrt(cfg.material.grain.kn / m_eff - 0.25 * gamma_n * gamma_n);
  cfg.step.dt = fraction * tc;
  cfg.step.health.every = 0;  // a lone pair, not a bed: the floor test would read the fixed grain as a floor
  World w(cfg);
  const auto a = w.add(Kind::Grain, -r_a - 0.01, 0.0, r_a);
  const auto b = w.add(fixed ? Kind::Fixed : Kind::Grain, rb + 0.01, 0.0, rb);
  w.particles().vx[a] = fixed ? v : 0.5 * v;
  if (!fixed) w.particles().vx[b] = -0.5 * v;
  const crater::test::ContactTimes c = crater::test::time_head_on_contact(w, a, b);
  EXPECT_GT(c.start, 0.0);
  EXPECT_GT(c.end, c.start);
  return c.duration();
}

}  // namespace

// The contact duration the time-step limit is built on, measured: two grains
// run into each other head on, the overlap timed from its first step to its
// last and compared with t_c = π/sqrt(k_n/m_eff − γ_n²/4) written out above
// (m_eff = m_a m_b/(m_a + m_b), or m_a against a fixed grain). Each end of
// the contact falls between two steps: the linear interpolation of the
// crossing and the dashpot switching on and off at a step rather than at the
// crossing each err by a fraction of a step, so the tolerance is one step,
// dt, at every step size (dt = t_c/25 and t_c/250: 4 % and 0.4 %; measured 0.55-0.6 dt short). The
// damping is strong (γ_n = 500, e = 0.27) so that its term moves t_c by
// 8.6 %, far outside the tolerance: a t_c without it, or with the wrong
// effective mass, fails. The world's own collision_time() (what the limit and
// "auto" use: the lightest pair) is the measured duration of its two lightest
// grains, to the same tolerance.
TEST(TimeStep, MeasuredContactDurationIsTheCollisionTime) {
  const double gamma_n = 500.0;
  struct Case {
    double ra, rb;  // rb < 0: a fixed grain
  };
  for (const Case c : {Case{0.5, 0.5}, Case{0.45, 0.55}, Case{0.5, -0.5}, Case{0.45, -5.0}}) {
    for (double fraction : {0.04, 0.004}) {
      const double ma = kGrainDensity * std::numbers::pi * c.ra * c.ra;
      const double mb = kGrainDensity * std::numbers::pi * c.rb * c.rb;
      const double m_eff = c.rb < 0.0 ? ma : ma * mb / (ma + mb);
      const double kn = ContactLaw{}.kn;
      const double tc = std::numbers::pi / std::sqrt(kn / m_eff - 0.25 * gamma_n * gamma_n);
      const double measured = measured_contact_duration(gamma_n, c.ra, c.rb, fraction);
      EXPECT_NEAR(measured, tc, fraction * tc) << "r = " << c.ra << ", " << c.rb << ", dt = " << fraction << " t_c";
      std::printf("r = %.2f, %.2f, dt = %.3f t_c: measured %.6e, analytic %.6e (%+.2f dt)\n", c.ra, c.rb,
                  fraction, measured, tc, (measured - tc) / (fraction * tc));
    }
  }
  // The world's t_c: its lightest grain (r = 0.45) against another like it.
  WorldConfig cfg;
  cfg.material.grain.gamma_n = gamma_n;
  cfg.material.projectile = cfg.material.grain;
  World w(cfg);
  w.add(Kind::Grain, 0.0, 5.0, 0.45);
  w.add(Kind::Grain, 3.0, 5.0, 0.55);
  const double fraction = 0.004;
  EXPECT_NEAR(w.collision_time(), measured_contact_duration(gamma_n, 0.45, 0.45, fraction),
              fraction * w.collision_time());
}

TEST(TimeStep, DefaultStepIsAccepted) {
  World w(WorldConfig{});
  w.add(Kind::Grain, 1, 1, 0.5);
  EXPECT_NO_THROW(w.step());
}

TEST(TimeStep, StepAboveStableFractionIsRefusedNamingTc) {
  WorldConfig cfg;
  cfg.step.dt = 1.0e-3;  // about t_c/5 for the default material
  World w(cfg);
  w.add(Kind::Grain, 1, 1, 0.45);  // lightest grain sets the limit
  try {
    w.step();
    FAIL() << "dt = 1e-3 should have been refused";
  } catch (const TimeStepError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("t_c ="), std::string::npos) << msg;
    EXPECT_NE(msg.find("dt = 0.001"), std::string::npos) << msg;
    EXPECT_NE(msg.find("above the stable limit"), std::string::npos) << msg;
  }
  EXPECT_EQ(w.steps(), 0u);
}

TEST(TimeStep, NonPositiveStepIsRefused) {
  WorldConfig cfg;
  cfg.step.dt = -1e-5;
  World w(cfg);
  w.add(Kind::Grain, 1, 1, 0.5);
  EXPECT_THROW(w.step(), TimeStepError);
}

TEST(TimeStep, StifferMaterialLowersTheLimit) {
  WorldConfig cfg;
  cfg.step.dt = 2.0e-4;  // fine for k_n = 2e5 ...
  World w(cfg);
  w.add(Kind::Grain, 1, 1, 0.5);
  EXPECT_NO_THROW(w.step());
  Material stiff;
  stiff.grain.kn = 2.0e7;  // ... but not for a 100× stiffer grain
  w.set_material(stiff);
  EXPECT_THROW(w.step(), TimeStepError);
}

// The dashpots are explicit too: γ dt above kMaxDampingStep is refused with
// the numbers and both fixes, even where the spring limit would pass.
TEST(TimeStep, DashpotAboveItsLimitIsRefused) {
  Material m;
  m.grain.gamma_n = 2000.0;  // overdamped: t_c falls back to the undamped π sqrt(m/k)
  m.projectile = m.grain;
  EXPECT_NO_THROW(check_time_step(m, 0.81, 1.0e-4));  // γ_n dt = 0.2: at the limit
  try {
    check_time_step(m, 0.81, 2.0e-4);  // γ_n dt = 0.4, dt still below 0.1 t_c = 4.5e-4
    FAIL() << "gamma_n dt = 0.4 should have been refused";
  } catch (const TimeStepError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("gamma_n dt = 0.4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("at most 0.0001"), std::string::npos) << msg;
    EXPECT_NE(msg.find("gamma_n to at most 1000"), std::string::npos) << msg;
  }
}
