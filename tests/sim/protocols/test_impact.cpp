// Impacts on a small prepared bed: the ledger closes to 1% of the
// released energy, grain friction grows with the speed, the depth is deterministic, friction
// off leaves every spin as it was, a ball released at rest
// sinks to a positive depth, a world of another time step is refused, and an
// oblique ball moves off along its angle and brings the same energy.
// (A run with the ledger off: tests/end_to_end/test_effects.cpp.)
// Each drop starts from the bed's stored state, as a `crater run` does.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "sim/protocols/bed_preparation.hpp"
#include "sim/protocols/impact.hpp"
#include "tests/support/scenes.hpp"

using namespace crater::sim;

namespace {

// One small bed for every test of this file (prepared once, ~5 s).
const World& small_bed() {
  static const World bed = crater::test::prepared_bed(1200, 30.0, 2);
  return bed;
}

// The bed's state in the impact's world (impact_world), as the runner makes
// it; the ball released at v0 along `angle` (ImpactSpec::angle).
ImpactResult drop(double v0, double mu, bool friction = true, double angle = 0.0,
                  const SampleHook& on_sample = {}) {
  const World& bed = small_bed();
  Material m;
  m.grain.mu = mu;
  m.projectile = m.grain;
  Effects e = bed.config().effects;
  e.friction = friction;
  e.energy_ledger = true;  // every test here reads the energy channels
  ImpactSpec spec;
  spec.diameter = 8.0;
  spec.density_ratio = 2.0;
  spec.v0 = v0;
  spec.angle = angle;
  ImpactControl control;
  control.max_time = 25.0;
  World w = impact_world(bed.state(), bed.config().box, m, e, control);
  return run_impact(w, spec, control, {}, on_sample);
}

// An impact at v0 along `angle` (μ = 0.3), and how far the ball's centre
// moved in x from release to the end, unwrapped sample by sample (it moves
// far less than half the box between two).
struct ObliqueDrop {
  ImpactResult result;
  double dx = 0.0;
};
ObliqueDrop oblique_drop(double v0, double angle) {
  ObliqueDrop out;
  bool first = true;
  double x_prev = 0.0;
  out.result = drop(v0, 0.3, true, angle, [&](const World& world, double) {
    const Particles& p = world.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != Kind::Projectile) continue;
      if (!first) out.dx += world.config().box.wrap_dx(p.x[i] - x_prev);
      x_prev = p.x[i];
      first = false;
    }
  });
  return out;
}

// Everything the ledger counts at the end of a run: what the ball released.
double accounted_energy(const EnergySample& e) {
  return e.gg_normal + e.gg_tangential + e.bg_normal + e.bg_tangential + e.floor_dissipation + e.grain_potential +
         e.ball_kinetic + e.grain_kinetic_trans + e.grain_kinetic_rot + e.elastic_change + e.frozen_kinetic;
}

}  // namespace

TEST(Impact, LedgerClosesAndFrictionGrowsWithSpeed) {
  const ImpactResult r = drop(4.0, 0.3);
  ASSERT_TRUE(r.at_rest) << "did not come to rest within max_time";
  EXPECT_GT(r.depth, 0.5);
  EXPECT_LT(r.placement_overlap, 0.01);
  double worst = 0.0;
  for (const EnergySample& e : r.energy) worst = std::max(worst, std::fabs(e.residual));
  EXPECT_LT(worst, 0.01 * r.E0) << "closure residual over the run";
  // At rest, nearly everything is dissipated or lifted, not moving.
  const EnergySample& e = r.energy.back();
  EXPECT_LT((e.ball_kinetic + e.grain_kinetic_trans + e.grain_kinetic_rot) / r.E0, 0.01);
  EXPECT_GT(e.gg_tangential / r.E0, 0.1);  // grain friction is a main channel (paper: ~70%)
  // At release the energy is the ball's: kinetic ½ m v0² and potential m g (y0 − y_end).
  EXPECT_NEAR(r.energy.front().ball_kinetic, 0.5 * r.ball_mass * 16.0, 1e-9 * r.E0);
  EXPECT_GT(r.stopping_time, 0.0);
  EXPECT_GT(r.peak_deceleration, 0.0);
  // A slower ball brings less energy and the grains' friction takes less of
  // it in absolute terms (E0 differs by ~30 %, far above a drop's scatter).
  const ImpactResult slow = drop(3.0, 0.3);
  EXPECT_LT(slow.E0, r.E0);
  EXPECT_LT(slow.energy.back().gg_tangential, r.energy.back().gg_tangential);
}

TEST(Impact, DepthIsDeterministic) {
  const ImpactResult a = drop(3.0, 0.3), b = drop(3.0, 0.3);
  EXPECT_EQ(std::memcmp(&a.depth, &b.depth, sizeof a.depth), 0);
  EXPECT_EQ(a.track.size(), b.track.size());
  EXPECT_EQ(a.energy.back().gg_tangential, b.energy.back().gg_tangential);
}

// Friction off: every contact force lies along the line of centres, so no
// torque acts on anything. Every grain keeps the spin it had at release, bit
// for bit, and the ball (released without spin) never turns, through the
// whole impact, while the normal dashpots take the energy and the ledger
// closes within 1 % of E0.
TEST(Impact, FrictionOffNothingChangesItsSpin) {
  const World& bed = small_bed();
  Material m;
  m.grain.mu = 0.3;
  m.projectile = m.grain;
  Effects e = bed.config().effects;
  e.friction = false;
  e.energy_ledger = true;
  ImpactSpec spec;
  spec.diameter = 8.0;
  spec.density_ratio = 2.0;
  spec.v0 = 3.0;
  ImpactControl control;
  control.max_time = 25.0;
  World w = impact_world(bed.state(), bed.config().box, m, e, control);
  std::vector<double> omega0;  // by id, at the release (the first sample)
  std::size_t changed = 0, samples = 0, spinning_ball = 0;
  const ImpactResult r = run_impact(w, spec, control, {}, [&](const World& world, double) {
    const Particles& p = world.particles();
    if (samples++ == 0) {
      omega0.assign(p.size(), 0.0);
      for (std::size_t i = 0; i < p.size(); ++i) omega0[p.id[i]] = p.omega[i];
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      changed += p.omega[i] != omega0[p.id[i]];
      spinning_ball += p.kind[i] == Kind::Projectile && p.omega[i] != 0.0;
    }
  });
  EXPECT_EQ(spinning_ball, 0u) << "samples at which the ball spun";
  EXPECT_GT(samples, 10u);
  EXPECT_EQ(changed, 0u) << "particle-samples whose spin changed";
  EXPECT_GT(r.energy.back().gg_normal, 0.1 * r.E0);
  double worst = 0.0;
  for (const EnergySample& s : r.energy) worst = std::max(worst, std::fabs(s.residual));
  EXPECT_LT(worst, 0.01 * r.E0);
}

TEST(Impact, BallReleasedAtRestSinksToPositiveDepth) {
  const ImpactResult r = drop(0.0, 0.3);
  EXPECT_TRUE(r.at_rest);
  EXPECT_GT(r.depth, 0.0);
  EXPECT_NEAR(r.H, r.depth, 1e-12);  // no free-fall height
  EXPECT_LT(r.depth, 8.0);           // a shallow crater by its weight
}

TEST(Impact, FasterBallGoesDeeperAndRaisesARim) {
  const ImpactResult slow = drop(1.0, 0.3), fast = drop(6.0, 0.3);
  EXPECT_GT(fast.depth, slow.depth);
  EXPECT_GT(fast.crater.rim_height, 0.0);
  EXPECT_GT(fast.crater.width, 8.0);  // the rims stand outside the ball
}

TEST(Impact, RefusesAWorldOfAnotherTimeStep) {
  ImpactSpec spec;
  spec.diameter = 8.0;
  ImpactControl control;
  const World& bed = small_bed();
  World w = impact_world(bed.state(), bed.config().box, Material{}, Effects{}, control);
  EXPECT_EQ(w.dt(), control.step.dt);
  control.step.dt = 0.5 * w.dt();
  EXPECT_THROW(run_impact(w, spec, control), std::invalid_argument);
  EXPECT_EQ(w.particles().size(), bed.particles().size()) << "a refused world is left as it was";
}

// The largest overlap the run reports is the largest over every pair (found
// here by brute force over all particle pairs, minimum image in x) at every
// sample: the pair lists it is read from miss no contact. And run.skin
// reaches the world.
TEST(Impact, MaxOverlapIsTheLargestOfAllPairsOverEverySample) {
  const World& bed = small_bed();
  ImpactSpec spec;
  spec.diameter = 8.0;
  spec.density_ratio = 2.0;
  spec.v0 = 6.0;
  ImpactControl control;
  control.max_time = 1.0;  // the violent part: the ball's deepest overlaps come early
  control.step.skin = 0.15;
  World w = impact_world(bed.state(), bed.config().box, Material{}, Effects{}, control);
  EXPECT_EQ(w.config().step.skin, 0.15);
  double brute = 0.0;
  ContactClass brute_class = ContactClass::GrainGrain;
  const ImpactResult r = run_impact(w, spec, control, {}, [&](const World& world, double) {
    const Particles& p = world.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        if (is_immobile(p.kind[i]) && is_immobile(p.kind[j])) continue;  // never in contact: never listed
        const double dx = world.config().box.wrap_dx(p.x[i] - p.x[j]), dy = p.y[i] - p.y[j];
        const double overlap = p.radius[i] + p.radius[j] - std::sqrt(dx * dx + dy * dy);
        if (overlap > brute) brute = overlap, brute_class = contact_class(p.kind[i], p.kind[j]);
      }
  });
  EXPECT_GT(r.max_overlap, 0.0);
  EXPECT_NEAR(r.max_overlap, brute, 1e-12);
  EXPECT_EQ(r.max_overlap_class, brute_class);
  EXPECT_GE(r.max_overlap, r.placement_overlap - 1e-12) << "the release is a sample too";
  EXPECT_LT(r.max_overlap, 0.05) << "a stiff contact: overlaps stay a few hundredths of d_g";
}

// A ball released at v0 = 0 that never sinks faster than run.rest_speed still
// gets the time it stops, not the end of the run: "moving" is then half its
// own top speed. A ball that never moved down stops at once.
TEST(Impact, StoppingTimeOfASlowSinkingBallIsWhenItStops) {
  std::vector<TrackSample> track;
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.1 * k;  // ṡ = 0.1 sin(π t/3) for t < 3, then a small rocking about zero
    const double v = t < 3.0 ? 0.1 * std::sin(3.14159265358979 * t / 3.0) : -0.01 * std::sin(5.0 * t);
    track.push_back({t, 0.0, v, 0.0});
  }
  const double t_stop = stopping_time(track, 0.25);
  EXPECT_NEAR(t_stop, 3.0, 0.1 + 1e-9);  // the first sample with ṡ <= 0 after the rise
  EXPECT_LT(t_stop, track.back().t);
  std::vector<TrackSample> still(10, TrackSample{0.0, 0.0, 0.0, 0.0});
  for (std::size_t k = 0; k < still.size(); ++k) still[k].t = 0.1 * static_cast<double>(k);
  EXPECT_EQ(stopping_time(still, 0.25), 0.0);
}

// The release velocity of ImpactSpec::angle: v0 (sin θ, −cos θ), degrees
// from straight down, positive toward +x; where the ball starts does not
// depend on it (x_fraction, touching the surface).
TEST(Impact, ObliqueBallIsReleasedAlongItsAngle) {
  const World& bed = small_bed();
  ImpactSpec spec;
  spec.diameter = 8.0;
  spec.v0 = 3.0;
  const BallPlacement vertical = place_ball(bed, spec);
  EXPECT_EQ(vertical.vx, 0.0);
  EXPECT_EQ(vertical.vy, -3.0);
  for (double angle : {45.0, -30.0, 80.0}) {
    spec.angle = angle;
    const double theta = angle * 3.14159265358979323846 / 180.0;
    World w = bed;
    const BallPlacement ball = place_ball(w, spec);
    EXPECT_EQ(ball.x, vertical.x) << angle;
    EXPECT_EQ(ball.y, vertical.y) << angle;
    const std::size_t b = w.index_of(add_ball(w, ball));
    EXPECT_NEAR(w.particles().vx[b], 3.0 * std::sin(theta), 1e-12) << angle;
    EXPECT_NEAR(w.particles().vy[b], -3.0 * std::cos(theta), 1e-12) << angle;
    EXPECT_NEAR(std::hypot(w.particles().vx[b], w.particles().vy[b]), 3.0, 1e-12) << angle;
  }
}

// An oblique ball carries its horizontal momentum into the bed: at rest it
// has moved toward +x for θ = +45°, toward −x for −45°, and hardly at all
// straight down. Measured at v0 = 4 (D_b = 8, ρ_b/ρ_g = 2, μ = 0.3, this
// file's bed): dx = +6.81 at +45°, −7.89 at −45°, −0.45 at 0° [d_g]. The bed
// is not its own mirror image (it nudges even the vertical ball toward −x),
// so the two oblique runs are mirrors only to that: their magnitudes differ
// by 1.08 d_g, 15 % of their mean, asserted as at most 25 %; each is at least
// half a ball diameter, the vertical one under 1 d_g.
// The released energy counts v0 as the whole speed: the ball's kinetic
// energy at release is ½ m_b v0² at any angle, E0 − m_b g d is that too,
// and what the ledger finds at rest (dissipated, lifted, still moving)
// adds up to E0 within 1 %, as straight down.
TEST(Impact, ObliqueBallIsCarriedAlongAndBringsTheSameEnergy) {
  const double v0 = 4.0;
  const ObliqueDrop down = oblique_drop(v0, 0.0), right = oblique_drop(v0, 45.0), left = oblique_drop(v0, -45.0);
  for (const ObliqueDrop* d : {&down, &right, &left}) {
    const ImpactResult& r = d->result;
    ASSERT_TRUE(r.at_rest) << "did not come to rest within max_time";
    EXPECT_GT(r.depth, 0.5);
    const double kinetic0 = 0.5 * r.ball_mass * v0 * v0;
    EXPECT_NEAR(r.energy.front().ball_kinetic, kinetic0, 1e-12 * kinetic0);
    EXPECT_NEAR(r.E0 - r.ball_mass * r.depth, kinetic0, 1e-12 * r.E0);  // g = 1
    EXPECT_NEAR(r.H, r.depth + 0.5 * v0 * v0, 1e-12 * r.H);
    EXPECT_NEAR(accounted_energy(r.energy.back()), r.E0, 0.01 * r.E0);
  }
  EXPECT_NEAR(right.result.energy.front().ball_kinetic, down.result.energy.front().ball_kinetic,
              1e-12 * down.result.energy.front().ball_kinetic);
  EXPECT_GT(right.dx, 4.0) << "toward +x, by at least D_b/2";
  EXPECT_LT(left.dx, -4.0) << "toward -x, by at least D_b/2";
  const double mean = 0.5 * (right.dx - left.dx);
  EXPECT_LT(std::fabs(right.dx + left.dx), 0.25 * mean) << "mirror images, to the bed's asymmetry: " << right.dx
                                                         << " and " << left.dx;
  EXPECT_LT(std::fabs(down.dx), 1.0) << "straight down stays near where it landed";
}
