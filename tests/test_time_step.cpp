// The core refuses a time step above kMaxTimeStepFraction · t_c and says why.
#include <gtest/gtest.h>

#include <string>

#include "sim/core/world.hpp"

using namespace crater::sim;

TEST(TimeStep, CollisionTimeOfDefaults) {
  const ContactLaw law;
  // π / sqrt(k_n/m_eff − γ_n²/4) with m_eff = 1/2.
  EXPECT_NEAR(collision_time(law, 0.5), 3.14159265358979 / std::sqrt(4.0e5 - 625.0), 1e-12);
}

TEST(TimeStep, DefaultStepIsAccepted) {
  World w(WorldConfig{});
  w.add(Kind::Grain, 1, 1, 0.5);
  EXPECT_NO_THROW(w.step());
}

TEST(TimeStep, StepAboveStableFractionIsRefusedNamingTc) {
  WorldConfig cfg;
  cfg.dt = 1.0e-3;  // about t_c/5 for the default material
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
  cfg.dt = -1e-5;
  World w(cfg);
  w.add(Kind::Grain, 1, 1, 0.5);
  EXPECT_THROW(w.step(), TimeStepError);
}

TEST(TimeStep, StifferMaterialLowersTheLimit) {
  WorldConfig cfg;
  cfg.dt = 2.0e-4;  // fine for k_n = 2e5 ...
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
