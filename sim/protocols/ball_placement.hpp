#pragma once
// Where and how an impact's ball starts (the paper's §2): its lowest point on
// the local free surface, touching the highest grain under it, the bed at
// rest, moving at speed v0 in the direction `angle` from straight down, its
// density ρ_b = (ρ_b/ρ_g) ρ_g with ρ_g the bed's bulk density. One function
// decides it, so run_impact and the LAMMPS export (which writes the same
// scene for another engine) place the very same ball.
#include <cstdint>

#include "sim/core/world.hpp"

namespace crater::sim {

struct ImpactSpec {
  double diameter = 10.0;       // D_b [d_g]
  double density_ratio = 2.0;   // ρ_b/ρ_g with ρ_g the bed's bulk density (packing × grain density)
  double x_fraction = 0.5;      // horizontal position as a fraction of the box width
  double v0 = 0.0;              // speed at release [sqrt(g d_g)]
  // Direction of the release velocity from straight down, positive toward +x
  // [degrees]: v = v0 (sin angle, −cos angle). 0 is the paper's vertical drop.
  double angle = 0.0;
};

struct BallPlacement {
  double x = 0.0, y = 0.0;     // centre at release [d_g]
  double radius = 0.0;         // D_b / 2
  double density = 0.0;        // areal density ρ_b [m_g/d_g²]
  double vx = 0.0, vy = 0.0;   // velocity at release, of magnitude ImpactSpec::v0 [sqrt(g d_g)]
  double bed_density = 0.0;    // ρ_g [m_g/d_g²]
  double surface = 0.0;        // unperturbed mean free surface, away from the ball (the crater's rims rise from it) [d_g]
  // The one reference of s(t), d, H and E0: the ball's lowest point at
  // release, where it touches the bed's local surface. s = release_level() −
  // (y − R), so H = d + v0²/2g is exactly the ball's drop and E0 = m_b g H
  // the energy the ledger sees released. The depth is vertical whatever the
  // angle; v0 is the whole speed, so ½ m_b v0² is the whole kinetic energy.
  // (The mean surface lies a fraction of a grain lower: 0.23 d_g on the
  // paper's bed.)
  double release_level() const { return y - radius; }
};

// Height of the centre of a disk of radius R at horizontal position x that
// just touches the grains below it.
double touching_height(const World& world, double x, double R);

// The bed's bulk density ρ_g: its bulk packing fraction (measure_bed) times
// the grains' areal density, which is 4/π for every bed crater prepares and
// the grains' own mean mass per area for an imported one.
double bed_bulk_density(const World& bed);

// The ball `spec` asks for, on `bed` (positions only: velocities play no part).
BallPlacement place_ball(const World& bed, const ImpactSpec& spec);

// Adds the ball to the world, moving at (vx, vy); returns its stable id.
std::uint32_t add_ball(World& world, const BallPlacement& ball);

}  // namespace crater::sim
