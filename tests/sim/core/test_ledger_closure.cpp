// Damped, frictional settling of 2,000 polydisperse grains: every joule that
// leaves kinetic and potential energy must show up in a ledger channel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "sim/core/world.hpp"
#include "tests/support/scenes.hpp"

using namespace crater::sim;

namespace {
World settling_bed(bool friction) {
  WorldConfig cfg;
  cfg.box = Box{.periodic_x = true, .x_min = 0.0, .width = 40.0};
  cfg.effects = Effects{.gravity = true, .normal_damping = true, .friction = friction,
                        .energy_ledger = true};
  World w(cfg);
  crater::test::add_floor(w, 0.0);
  crater::test::add_lattice_grains(w, 2000, 0.9, 1.1, 0.05, 0.5, 7u);
  w.reset_ledger();
  return w;
}
}  // namespace

TEST(LedgerClosure, DampedFrictionalSettlingClosesWithinHalfPercent) {
  World w = settling_bed(true);
  const double kinetic0 = w.energy().kinetic();
  double dissipated = 0.0;
  for (int block = 0; block < 12; ++block) {
    w.run(10000);  // 12 time units in all: the pile has come to rest
    const EnergyReport e = w.energy();
    dissipated = e.dissipated();
    EXPECT_LT(std::fabs(e.residual), 0.005 * dissipated) << "at t = " << w.time();
  }
  const EnergyReport e = w.energy();
  // Friction and inelastic collisions both did real work, in their own channels.
  const auto gg = static_cast<int>(ContactClass::GrainGrain);
  const auto gf = static_cast<int>(ContactClass::GrainFloor);
  EXPECT_GT(e.normal_dissipation[gg], 0.05 * dissipated);
  EXPECT_GT(e.tangential_dissipation[gg], 0.05 * dissipated);
  EXPECT_GT(e.normal_dissipation[gf], 0.0);
  EXPECT_EQ(e.normal_dissipation[static_cast<int>(ContactClass::ProjectileGrain)], 0.0);
  // At rest, the potential and initial kinetic energy are dissipated or stored.
  EXPECT_LT(e.kinetic(), 1e-3 * dissipated);
  EXPECT_NEAR(kinetic0 - e.delta_potential_grain, dissipated + e.elastic_total() + e.kinetic(),
              0.005 * dissipated);
}

// Without friction a contact's force is along the line of centres, so it
// exerts no torque: 2,000 polydisperse grains settling from rest in spin
// (thousands of oblique contacts) keep ω = 0 and θ = 0 exactly, and the
// dashpots alone take what the fall releases, the ledger closing to 0.5 % of
// it. A kernel that let any tangential force through (a tangential dashpot,
// a spring, a torque arm) would spin them.
TEST(LedgerClosure, FrictionlessGrainsNeverSpinAndTheLedgerCloses) {
  World w = settling_bed(false);
  for (int block = 0; block < 4; ++block) {
    w.run(5000);
    const Particles& p = w.particles();
    double spin = 0.0, turn = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) spin = std::max(spin, std::fabs(p.omega[i])), turn = std::max(turn, std::fabs(p.theta[i]));
    ASSERT_EQ(spin, 0.0) << "at t = " << w.time();
    ASSERT_EQ(turn, 0.0) << "at t = " << w.time();
  }
  const EnergyReport e = w.energy();
  EXPECT_GT(e.dissipated(), 0.0);
  EXPECT_LT(std::fabs(e.residual), 0.005 * e.dissipated());
}

TEST(LedgerClosure, ViscousDragIsBookedAndTheLedgerStillCloses) {
  World w = settling_bed(true);
  w.set_viscous_damping(2.0);
  w.run(40000);
  const EnergyReport e = w.energy();
  EXPECT_GT(e.drag_dissipation, 0.05 * e.dissipated());
  EXPECT_LT(std::fabs(e.residual), 0.005 * (e.dissipated() + e.drag_dissipation));
}

TEST(LedgerClosure, DrivenWallWorkEntersTheBalance) {
  // A grain layer sheared by a wall of glued grains moving at constant speed:
  // the wall's work is what the grains dissipate and store.
  WorldConfig cfg;
  cfg.box = Box{.periodic_x = true, .x_min = 0.0, .width = 20.0};
  cfg.effects.energy_ledger = true;
  World w(cfg);
  crater::test::add_floor(w, 0.0);
  crater::test::add_lattice_grains(w, 200, 0.9, 1.1, 0.05, 0.0, 3u);
  w.run(60000);  // settle first
  double top = 0.0;
  for (std::size_t i = 0; i < w.particles().size(); ++i)
    top = std::max(top, w.particles().y[i] + w.particles().radius[i]);
  for (int k = 0; k < 20; ++k) {
    const auto g = w.add(Kind::Wall, 0.5 + k, top + 0.52, 0.5);
    w.particles().vx[g] = 0.5;
    w.particles().vy[g] = -0.2;  // presses down into the layer while shearing
  }
  w.reset_ledger();
  w.run(20000);
  const EnergyReport e = w.energy();
  EXPECT_GT(e.boundary_work, 1.0);
  EXPECT_GT(e.dissipated(), 0.5 * e.boundary_work);
  EXPECT_LT(std::fabs(e.residual), 0.005 * e.boundary_work);
}

// A grain dragged by hand (World::set_pull, the workbench's drag): taken from
// the surface of a settled bed, pulled up and along through its neighbours
// by an anchor moving each hundred steps, then let go to fall back. What the
// hand did is booked as external work, and the ledger closes to the same
// half percent of what was dissipated; without that booking it would miss
// by the whole of the work.
TEST(LedgerClosure, AGrainDraggedByHandClosesWithItsWorkBooked) {
  World w = crater::test::committed_bed("quick_bed");
  Effects e = w.config().effects;
  e.energy_ledger = true;
  w.set_effects(e);
  const Particles& p = w.particles();
  std::uint32_t held = 0;  // the highest free grain
  double top = -1e300;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Grain && p.y[i] > top) top = p.y[i], held = p.id[i];
  w.reset_ledger();
  World::Pull hand;
  hand.id = held;
  const std::uint32_t i0 = w.index_of(held);
  const double x0 = p.x[i0], y0 = p.y[i0];
  double moved = 0.0;  // the farthest the hand took it
  for (int k = 0; k < 40; ++k) {  // up 3 d_g, then across 6 and down 7.5, into the bed
    hand.x = x0 + (k < 10 ? 0.0 : 0.2 * (k - 10));
    hand.y = y0 + (k < 10 ? 0.3 * k : 3.0 - 0.25 * (k - 10));
    w.set_pull(hand);
    w.run(200);
    moved = std::max(moved, std::hypot(p.x[w.index_of(held)] - x0, p.y[w.index_of(held)] - y0));
  }
  w.set_pull(std::nullopt);
  w.run(4000);  // let go: it settles where it is
  const EnergyReport r = w.energy();
  EXPECT_GT(moved, 3.0) << "the hand must have moved the grain";
  EXPECT_GT(std::fabs(r.external_work), 5.0) << "the hand must have done work (m_g g d_g)";
  EXPECT_GT(r.dissipated(), 1.0);
  EXPECT_LT(std::fabs(r.residual), 0.005 * (r.dissipated() + std::fabs(r.external_work)));
  std::printf("dragged grain: external work %.4g, dissipated %.4g, residual %.3g\n", r.external_work,
              r.dissipated(), r.residual);
}
