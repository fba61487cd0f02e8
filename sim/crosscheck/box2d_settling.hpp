#pragma once
// The Box2D cross-check of projectile settling: the same ball released on
// the same bed, simulated by a rigid-body engine with an iterative contact
// solver (Box2D 2.4: sequential impulses on velocities, then non-linear
// Gauss-Seidel on positions, symplectic Euler, float32) instead of crater's
// soft springs and explicit velocity Verlet. This is the only code of crater
// that includes Box2D (target crater_box2d); this header does not.
//
// The scene, from a bed's particles (kinds, radii, masses) and crater's
// BallPlacement (place_ball):
// - Units: crater's own, 1 d_g = 1 m, 1 sqrt(d_g/g) = 1 s, so gravity is
//   1 m/s² and a grain ~1 m, inside Box2D's 0.1–10 m (a ball of D_b = 10–30
//   is 10–30 m: larger, but a circle has no size-dependent tolerance of its
//   own beyond the 0.005 m linear slop, which stays small). Box2D works in
//   float32, so its origin is put at the ball's release centre: the ball's
//   coordinates stay small and s = −Y exactly.
// - Every free grain a dynamic circle of its radius and density m/(π r²) (its
//   mass to float rounding; a circle's inertia is ½ m r², crater's too);
//   fixed floor grains static circles; the ball a dynamic circle with its
//   radius and density, moving at place_ball's (vx, vy), of speed v0; the
//   bed at rest (velocities zero, as run_impact sets them).
// - Friction: Box2D mixes sqrt(μ1 μ2); a contact listener sets every
//   contact's friction to crater's law instead (μ_grain between grains and
//   with the floor, μ_ball for every contact of the ball). Restitution 0.
// - Sides: Box2D has no periodic boundary. The grains (free and fixed)
//   within `edge_copy_width` of either side are copied as static circles
//   shifted by ± the box width, so a grain at the edge leans on the images of
//   its periodic neighbours (frozen at their start positions), and two tall
//   static walls beyond the copies keep splashed grains in. The ball is
//   dropped in the middle of the box, far from both.
#include <cstdint>
#include <functional>
#include <vector>

#include "sim/core/box.hpp"
#include "sim/core/particles.hpp"
#include "sim/protocols/ball_placement.hpp"
#include "sim/protocols/impact.hpp"

namespace crater::sim::crosscheck {

struct Box2dSettings {
  // Box2D steps per time unit sqrt(d_g/g): 512, h = 2^-9, about 8.5 sub-steps
  // of a 60 Hz frame. Box2D's guidance for stacking is a small step and more
  // iterations: a dense pile ~100 grains deep carries its weight through
  // long force chains that a few Gauss-Seidel sweeps resolve only partly. A
  // power of two makes the free fall exact in float32 (with g = 1 and v0 a
  // multiple of 2^-9 every velocity is a multiple of 2^-9 and every position
  // of 2^-18, within float's 24 bits for |s| < 32).
  double steps_per_time = 512.0;
  int velocity_iterations = 10;  // Box2D's default 8
  int position_iterations = 4;   // Box2D's default 3
  // Sleeping islands skip bodies at rest: off, so every grain is integrated
  // throughout as in crater (and the run does not depend on the sleep timers).
  bool allow_sleep = false;
  double edge_copy_width = 2.0;  // [d_g] the static periodic images of each side
};

struct Box2dDrop {
  BallPlacement ball;     // place_ball on the bed: centre, radius, density, velocity
  double mu_grain = 0.5;  // grain–grain and grain–floor friction
  double mu_ball = 0.5;   // ball–grain and ball–floor friction
  double gravity = 1.0;   // [g]
};

struct Box2dResult {
  bool interrupted = false;
  bool at_rest = false;          // false: stopped at max_time
  std::vector<TrackSample> track;  // s from the release level (the ball's lowest point at release), ṡ, s̈ (from ṡ)
  double depth = 0.0;            // s at the end [d_g]
  double stopping_time = 0.0;    // sim::stopping_time(track, rest_speed), as crater's
  double final_angle = 0.0;      // the ball's rotation at the end [rad], counter-clockwise positive
  double first_contact_time = -1.0;  // the ball's first touch of anything; −1: never
  double duration = 0.0;         // simulated time [sqrt(d_g/g)]
  std::uint64_t steps = 0;       // b2World::Step calls
  std::size_t dynamic_bodies = 0, static_bodies = 0;
  double wall_seconds = 0.0;
};

// Called every sample with t, s, ṡ; return false to stop (interrupted).
using Box2dObserver = std::function<bool(double t, double s, double s_dot)>;

// Runs the drop to rest by crater's own test (control.rest_speed,
// rest_time, creep_distance, max_time; a row every control.sample_interval,
// rounded to whole Box2D steps). `bed` must hold no ball and no wall grains
// (std::invalid_argument otherwise). Deterministic: the same input gives the
// same result bit for bit.
Box2dResult run_box2d_settling(const Particles& bed, const Box& box, const Box2dDrop& drop,
                               const ImpactControl& control, const Box2dSettings& settings = {},
                               const Box2dObserver& observer = {});

}  // namespace crater::sim::crosscheck
