#pragma once
// One walk over the listed pairs for everything that inspects contacts (the
// bed's structure, health checks, the largest overlap, the renderer's force
// colouring and chains, the workbench's readouts): the three lists (grains,
// large particles, and the dormant pairs of frozen grains, which a walk over
// the stepped lists alone would miss), each pair with its geometry, spring,
// class and law. The force kernels do not use it: they sweep the lists in
// their own order for speed. Valid between steps (World::step rebuilds the
// lists before it evaluates forces).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "sim/core/box.hpp"
#include "sim/core/contact_law.hpp"
#include "sim/core/energy_ledger.hpp"
#include "sim/core/neighbour_list.hpp"
#include "sim/core/particles.hpp"
#include "sim/core/world.hpp"

namespace crater::sim {

struct ListedPair {
  std::uint32_t i = 0, j = 0;  // the row's particle and its partner
  double dx = 0.0, dy = 0.0;   // from i to j, across the periodic seam if shorter
  double distance = 0.0;
  double overlap = 0.0;        // r_i + r_j - distance: > 0 in contact
  double xi = 0.0;             // the pair's tangential spring
  ContactClass cls = ContactClass::GrainGrain;
  const ContactLaw* law = nullptr;  // the projectile's law for its pairs, the grains' for the rest

  bool touching() const { return overlap > 0.0; }
  double elastic_normal_force() const { return law->kn * overlap; }  // k_n delta, no dashpot
  double spring_force() const { return law->kt * std::abs(xi); }      // |k_t xi|, before the Coulomb cap
  // What a contact network shows as the tangential force (the VTK contacts, the
  // Python module's contacts): |k_t xi| capped at mu k_n delta.
  double capped_tangential_force() const { return std::min(spring_force(), law->mu * elastic_normal_force()); }
};

namespace detail {
// Visits the listed pairs; with `touching_only`, skips the pairs apart
// before taking a square root (a health check walks them every few steps).
template <bool touching_only, class F>
void walk_pairs(const Particles& p, const Box& box, const Material& material, const NeighbourList& lists, F&& f) {
  lists.for_each_pair([&](std::uint32_t i, std::uint32_t j, double xi) {
    if (i >= p.size() || j >= p.size()) return;
    const double dx = box.wrap_dx(p.x[j] - p.x[i]), dy = p.y[j] - p.y[i];
    const double reach = p.radius[i] + p.radius[j];
    const double d2 = dx * dx + dy * dy;
    if (touching_only && d2 >= reach * reach) return;
    ListedPair c;
    c.i = i;
    c.j = j;
    c.dx = dx;
    c.dy = dy;
    c.distance = std::sqrt(d2);
    c.overlap = reach - c.distance;
    c.xi = xi;
    c.cls = contact_class(p.kind[i], p.kind[j]);
    const bool ball = p.kind[i] == Kind::Projectile || p.kind[j] == Kind::Projectile;
    c.law = ball ? &material.projectile : &material.grain;
    f(static_cast<const ListedPair&>(c));
  });
}
}  // namespace detail

// Calls f(const ListedPair&) for every listed pair, in contact or not.
template <class F>
void for_each_listed_pair(const Particles& p, const Box& box, const Material& material, const NeighbourList& lists,
                          F&& f) {
  detail::walk_pairs<false>(p, box, material, lists, std::forward<F>(f));
}

// Calls f(const ListedPair&) for every listed pair in contact (overlap > 0).
template <class F>
void for_each_contact(const Particles& p, const Box& box, const Material& material, const NeighbourList& lists,
                      F&& f) {
  detail::walk_pairs<true>(p, box, material, lists, std::forward<F>(f));
}

template <class F>
void for_each_contact(const World& world, F&& f) {
  for_each_contact(world.particles(), world.config().box, world.config().material, world.neighbours(),
                   std::forward<F>(f));
}

template <class F>
void for_each_listed_pair(const World& world, F&& f) {
  for_each_listed_pair(world.particles(), world.config().box, world.config().material, world.neighbours(),
                       std::forward<F>(f));
}

}  // namespace crater::sim
