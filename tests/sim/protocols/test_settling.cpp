// A bed at rest under the strike's law: a bed compacted at μ = 0.5 and struck
// at μ = 0.1 gives way by itself (its springs are over the lower cap), and
// settling it first under μ = 0.1 leaves a bed that stays put.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/protocols/bed_control.hpp"
#include "sim/protocols/bed_settling.hpp"
#include "tests/support/scenes.hpp"

namespace crater::sim {
namespace {

ImpactControl strike_control(double duration) {
  ImpactControl c;
  c.step.dt = 2.0e-4;
  c.max_time = duration;
  c.sample_interval = 0.05;
  return c;
}

World strike_world(const World& bed, double mu, const ImpactControl& c) {
  Material m;
  m.grain.mu = m.projectile.mu = mu;
  Effects e;
  e.energy_ledger = true;
  return impact_world(bed.state(), bed.config().box, m, e, c);
}

const World& bed_prepared_at_half() {
  static const World bed = test::prepared_bed(600, 20.0, 0, 8.0);  // μ = 0.5
  return bed;
}

// Measured on this 600-grain bed: unsettled at μ = 0.1 the grains lose
// several m_g g d_g of potential energy in 5 time units and the fastest grain
// passes 0.05 after the first; settled, the same control loses under a
// hundredth of that and no grain moves faster than the settling's rest speed.
TEST(Settling, ABedMadeWithMoreFrictionCreepsUnlessSettledUnderTheStrikesLaw) {
  const ImpactControl c = strike_control(5.0);
  World unsettled = strike_world(bed_prepared_at_half(), 0.1, c);
  const ControlResult before = run_control(unsettled, c);

  World w = strike_world(bed_prepared_at_half(), 0.1, c);
  const SettleRecord rec = settle_bed(w, SettleProtocol{});
  EXPECT_TRUE(rec.at_rest);
  EXPECT_GT(rec.max_displacement, 0.05) << "nothing gave way: is this bed over the μ = 0.1 cap at all?";
  EXPECT_LT(rec.delta_potential, 0.0) << "a bed that gives way under gravity sinks";
  const ControlResult after = run_control(w, c);

  const double lost_before = before.max_abs_delta_potential(), lost_after = after.max_abs_delta_potential();
  std::printf("control at mu = 0.1: |dU_g| %.4g unsettled, %.4g settled; fastest grain after t = 1: %.3g, %.3g; "
              "settled in %.2f, moved at most %.3g\n",
              lost_before, lost_after, before.max_speed_after(1.0), after.max_speed_after(1.0), rec.time,
              rec.max_displacement);
  EXPECT_GT(lost_before, 1.0);
  EXPECT_LT(lost_after, 0.01 * lost_before);
  EXPECT_LT(after.max_speed_after(1.0), SettleProtocol{}.rest_speed);
  // The ledger still closes over the control of the settled bed.
  EXPECT_LT(std::fabs(after.samples.back().residual), 1e-6 * (std::fabs(after.samples.back().dissipated) + 1.0));
}

// A bed already at rest under the strike's law settles at once: the minimum
// time, no grain moving by more than a thousandth of a diameter.
TEST(Settling, ABedAtRestUnderTheSameLawIsLeftAsItIs) {
  const ImpactControl c = strike_control(1.0);
  World w = strike_world(bed_prepared_at_half(), 0.5, c);
  const SettleRecord rec = settle_bed(w, SettleProtocol{});
  EXPECT_TRUE(rec.at_rest);
  EXPECT_NEAR(rec.time, SettleProtocol{}.drag_time + SettleProtocol{}.min_time, 0.06);
  EXPECT_LT(rec.max_displacement, 1e-3);
  EXPECT_NEAR(rec.packing_after, rec.packing_before, 1e-4);
}

}  // namespace
}  // namespace crater::sim
