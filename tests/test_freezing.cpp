// The active region (effects.freeze_at_rest, issue 12): with its thresholds at
// zero a run is bit for bit the run without it; a bed left to rest freezes
// and keeps its springs and stored energy while frozen; a ball striking a
// frozen bed thaws it and lands within the scatter of unfrozen drops (a
// small bed is too chaotic for a 1 % comparison of single drops); the ledger
// closes within 1 % of E0 with freezing on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "sim/protocols/impact.hpp"
#include "tests/scenes.hpp"

using namespace crater::sim;

namespace {

const World& small_bed() {
  static const World bed = crater::test::prepared_bed(1200, 30.0, 2);
  return bed;
}

ImpactSpec small_ball() {
  ImpactSpec spec;
  spec.diameter = 8.0;
  spec.density_ratio = 2.0;
  spec.v0 = 4.0;
  return spec;
}

ImpactControl control() {
  ImpactControl c;
  c.dt = 2.5e-4;  // t_c/20
  c.max_time = 25.0;
  return c;
}

// The bed's effects with the ledger on, as an impact that writes energy.csv runs.
Effects impact_effects() {
  Effects e = small_bed().config().effects;
  e.energy_ledger = true;
  return e;
}

Effects freezing(double freeze_speed, double thaw_speed, double force_fraction) {
  Effects e = impact_effects();
  e.freeze_at_rest = true;
  e.freeze_speed = freeze_speed;
  e.thaw_speed = thaw_speed;
  e.thaw_force_fraction = force_fraction;
  return e;
}

World impact_on_bed(const Effects& e) {
  // The bed's own material: with a lower μ the bed itself would start to
  // slide at release, and the tests are about freezing, not that.
  Material m;
  m.projectile = m.grain;
  return impact_world(small_bed().state(), small_bed().config().box, m, e, control());
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

std::size_t free_grains(const World& w) {
  std::size_t n = 0;
  for (Kind k : w.particles().kind) n += k == Kind::Grain;
  return n;
}

}  // namespace

// Zero thresholds: no grain is ever slower than 0, so none freezes, and the
// checks themselves must not disturb anything: positions, velocities and
// springs agree bit for bit with the run without freezing.
TEST(Freezing, ZeroThresholdsEqualTheUnfrozenRun) {
  World plain = impact_on_bed(impact_effects());
  World zero = impact_on_bed(freezing(0.0, 0.0, 0.0));
  const ImpactResult a = run_impact(plain, small_ball(), control());
  const ImpactResult b = run_impact(zero, small_ball(), control());
  EXPECT_EQ(zero.active_region().freezes, 0u);
  ASSERT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.depth, b.depth);
  const Particles &p = plain.particles(), &q = zero.particles();
  EXPECT_TRUE(same_bits(p.x, q.x) && same_bits(p.y, q.y));
  EXPECT_TRUE(same_bits(p.vx, q.vx) && same_bits(p.vy, q.vy) && same_bits(p.omega, q.omega));
  const auto sa = plain.state().springs, sb = zero.state().springs;
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t k = 0; k < sa.size(); ++k) EXPECT_EQ(sa[k].xi, sb[k].xi) << k;
}

// A bed left alone freezes almost whole (its grains keep breathing at a few
// 1e-3 sqrt(g d_g) after preparation, so the test freezes below 1e-2); frozen, its springs and its stored
// elastic energy stay what they were (the dormant pairs keep them).
TEST(Freezing, RestingBedFreezesAndKeepsItsSpringsAndEnergy) {
  World w = impact_on_bed(freezing(Effects{}.freeze_speed, Effects{}.thaw_speed, Effects{}.thaw_force_fraction));
  Particles& p = w.particles();
  std::fill(p.vx.begin(), p.vx.end(), 0.0);
  std::fill(p.vy.begin(), p.vy.end(), 0.0);
  std::fill(p.omega.begin(), p.omega.end(), 0.0);
  w.run(1);
  w.reset_ledger();
  const double elastic0 = w.energy().elastic_total();
  w.run(static_cast<std::uint64_t>(0.5 / w.dt()));
  const std::size_t frozen = w.active_region().frozen;
  EXPECT_GT(frozen, 0.9 * static_cast<double>(free_grains(w))) << "a bed at rest should freeze";
  EXPECT_GT(w.neighbours().stats().dormant_pairs, 0u);
  const auto springs_frozen = w.state().springs;
  const double elastic_frozen = w.energy().elastic_total();
  w.run(static_cast<std::uint64_t>(0.5 / w.dt()));
  EXPECT_EQ(w.active_region().frozen, frozen) << "nothing moved, so nothing thaws";
  const auto springs_later = w.state().springs;
  ASSERT_EQ(springs_later.size(), springs_frozen.size());
  for (std::size_t k = 0; k < springs_later.size(); ++k) EXPECT_EQ(springs_later[k].xi, springs_frozen[k].xi);
  EXPECT_NEAR(w.energy().elastic_total(), elastic_frozen, 1e-9 * elastic_frozen);
  std::printf("elastic energy frozen / before: %.5f\n", elastic_frozen / elastic0);
  // The settling before it froze moved little: the stored energy is within
  // 3 %. It is a chaotic observable: the same run with the contact forces
  // summed in two orders (rounding apart) gave -0.64 % and +1.44 %.
  EXPECT_NEAR(elastic_frozen, elastic0, 0.03 * elastic0);
  EXPECT_LT(std::fabs(w.energy().residual), 1e-6 * elastic0);
}

// The ball lands on a bed that is entirely frozen: the grains it strikes
// thaw at once and the disturbance thaws what it reaches. A single drop on a
// small bed is chaotic: releasing it 1, 2, 3 or 4 steps later (a 1e-16
// difference) moves its depth by ~8 % (measured: sd 0.21 of 2.6 over 8
// drops), so one frozen run cannot be held to 1 % of one unfrozen run (the
// full-bed accuracy study measures that). It must land within 3 standard
// deviations of the unfrozen drops from the same state; a bed that failed
// to thaw would hold the ball at its surface, far outside.
TEST(Freezing, BallStrikingAFrozenBedThawsItAndLandsWithinTheUnfrozenScatter) {
  Effects e = freezing(Effects{}.freeze_speed, Effects{}.thaw_speed, Effects{}.thaw_force_fraction);
  e.freeze_check_interval = 1e-3;  // frozen after the first few steps, before the ball lands
  World w = impact_on_bed(e);
  Particles& p = w.particles();
  std::fill(p.vx.begin(), p.vx.end(), 0.0);
  std::fill(p.vy.begin(), p.vy.end(), 0.0);
  std::fill(p.omega.begin(), p.omega.end(), 0.0);
  w.run(static_cast<std::uint64_t>(std::ceil(2.5e-3 / w.dt())));
  ASSERT_EQ(w.active_region().frozen, free_grains(w));
  const WorldState frozen_bed = w.state();

  std::vector<double> depths;
  for (int delay = 0; delay < 5; ++delay) {
    World plain = impact_world(frozen_bed, w.config().box, w.config().material,
                               impact_effects(), control());
    plain.run(static_cast<std::uint64_t>(delay));
    const ImpactResult r = run_impact(plain, small_ball(), control());
    ASSERT_TRUE(r.at_rest);
    depths.push_back(r.depth);
  }
  double mean = 0.0, var = 0.0;
  for (double d : depths) mean += d / static_cast<double>(depths.size());
  for (double d : depths) var += (d - mean) * (d - mean) / static_cast<double>(depths.size() - 1);
  const double sd = std::sqrt(var);

  Effects usual = w.config().effects;  // then checks as usual
  usual.freeze_check_interval = Effects{}.freeze_check_interval;
  w.set_effects(usual);
  const ImpactResult r = run_impact(w, small_ball(), control());
  ASSERT_TRUE(r.at_rest);
  EXPECT_GE(w.active_region().thaws, free_grains(w) / 2) << "the impact must thaw the grains it reaches";
  EXPECT_NEAR(r.depth, mean, 3.0 * sd) << "unfrozen drops: mean " << mean << ", sd " << sd;
  EXPECT_LT(sd, 0.2 * mean) << "the unfrozen drops scatter too much for the scene to test anything";
  double worst = 0.0;
  for (const EnergySample& s : r.energy) worst = std::max(worst, std::fabs(s.residual));
  EXPECT_LT(worst, 0.01 * r.E0);
  std::printf("unfrozen depths %.4f +- %.4f, frozen %.4f, thaws %llu\n", mean, sd, r.depth,
              static_cast<unsigned long long>(w.active_region().thaws));
}

// With freezing on from the release at the default thresholds: grains do
// freeze (their kinetic energy is booked), and every channel together still
// closes within 1 % of E0 at every sample.
TEST(Freezing, LedgerClosesWithFreezingOn) {
  World w = impact_on_bed(freezing(Effects{}.freeze_speed, Effects{}.thaw_speed, Effects{}.thaw_force_fraction));
  const ImpactResult r = run_impact(w, small_ball(), control());
  ASSERT_TRUE(r.at_rest);
  EXPECT_GT(w.active_region().freezes, 0u);
  EXPECT_GT(w.active_region().frozen_particle_steps, 0.0);
  double worst = 0.0;
  for (const EnergySample& e : r.energy) worst = std::max(worst, std::fabs(e.residual));
  EXPECT_LT(worst, 0.01 * r.E0);
  EXPECT_GE(r.energy.back().frozen_kinetic, 0.0);
}
