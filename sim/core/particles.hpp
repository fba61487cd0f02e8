#pragma once
// Particle state in structure-of-arrays form. Units: grain diameter d_g,
// grain mass m_g, gravity g (so time is sqrt(d_g/g)).
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

namespace crater::sim {

enum class Kind : std::uint8_t {
  Grain = 0,       // free bed grain
  Fixed = 1,       // immobile grain (the floor)
  Projectile = 2,  // the impacting disk
  Wall = 3,        // grain glued to a kinematically driven rigid wall
};
inline constexpr int kNumKinds = 4;

// Areal density of a bed grain: a disk of diameter 1 has mass 1.
inline constexpr double kGrainDensity = 4.0 / std::numbers::pi;

// A kind is immobile when forces do not move it: its inverse mass is zero and
// its velocity is prescribed (zero for the floor, the drive for a wall).
constexpr bool is_immobile(Kind k) { return k == Kind::Fixed || k == Kind::Wall; }

struct Particles {
  // Kinematics.
  std::vector<double> x, y, vx, vy, theta, omega;
  // Force and torque of the current step (gravity included).
  std::vector<double> fx, fy, torque;
  // Shape and inertia. Immobile particles keep their physical mass (the
  // contact law's effective mass needs it) but have zero inverse mass/inertia.
  std::vector<double> radius, mass, inv_mass, inertia, inv_inertia;
  std::vector<Kind> kind;
  // Horizontal position at creation: the Fig. 1 band colouring reads it.
  std::vector<double> x_initial;
  // Stable identity: survives spatial reordering.
  std::vector<std::uint32_t> id;

  std::size_t size() const { return x.size(); }

  // Adds a disk of areal density `density` (grain units; kGrainDensity for a
  // bed grain) and returns its index.
  std::size_t add(Kind k, double px, double py, double r, double density = kGrainDensity);

  // Reorders every array so that new index n holds old index order[n].
  void permute(const std::vector<std::uint32_t>& order);
  // Keeps only the listed indices, in that order (ids are left as they were).
  void select(const std::vector<std::uint32_t>& order);

  void reserve(std::size_t n);
  // Bytes its arrays hold (their capacity).
  std::size_t bytes() const;
};

}  // namespace crater::sim
