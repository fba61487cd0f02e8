// crater and Box2D: the same ball released on the same small bed
// in crater (soft springs, velocity Verlet) and in Box2D (rigid contacts, an
// iterative solver, symplectic Euler in float32): the same free fall before
// the first contact, settled depths of the same size at v0 = 0, the same
// trend with the ball's density, and a deterministic Box2D run.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/crosscheck/box2d_settling.hpp"
#include "sim/protocols/ball_placement.hpp"
#include "sim/protocols/impact.hpp"
#include "tests/support/cli_helpers.hpp"
#include "tests/support/scenes.hpp"
#include "workbench/files/csv_table.hpp"

using namespace crater::sim;
using crater::sim::crosscheck::Box2dDrop;
using crater::sim::crosscheck::Box2dResult;
using crater::sim::crosscheck::Box2dSettings;
using crater::sim::crosscheck::run_box2d_settling;

namespace {

// 800 grains in a box 24 wide (about 28 grains deep), one tap: wide enough
// for a D_b = 6 ball in the middle to stay 9 d_g from either side.
// Committed (tests/data/box2d_bed.bed), so the depths measured on it do not
// move when the preparation code does.
const World& small_bed() {
  static const World bed = crater::test::committed_bed("box2d_bed");
  return bed;
}

constexpr double kMu = 0.5;

ImpactControl control() {
  ImpactControl c;
  c.max_time = 30.0;
  return c;
}

World impact_world_of(const World& bed) {
  Material m;
  m.grain.mu = kMu;
  m.projectile = m.grain;
  return impact_world(bed.state(), bed.config().box, m, Effects{}, control());
}

Box2dDrop drop_of(const BallPlacement& ball) {
  Box2dDrop d;
  d.ball = ball;
  d.mu_grain = d.mu_ball = kMu;
  return d;
}

struct Pair {
  double crater_depth, box2d_depth;
};

// The same v0 = 0 drop in both engines.
Pair settle(double diameter, double density_ratio) {
  World w = impact_world_of(small_bed());
  ImpactSpec spec;
  spec.diameter = diameter;
  spec.density_ratio = density_ratio;
  const BallPlacement ball = place_ball(w, spec);
  const ImpactResult c = run_impact(w, spec, control());
  EXPECT_TRUE(c.at_rest);
  const Box2dResult b = run_box2d_settling(small_bed().particles(), small_bed().config().box, drop_of(ball), control());
  EXPECT_TRUE(b.at_rest);
  std::printf("D_b = %g, rho_b/rho_g = %g: crater d = %.4f (t = %.2f), Box2D d = %.4f (t = %.2f), ratio %.3f\n",
              diameter, density_ratio, c.depth, c.stopping_time, b.depth, b.stopping_time, b.depth / c.depth);
  return {c.depth, b.depth};
}

}  // namespace

// A ball released 12 d_g above the bed at v0 = 2 falls freely until it touches.
// crater's velocity Verlet is exact for a constant force: s = v0 t + g t²/2
// to roundoff. Box2D's symplectic Euler (v += h g, then x += h v) is exactly
// s_n = v0 t_n + g t_n (t_n + h)/2: the parabola plus g h t/2, an O(h) lead.
// With that term taken off, both give the parabola to 1e-6 relative. Box2D
// computes in float32: at h = 1/600 its rounding alone moved s by 2.5e-5
// relative over the fall (3,000 steps); at the default h = 2^-9 every
// velocity and position of the fall is exactly representable, so the fall is
// exact (measured 0 against crater's 1e-12).
TEST(Box2dFreeFall, BothEnginesFollowTheParabolaBeforeContact) {
  const double v0 = 2.0, lift = 12.0;
  World w = impact_world_of(small_bed());
  ImpactSpec spec;
  spec.diameter = 6.0;
  spec.v0 = v0;
  BallPlacement ball = place_ball(w, spec);
  ball.y += lift;
  const double release = ball.release_level();
  const std::uint32_t id = add_ball(w, ball);
  // crater, sampled every 0.01 until the ball's lowest point is within a grain of the bed's top.
  double worst_crater = 0.0;
  int rows = 0;
  for (int k = 1;; ++k) {
    w.run(static_cast<std::uint64_t>(std::llround(0.01 / w.dt())));
    const double t = 0.01 * k;
    const auto b = w.index_of(id);
    const double s = release - (w.particles().y[b] - ball.radius);
    if (s > lift - 1.0) break;
    const double parabola = v0 * t + 0.5 * t * t;
    worst_crater = std::max(worst_crater, std::fabs(s - parabola) / parabola);
    ++rows;
  }
  EXPECT_GT(rows, 100);
  EXPECT_LT(worst_crater, 1e-6);

  ImpactControl c = control();
  c.max_time = 5.0;
  const Box2dSettings settings;
  const Box2dResult r = run_box2d_settling(small_bed().particles(), small_bed().config().box, drop_of(ball), c, settings);
  const double h = static_cast<double>(static_cast<float>(1.0 / settings.steps_per_time));
  ASSERT_GT(r.first_contact_time, 0.0);
  double worst_box2d = 0.0, worst_raw = 0.0;
  int box2d_rows = 0;
  for (const TrackSample& s : r.track) {
    if (s.t == 0.0 || s.t >= r.first_contact_time - 2.0 * h || s.s > lift - 1.0) continue;
    const double parabola = v0 * s.t + 0.5 * s.t * s.t;
    worst_box2d = std::max(worst_box2d, std::fabs(s.s - 0.5 * h * s.t - parabola) / parabola);
    worst_raw = std::max(worst_raw, (s.s - parabola) / (0.5 * h * s.t));
    ++box2d_rows;
  }
  std::printf("free fall: crater %.3g, Box2D %.3g relative (raw lead %.6f of g h t/2), %d and %d rows\n",
              worst_crater, worst_box2d, worst_raw, rows, box2d_rows);
  EXPECT_GT(box2d_rows, 100);
  EXPECT_LT(worst_box2d, 1e-6);
}

// At v0 = 0 on the small bed. A rigid ball on rigid grains and a soft ball on
// springs k_n = 2e5 must sink by the same order: the depth is set by how far the
// ball pushes grains aside before the bed can carry its weight, which both
// engines resolve, not by contact compliance (δ ~ weight/k_n ~ 1e-3 d_g).
// They differ by tens of percent: a static pile's force network is not
// unique, and Box2D's few Gauss-Seidel sweeps per step leave a deep pile
// softer (slower to carry load) than a converged rigid solution. Measured on
// the committed bed at ρ_b/ρ_g = 2: crater 1.541, Box2D 1.044, a ratio of
// 0.678. One drop is chaotic: released 1 to 4 steps later crater's depth
// ranges over 1.48-1.61 (sd 3.5 %). Tolerance: the measured ratio ± 25 %
// (0.51-0.85), about seven such standard deviations, room for Box2D's own
// scatter; a change of either engine that moves a depth by more than a
// drop's scatter fails it.
TEST(Box2dSettling, ZeroVelocityDepthsAgreeWithinTensOfPercent) {
  const Pair p = settle(6.0, 2.0);
  ASSERT_GT(p.crater_depth, 0.1);
  ASSERT_GT(p.box2d_depth, 0.1);
  EXPECT_NEAR(p.box2d_depth / p.crater_depth, 0.678, 0.25 * 0.678);
}

TEST(Box2dSettling, DepthGrowsWithBallDensityInBothEngines) {
  const Pair light = settle(6.0, 1.0), heavy = settle(6.0, 4.0);
  EXPECT_GT(heavy.crater_depth, light.crater_depth);
  EXPECT_GT(heavy.box2d_depth, light.box2d_depth);
}

TEST(Box2dSettling, TwoRunsAreBitIdentical) {
  World w = impact_world_of(small_bed());
  ImpactSpec spec;
  spec.diameter = 6.0;
  spec.v0 = 1.0;
  const BallPlacement ball = place_ball(w, spec);
  ImpactControl c = control();
  c.max_time = 4.0;
  const Box2dResult a = run_box2d_settling(small_bed().particles(), small_bed().config().box, drop_of(ball), c);
  const Box2dResult b = run_box2d_settling(small_bed().particles(), small_bed().config().box, drop_of(ball), c);
  ASSERT_EQ(a.track.size(), b.track.size());
  for (std::size_t k = 0; k < a.track.size(); ++k) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.track[k].s), std::bit_cast<std::uint64_t>(b.track[k].s)) << k;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.track[k].s_dot), std::bit_cast<std::uint64_t>(b.track[k].s_dot)) << k;
  }
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.final_angle), std::bit_cast<std::uint64_t>(b.final_angle));
  EXPECT_GT(a.track.back().s, 0.0);
}

// `crater run` of a box2d_crosscheck recipe writes the table, both tracks and a
// chart per drop, and both engines' depths in the CSV.
TEST(Box2dCli, CrosscheckRecipeWritesTheTableAndAChartPerDrop) {
  namespace fs = std::filesystem;
  const fs::path out = crater::test::scratch("crater_box2d_cli") / "run";
  const std::string cache = "CRATER_CACHE=" + (fs::temp_directory_path() / "crater_box2d_cli_cache").string();
  const crater::test::CommandResult r =
      crater::test::run_crater("run tests/recipes/small_box2d_crosscheck.toml --out " + out.string(), cache);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"box2d_crosscheck.csv", "box2d_crosscheck.md", "summary.json", "D6_r2_v0.png",
                        "D6_r2_v1.png", "D6_r2_v0_crater_track.csv", "D6_r2_v0_box2d_track.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const crater::files::CsvTable csv = crater::files::read_csv_table(out / "box2d_crosscheck.csv");
  ASSERT_EQ(csv.header.size(), 19u);
  ASSERT_EQ(csv.rows.size(), 2u);
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    EXPECT_GT(csv.number(i, "crater_depth"), 0.0) << "row " << i;
    EXPECT_GT(csv.number(i, "box2d_depth"), 0.0) << "row " << i;
  }
}
