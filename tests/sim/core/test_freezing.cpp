// The active region (effects.freeze_at_rest): with its thresholds at
// zero a run is bit for bit the run without it; a bed left to rest freezes
// and keeps its springs and stored energy while frozen; a ball striking a
// frozen bed thaws it and lands within the scatter of unfrozen drops (a
// small bed is too chaotic for a 1 % comparison of single drops); the ledger
// closes within 1 % of E0 with freezing on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "sim/protocols/bed_preparation.hpp"
#include "sim/protocols/impact.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/same_bits.hpp"

using namespace crater::sim;

namespace {

using crater::test::same_bits;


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
  c.step.dt = 2.5e-4;  // t_c/20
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

// The ball lands on a bed that is frozen but for the grains out of balance: the grains it strikes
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
  // All but the grains out of balance (its velocities were zeroed, not its
  // forces: 26 of 1,200, rattlers and grains on a sliding contact, measured).
  ASSERT_GT(w.active_region().frozen, 0.97 * static_cast<double>(free_grains(w)));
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

// ---- Frozen grains whose load changes, and driven walls ----------------------

namespace {

// 80 grains prepared by the paper's protocol (one tap) on a floor of ten
// fixed grains in a periodic box 10 wide, left 2 more time units to let a
// last rattler stop and set at rest: a pile eight layers deep, nearly in
// balance. With `support` = Wall its floor grains become wall grains (a row
// that can be driven; here at rest).
WorldState small_pile(Kind support) {
  static const WorldState pile = [] {
    BedSpec spec;
    spec.n_grains = 80;
    spec.width = 10.0;
    PreparationProtocol protocol;
    protocol.taps = 1;
    protocol.pour_time = 4.0;
    World w = prepare_bed(spec, protocol, Material{}, Effects{}).world;
    w.run(static_cast<std::uint64_t>(2.0 / w.dt()));
    Particles& p = w.particles();
    for (auto* v : {&p.vx, &p.vy, &p.omega}) std::fill(v->begin(), v->end(), 0.0);
    return w.state();
  }();
  WorldState s = pile;
  for (Kind& k : s.particles.kind)
    if (k == Kind::Fixed) k = support;
  return s;
}

// The pile in a world with freezing off, or on at the default thresholds
// (checked every 1e-3, so the pile freezes within a few steps).
World pile_world(const WorldState& s, bool freeze) {
  WorldConfig cfg;
  cfg.box = Box{.periodic_x = true, .x_min = 0.0, .width = 10.0};
  cfg.effects.energy_ledger = true;
  cfg.effects.freeze_at_rest = freeze;
  cfg.effects.freeze_check_interval = 1e-3;
  World w(cfg);
  w.restore(s);
  return w;
}

// The largest distance between a particle in two runs (matched by id).
double largest_separation(const World& a, const World& b) {
  const Particles &p = a.particles(), &q = b.particles();
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto j = b.index_of(p.id[i]);
    worst = std::max(worst, std::hypot(a.config().box.wrap_dx(p.x[i] - q.x[j]), p.y[i] - q.y[j]));
  }
  return worst;
}

// The largest displacement of a free grain since the state `s` (matched by id).
double largest_displacement(const World& w, const WorldState& s) {
  const Particles& p = w.particles();
  std::vector<std::size_t> at(s.particles.size());
  for (std::size_t k = 0; k < s.particles.size(); ++k) at[s.particles.id[k]] = k;
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Grain || p.id[i] >= at.size()) continue;
    const std::size_t k = at[p.id[i]];
    worst = std::max(worst, std::hypot(w.config().box.wrap_dx(p.x[i] - s.particles.x[k]), p.y[i] - s.particles.y[k]));
  }
  return worst;
}

void set_wall_velocity(World& w, double vx, double vy) {
  Particles& p = w.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Wall) p.vx[i] = vx, p.vy[i] = vy;
}

// One scene three ways: freezing off, freezing on, and off again with one
// grain 1e-9 d_g aside (the twin: how far chaos alone parts two runs).
struct SideBySide {
  World off, on, twin;
  double frozen_apart = 0.0, twin_apart = 0.0;  // largest separations from `off` over the samples
  std::size_t frozen_walls = 0;                 // wall grains found frozen, summed over the samples
  explicit SideBySide(const WorldState& s) : off(pile_world(s, false)), on(pile_world(s, true)), twin(pile_world(s, false)) {
    twin.particles().x[twin.index_of(20)] += 1e-9;
  }
  template <class F>
  void each(F&& f) {
    for (World* w : {&off, &on, &twin}) f(*w);
  }
  // `parts` samples 0.1 apart.
  void run(int parts) {
    const auto part = static_cast<std::uint64_t>(std::llround(0.1 / off.dt()));
    for (int k = 0; k < parts; ++k) {
      each([&](World& w) { w.run(part); });
      frozen_apart = std::max(frozen_apart, largest_separation(off, on));
      twin_apart = std::max(twin_apart, largest_separation(off, twin));
      for (std::size_t i = 0; i < on.particles().size(); ++i)
        frozen_walls += on.particles().kind[i] == Kind::Wall && on.is_frozen(i);
    }
  }
  void report(const char* what, const WorldState& s) const {
    std::printf("%s: frozen and unfrozen runs up to %.3g d_g apart, the twin %.3g; the pile moved up to %.3g d_g "
                "(%llu thaws)\n",
                what, frozen_apart, twin_apart, largest_displacement(off, s),
                static_cast<unsigned long long>(on.active_region().thaws));
  }
};

// Runs the scene at rest for 0.05 (the frozen world freezes).
void settle(SideBySide& r) {
  r.each([](World& w) { w.run(static_cast<std::uint64_t>(std::llround(0.05 / w.dt()))); });
}

}  // namespace

// A grain dropped from 4 d_g onto a frozen pile: the grains it strikes and
// those their motion reaches thaw, and every grain moves as with freezing off.
// Before the grain lands the frozen pile is 2e-5 d_g from the unfrozen one
// (which creeps from its nearly balanced rest); after, the bounce is
// chaotic: the twin, one grain of its pile 1e-9 d_g aside, parts from the
// unfrozen run by up to 0.016 d_g over the 4 time units, and the frozen run
// by 0.013 (measured; 0.022, the twin 0.014, on the pile made since the release caps springs). Tolerance 0.05 d_g, three times the twin's; a pile that did not thaw would
// hold the grain on its top, d_g away. The falling grain itself must not
// freeze: released at rest it is slow at its first checks, but not in balance.
TEST(Freezing, GrainDroppedOnAFrozenPileMovesItAsUnfrozen) {
  const WorldState s = small_pile(Kind::Fixed);
  SideBySide r(s);
  settle(r);
  ASSERT_EQ(r.on.active_region().frozen, free_grains(r.on)) << "the pile at rest freezes whole";
  double top = 0.0, x_top = 0.0;
  for (std::size_t i = 0; i < r.on.particles().size(); ++i)
    if (r.on.particles().y[i] > top) top = r.on.particles().y[i], x_top = r.on.particles().x[i];
  r.each([&](World& w) { w.add(Kind::Grain, x_top + 0.2, top + 4.0, 0.5); });
  r.run(40);
  r.report("dropped grain", s);
  EXPECT_GE(r.on.active_region().thaws, free_grains(r.on) / 2);
  EXPECT_LT(r.frozen_apart, 0.05);
}

// A frozen pile on a row of wall grains, the row then lowered at a
// prescribed 0.05 sqrt(g d_g) for 2 time units: its support goes, and the
// pile must follow it down as the unfrozen pile does (a pile left hovering
// is the whole 0.1 d_g of the lowering away). Measured: 2.1e-3 d_g apart
// (the twin 3.7e-4) on the pile made before the release capped its springs
// to the law, 1.3e-2 (the twin 1.4e-3) on the pile made since: a frozen
// grain is held until its load has changed by a tenth, a few 1e-5 d_g of
// overlap, and the first layers' lag adds up, by how much depends on the
// pile. Tolerance 0.03 d_g, under a third of the lowering. No wall grain
// ever freezes.
TEST(Freezing, FrozenPileOnALoweredSupportFollowsItAsUnfrozen) {
  const WorldState s = small_pile(Kind::Wall);
  SideBySide r(s);
  settle(r);
  EXPECT_GT(r.on.active_region().frozen, free_grains(r.on) / 2) << "the pile at rest freezes";
  r.each([](World& w) { set_wall_velocity(w, 0.0, -0.05); });
  r.run(20);
  r.report("lowered support", s);
  EXPECT_EQ(r.frozen_walls, 0u);
  EXPECT_GT(largest_displacement(r.off, s), 0.09);
  EXPECT_LT(r.frozen_apart, 0.03);
}

// A row of wall grains resting on a frozen pile, then driven across it at
// 0.05 sqrt(g d_g) for 2 time units: it drags the pile's top as it does with
// freezing off. A driven wall grain is never still, whatever its speed now:
// no grain touching it freezes while it rests, and none of it ever does.
// Measured: up to 9.6e-3 d_g apart, the twin 2.9e-3 (1.3e-2 and 1.8e-2 on the pile made since the release caps springs) (the drag is a slow
// shear, mildly chaotic); the wall moves 0.1 d_g and drags the top by 0.07.
// Tolerance 0.03 d_g: a top the wall slid through would be 0.07 away.
TEST(Freezing, WallDrivenAcrossAFrozenPileDragsItAsUnfrozen) {
  WorldState s = small_pile(Kind::Fixed);
  {
    // A wall row touching the pile's top: its grains sit on the highest
    // grain under each, 1e-5 d_g into it (k_n δ = 2 m_g g, a light press).
    World w = pile_world(s, false);
    for (int k = 0; k < 10; ++k) {
      const double x = 0.5 + k;
      double y = 0.0;
      const Particles& p = w.particles();
      for (std::size_t i = 0; i < p.size(); ++i) {
        const double dx = w.config().box.wrap_dx(p.x[i] - x);
        const double reach = p.radius[i] + 0.5 - 1e-5;
        if (std::fabs(dx) < reach) y = std::max(y, p.y[i] + std::sqrt(reach * reach - dx * dx));
      }
      w.add(Kind::Wall, x, y, 0.5);
    }
    w.run(1);
    Particles& p = w.particles();
    for (auto* v : {&p.vx, &p.vy, &p.omega}) std::fill(v->begin(), v->end(), 0.0);
    s = w.state();
  }
  SideBySide r(s);
  settle(r);
  EXPECT_GT(r.on.active_region().frozen, 0u) << "the pile away from the wall freezes";
  std::size_t frozen_next_to_wall = 0;
  const Particles& p = r.on.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size() && r.on.is_frozen(i); ++j)
      frozen_next_to_wall += p.kind[j] == Kind::Wall && std::hypot(r.on.config().box.wrap_dx(p.x[i] - p.x[j]),
                                                                   p.y[i] - p.y[j]) < p.radius[i] + p.radius[j];
  EXPECT_EQ(frozen_next_to_wall, 0u) << "grains touching a wall froze";
  r.each([](World& w) { set_wall_velocity(w, 0.05, 0.0); });
  r.run(20);
  r.report("driven wall", s);
  EXPECT_EQ(r.frozen_walls, 0u);
  EXPECT_GT(largest_displacement(r.off, s), 0.05);
  EXPECT_LT(r.frozen_apart, 0.03);
}
