#include "sim/protocols/ball_placement.hpp"

#include <cmath>
#include <numbers>

#include "sim/protocols/bed_preparation.hpp"
#include "sim/protocols/surface.hpp"

namespace crater::sim {

namespace {

// Mean mass per area of the free grains; exactly kGrainDensity when they all
// have it (so crater's own beds keep ρ_g = packing × 4/π to the last bit).
double grain_density(const Particles& p) {
  double mass = 0.0, area = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Grain) continue;
    mass += p.mass[i];
    area += std::numbers::pi * p.radius[i] * p.radius[i];
  }
  if (!(area > 0.0)) return kGrainDensity;
  const double density = mass / area;
  return std::fabs(density / kGrainDensity - 1.0) < 1e-12 ? kGrainDensity : density;
}

}  // namespace

double touching_height(const World& world, double x, double R) {
  const Particles& p = world.particles();
  double y = -HUGE_VAL;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == Kind::Projectile) continue;
    const double dx = world.config().box.wrap_dx(p.x[i] - x);
    const double reach = R + p.radius[i];
    if (std::fabs(dx) < reach) y = std::max(y, p.y[i] + std::sqrt(reach * reach - dx * dx));
  }
  return y;
}

double bed_bulk_density(const World& bed) { return measure_bed(bed).packing_bulk * grain_density(bed.particles()); }

BallPlacement place_ball(const World& bed, const ImpactSpec& spec) {
  const Box& box = bed.config().box;
  BallPlacement b;
  b.radius = 0.5 * spec.diameter;
  b.x = box.x_min + spec.x_fraction * box.width;
  const double theta = spec.angle * std::numbers::pi / 180.0;
  b.vx = spec.v0 * std::sin(theta);
  b.vy = -spec.v0 * std::cos(theta);
  b.bed_density = bed_bulk_density(bed);
  b.density = spec.density_ratio * b.bed_density;
  // Unperturbed surface: columns farther than 3/4 D_b from the ball.
  const SurfaceProfile profile = surface_profile(bed.particles(), box);
  SurfaceStats far = surface_stats(profile, box, [&](double x) {
    return std::fabs(box.wrap_dx(x - b.x)) > 0.75 * spec.diameter;
  });
  if (far.columns < 5) far = surface_stats(profile, box);
  b.surface = far.mean;
  b.y = touching_height(bed, b.x, b.radius);
  return b;
}

std::uint32_t add_ball(World& world, const BallPlacement& ball) {
  const auto id = world.particles().id[world.add(Kind::Projectile, ball.x, ball.y, ball.radius, ball.density)];
  Particles& p = world.particles();
  const std::size_t i = world.index_of(id);
  p.vx[i] = ball.vx;
  p.vy[i] = ball.vy;
  return id;
}

}  // namespace crater::sim
