#pragma once
// Bit-for-bit equality, for the determinism tests (threads, vector units,
// resumed runs, frozen grains): == would call -0.0 and 0.0 equal and a NaN
// unequal to itself, and a rounding difference is exactly what they look for.
#include <cstring>
#include <vector>

#include "sim/core/world.hpp"

namespace crater::test {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Two evolving states, bit for bit: positions, velocities, spins and angles,
// forces, ids (so the particle order), springs, the clock.
inline bool same_state(const sim::WorldState& a, const sim::WorldState& b) {
  const sim::Particles &p = a.particles, &q = b.particles;
  return same_bits(p.x, q.x) && same_bits(p.y, q.y) && same_bits(p.vx, q.vx) && same_bits(p.vy, q.vy) &&
         same_bits(p.omega, q.omega) && same_bits(p.theta, q.theta) && same_bits(p.fx, q.fx) &&
         same_bits(p.id, q.id) && same_bits(a.springs, b.springs) && a.steps == b.steps && same_bits(a.time, b.time);
}

}  // namespace crater::test
