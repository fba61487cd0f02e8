// Health checks during a run (sim/core/health_check.hpp): a run
// that goes wrong stops at the next check with a HealthError naming the step,
// the particle and its neighbours, never carries on to a garbage result; a
// sound run is never stopped. Every other suite runs with the checks on at
// their defaults, so a false alarm would fail them too.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "sim/core/world.hpp"
#include "tests/support/scenes.hpp"

using namespace crater::sim;

namespace {

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A small pile settling on a floor: the checks run every 10 steps.
World settling_pile() {
  WorldConfig cfg;
  cfg.box.width = 12.0;
  cfg.step.dt = 2.5e-4;
  cfg.step.health.every = 10;
  World w(cfg);
  crater::test::add_floor(w, 0.0);
  crater::test::add_lattice_grains(w, 60, 0.9, 1.1, 0.05, 0.5, 7);
  return w;
}

// Runs until a HealthError or `steps`; returns the error's problem and report.
struct Stopped {
  bool stopped = false;
  std::uint64_t at_step = 0;
  HealthProblem problem;
  std::string report, message;
};
Stopped run_until_stopped(World& w, std::uint64_t steps) {
  Stopped s;
  try {
    w.run(steps);
  } catch (const HealthError& e) {
    s.stopped = true;
    s.at_step = w.steps();
    s.problem = e.problem;
    s.report = e.report;
    s.message = e.what();
  }
  return s;
}

// Two frictionless undamped disks of diameter 1 meet head-on at relative
// speed v: the deepest overlap is v sqrt(m_eff/k_n) (m_eff = m/2 = 0.5).
double head_on_overlap(double v, double kn) { return v * std::sqrt(0.5 / kn); }

Stopped head_on(double v, double kn) {
  WorldConfig cfg;
  cfg.box.periodic_x = false;
  cfg.effects = Effects{.gravity = false, .normal_damping = false, .friction = false};
  cfg.material.grain.kn = kn;
  cfg.material.projectile = cfg.material.grain;
  cfg.step.health.every = 1;
  World probe(cfg);
  probe.add(Kind::Grain, 0, 0, 0.5);
  probe.add(Kind::Grain, 2, 0, 0.5);
  cfg.step.dt = 0.02 * probe.collision_time();
  World w(cfg);
  const auto a = w.add(Kind::Grain, -0.51, 0.0, 0.5);
  const auto b = w.add(Kind::Grain, 0.51, 0.0, 0.5);
  w.particles().vx[a] = 0.5 * v;
  w.particles().vx[b] = -0.5 * v;
  return run_until_stopped(w, static_cast<std::uint64_t>(3.0 * probe.collision_time() / cfg.step.dt + 0.02 / v / cfg.step.dt));
}

}  // namespace

TEST(Health, SoundSettlingIsNeverStopped) {
  World w = settling_pile();
  const Stopped s = run_until_stopped(w, 20000);
  EXPECT_FALSE(s.stopped) << s.message;
}

TEST(Health, NonFinitePositionStopsTheRunAtTheNextCheck) {
  World w = settling_pile();
  w.run(95);
  const std::uint32_t victim = 30;
  w.particles().x[victim] = std::numeric_limits<double>::quiet_NaN();
  const Stopped s = run_until_stopped(w, 1000);
  ASSERT_TRUE(s.stopped);
  EXPECT_EQ(s.at_step, 100u) << "the check every 10 steps finds it at the first one after";
  EXPECT_EQ(s.problem.fault, HealthFault::NonFinite);
  // The NaN spreads through the victim's contacts within a step, but the scan
  // names the first particle in index order that carries one; it must be the
  // victim or one of its neighbours, and the report must name the step.
  EXPECT_TRUE(contains(s.report, "step: 100\n")) << s.report;
  EXPECT_TRUE(contains(s.report, "fault: non_finite")) << s.report;
  EXPECT_TRUE(contains(s.report, "neighbours (listed pairs)")) << s.report;
  EXPECT_TRUE(contains(s.message, "lower run.dt")) << s.message;
}

TEST(Health, OverlapPastTheLimitStopsTheRunAndASafeOneDoesNot) {
  // k_n = 200: at v = 5 the analytic overlap is 0.25 (< 0.4), at v = 12 it is 0.6.
  const double kn = 200.0;
  ASSERT_LT(head_on_overlap(5.0, kn), 0.4);
  ASSERT_GT(head_on_overlap(12.0, kn), 0.4);
  EXPECT_FALSE(head_on(5.0, kn).stopped);
  const Stopped s = head_on(12.0, kn);
  ASSERT_TRUE(s.stopped);
  EXPECT_EQ(s.problem.fault, HealthFault::Overlap);
  // Stopped at the first step past the limit (checked every step): just above 0.4.
  EXPECT_GT(s.problem.value, 0.4);
  EXPECT_LT(s.problem.value, 0.45);
  EXPECT_TRUE(contains(s.report, "(in contact)")) << s.report;
  EXPECT_TRUE(contains(s.message, "health.max_overlap = 0.4")) << s.message;
}

TEST(Health, GrainBelowTheFloorStopsTheRun) {
  World w = settling_pile();
  w.run(10);
  w.particles().y[20] = -3.0;  // under the floor row at y = 0
  const Stopped s = run_until_stopped(w, 10);
  ASSERT_TRUE(s.stopped);
  EXPECT_EQ(s.problem.fault, HealthFault::BelowFloor);
  EXPECT_EQ(s.problem.index, 20u);
  EXPECT_TRUE(contains(s.message, "passed through the floor")) << s.message;
}

TEST(Health, GrainAboveTheCeilingStopsTheRun) {
  World w = settling_pile();
  HealthLimits limits = w.config().step.health;
  limits.ceiling = 50.0;
  w.set_health(limits);
  w.particles().vy[40] = 40.0;  // rises v²/2g = 800 d_g: past the ceiling after ~1.3 time units
  const Stopped s = run_until_stopped(w, 20000);
  ASSERT_TRUE(s.stopped);
  EXPECT_EQ(s.problem.fault, HealthFault::AboveCeiling);
  EXPECT_GT(s.problem.value, 50.0);
  EXPECT_LT(s.problem.value, 52.0) << "found within 10 steps of crossing";
}

TEST(Health, ZeroEveryTurnsTheChecksOff) {
  World w = settling_pile();
  HealthLimits limits = w.config().step.health;
  limits.every = 0;
  w.set_health(limits);
  w.particles().y[20] = -3.0;
  EXPECT_FALSE(run_until_stopped(w, 100).stopped);
}
