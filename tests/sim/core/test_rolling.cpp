// A disk launched sliding without spin on a flat surface: Coulomb friction
// μ m g decelerates it (v̇ = −μg) and spins it up (ω̇ = μ m g r / I = 2μg/r for
// I = ½ m r²) until v = ω r. That happens at t* = v0/(3μg) with v* = 2v0/3;
// afterwards it rolls on at v*. The "flat surface" is a fixed disk of radius
// 10⁴, which also exercises the large-particle neighbour path.
//
// Energy: it starts with K0 = ½ m v0² and rolls with ½ m v*² + ½ I (v*/r)²
// = (2/9 + 1/9) m v0² = ⅓ m v0², so sliding friction must have dissipated
// K0 − ⅓ m v0² = m v0²/6, all of it in the ledger's tangential (grain–floor)
// channel: the normal dashpot has no normal motion to damp, and once rolling
// the spring is stuck and dissipates nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/world.hpp"

using namespace crater::sim;

namespace {

struct RollingRun {
  double t_roll;     // first time the slip velocity v − ωr reaches zero
  double v_rolling;  // speed well after t_roll
  double mass;
  double tangential_dissipation;  // ledger, grain–floor, at the end
  double normal_dissipation;
};

RollingRun launch(double v0, double mu) {
  WorldConfig cfg;
  cfg.box.periodic_x = false;
  cfg.material.grain.mu = mu;
  cfg.material.projectile = cfg.material.grain;
  cfg.effects.energy_ledger = true;
  World w(cfg);
  const double R = 1.0e4, r = 0.5;
  const double sag = 1.0 / cfg.material.grain.kn;  // static overlap m g / k_n for m = 1
  w.add(Kind::Fixed, 0.0, -R, R);
  const auto id = static_cast<std::uint32_t>(w.add(Kind::Grain, 0.0, r - sag, r));
  w.particles().vx[id] = v0;
  w.reset_ledger();
  const double t_expected = v0 / (3.0 * mu);
  RollingRun out{-1.0, 0.0, w.particles().mass[id], 0.0, 0.0};
  double slip_prev = v0, t_prev = 0.0;
  while (w.time() < 2.0 * t_expected) {
    w.step();
    const auto d = w.index_of(id);  // indices change when the world sorts itself
    // ω > 0 is counter-clockwise: rolling to +x needs ω = −v/r, so slip = v + ω r.
    const double s = w.particles().vx[d] + w.particles().omega[d] * r;
    if (out.t_roll < 0 && s <= 0.0)
      out.t_roll = t_prev + (w.time() - t_prev) * slip_prev / (slip_prev - s);
    slip_prev = s;
    t_prev = w.time();
  }
  out.v_rolling = w.particles().vx[w.index_of(id)];
  const auto floor = static_cast<int>(ContactClass::GrainFloor);
  out.tangential_dissipation = w.energy().tangential_dissipation[floor];
  out.normal_dissipation = w.energy().normal_dissipation[floor];
  return out;
}

}  // namespace

TEST(Rolling, SlidingDiskRollsAtTwoThirdsSpeedAtPredictedTime) {
  for (double mu : {0.5, 0.3}) {
    for (double v0 : {1.0, 2.0}) {
      const RollingRun run = launch(v0, mu);
      const double t_star = v0 / (3.0 * mu);
      EXPECT_NEAR(run.t_roll, t_star, 0.02 * t_star) << "mu = " << mu << ", v0 = " << v0;
      EXPECT_NEAR(run.v_rolling, 2.0 * v0 / 3.0, 0.02 * 2.0 * v0 / 3.0)
          << "mu = " << mu << ", v0 = " << v0;
    }
  }
}

// The energy argument at the top: friction takes m v0²/6, within 2% as for
// the speeds. Measured: within 0.02% for every μ and v0 here.
TEST(Rolling, SlidingFrictionDissipatesOneSixthOfTheInitialEnergy) {
  for (double mu : {0.5, 0.3}) {
    for (double v0 : {1.0, 2.0}) {
      const RollingRun run = launch(v0, mu);
      const double expected = run.mass * v0 * v0 / 6.0;
      EXPECT_NEAR(run.tangential_dissipation, expected, 0.02 * expected) << "mu = " << mu << ", v0 = " << v0;
      EXPECT_LT(run.normal_dissipation, 1e-3 * expected) << "mu = " << mu << ", v0 = " << v0;
    }
  }
}

TEST(Rolling, FrictionlessDiskKeepsSliding) {
  WorldConfig cfg;
  cfg.box.periodic_x = false;
  cfg.effects.friction = false;
  World w(cfg);
  w.add(Kind::Fixed, 0.0, -1.0e4, 1.0e4);
  const auto id = static_cast<std::uint32_t>(w.add(Kind::Grain, 0.0, 0.5 - 5e-6, 0.5));
  w.particles().vx[id] = 1.0;
  w.run(5000);
  const auto d = w.index_of(id);
  // Only the curvature of the R = 10⁴ "floor" changes the speed: after sliding
  // a distance x it has dropped x²/2R, so v² grows by x²/R.
  const double x = w.particles().x[d];
  EXPECT_NEAR(w.particles().vx[d], std::sqrt(1.0 + x * x / 1.0e4), 1e-6);
  EXPECT_EQ(w.particles().omega[d], 0.0);
}
