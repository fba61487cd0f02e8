#include "sim/core/health_check.hpp"

#include "sim/core/contact_walk.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>

namespace crater::sim {

namespace {

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Grain: return "grain";
    case Kind::Fixed: return "floor grain";
    case Kind::Projectile: return "ball";
    case Kind::Wall: return "wall grain";
  }
  return "particle";
}

// Messages are assembled in a stream: GCC 12 warns (-Wrestrict, a known
// false positive) on long chains of std::string operator+.
struct Text {
  std::ostringstream out;
  Text() { out << std::setprecision(9); }
  template <class T>
  Text& operator<<(const T& x) {
    out << x;
    return *this;
  }
  std::string str() const { return out.str(); }
};

struct Who {
  const Particles& p;
  std::uint32_t i;
};
std::ostream& operator<<(std::ostream& o, const Who& w) {
  return o << kind_name(w.p.kind[w.i]) << ' ' << w.i << " (id " << w.p.id[w.i] << ')';
}

struct Vec {
  double a, b;
};
std::ostream& operator<<(std::ostream& o, const Vec& v) { return o << '(' << v.a << ", " << v.b << ')'; }

bool finite_state(const Particles& p, std::size_t i) {
  return std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.vx[i]) && std::isfinite(p.vy[i]) &&
         std::isfinite(p.omega[i]) && std::isfinite(p.fx[i]) && std::isfinite(p.fy[i]) &&
         std::isfinite(p.torque[i]);
}

}  // namespace

const char* to_string(HealthFault fault) {
  switch (fault) {
    case HealthFault::NonFinite: return "non_finite";
    case HealthFault::Overlap: return "overlap";
    case HealthFault::BelowFloor: return "below_floor";
    case HealthFault::AboveCeiling: return "above_ceiling";
  }
  return "unknown";
}

std::optional<HealthProblem> find_health_problem(const Particles& p, const NeighbourList& lists, const Box& box,
                                                 const Material& material,
                                                 const HealthLimits& limits) {
  // The floor: the line of the fixed grains' centres (a free centre below it
  // has tunnelled through them) and the lowest fixed top (heights count from it).
  double floor_centre = INFINITY, floor_top = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!finite_state(p, i)) {
      const auto u = static_cast<std::uint32_t>(i);
      return HealthProblem{HealthFault::NonFinite, u, kNoParticle, 0.0,
                           (Text() << Who{p, u} << " has a non-finite state: position " << Vec{p.x[i], p.y[i]}
                                   << ", velocity " << Vec{p.vx[i], p.vy[i]} << ", spin " << p.omega[i] << ", force "
                                   << Vec{p.fx[i], p.fy[i]}
                                   << ". The step went unstable: lower run.dt (or preparation.dt) or stiffen the "
                                      "contact (material.kn)")
                               .str()};
    }
    if (p.kind[i] != Kind::Fixed) continue;
    floor_centre = std::min(floor_centre, p.y[i]);
    floor_top = std::min(floor_top, p.y[i] + p.radius[i]);
  }
  if (std::isfinite(floor_top)) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (is_immobile(p.kind[i])) continue;
      const double height = p.y[i] - floor_top;
      if (p.y[i] >= floor_centre && height <= limits.ceiling) continue;
      const auto u = static_cast<std::uint32_t>(i);
      if (p.y[i] < floor_centre)
        return HealthProblem{HealthFault::BelowFloor, u, kNoParticle, height,
                             (Text() << Who{p, u} << " at " << Vec{p.x[i], p.y[i]}
                                     << " has passed through the floor (its centre is " << floor_centre - p.y[i]
                                     << " d_g below the floor grains' centres): a contact too soft for the load "
                                        "(material.kn) or a step too large (run.dt)")
                                 .str()};
      return HealthProblem{HealthFault::AboveCeiling, u, kNoParticle, height,
                           (Text() << Who{p, u} << " at " << Vec{p.x[i], p.y[i]} << " is " << height
                                   << " d_g above the floor, past health.ceiling = " << limits.ceiling
                                   << ": the run has blown up (or raise health.ceiling if such a splash is real)")
                               .str()};
    }
  }
  // The deepest overlap relative to the smaller diameter of its pair.
  HealthProblem deepest{HealthFault::Overlap, kNoParticle, kNoParticle, 0.0, {}};
  for_each_contact(p, box, material, lists, [&](const ListedPair& c) {
    const double fraction = c.overlap / (2.0 * std::min(p.radius[c.i], p.radius[c.j]));
    if (fraction > deepest.value) deepest.index = c.i, deepest.other = c.j, deepest.value = fraction;
  });
  if (deepest.value <= limits.max_overlap) return std::nullopt;
  deepest.what = (Text() << Who{p, deepest.index} << " and " << Who{p, deepest.other} << " overlap by "
                          << deepest.value << " of the smaller diameter, past health.max_overlap = "
                          << limits.max_overlap
                          << ": the contact is too soft for the speeds of the run (raise material.kn) or the step "
                             "too large (lower run.dt)")
                     .str();
  return deepest;
}

std::string health_report(const HealthProblem& problem, const Particles& p, const NeighbourList& lists,
                          const Box& box, const Material& material, std::uint64_t step, double time) {
  Text s;
  s << "crater health check failed\nstep: " << step << "\ntime: " << time << "\nfault: " << to_string(problem.fault)
    << "\nwhat: " << problem.what << "\n";
  for (std::uint32_t i : {problem.index, problem.other}) {
    if (i == kNoParticle || i >= p.size()) continue;
    s << "\nparticle " << Who{p, i} << "\n  radius " << p.radius[i] << ", mass " << p.mass[i] << "\n  position "
      << Vec{p.x[i], p.y[i]} << ", initial x " << p.x_initial[i] << "\n  velocity " << Vec{p.vx[i], p.vy[i]}
      << ", spin " << p.omega[i] << "\n  force " << Vec{p.fx[i], p.fy[i]} << ", torque " << p.torque[i]
      << "\n  neighbours (listed pairs): partner, position, distance, overlap, tangential spring xi\n";
    for_each_listed_pair(p, box, material, lists, [&](const ListedPair& c) {
      if (c.i != i && c.j != i) return;
      const std::uint32_t j = c.i == i ? c.j : c.i;
      s << "    " << Who{p, j} << ", " << Vec{p.x[j], p.y[j]} << ", " << c.distance << ", ";
      if (c.touching())
        s << c.overlap << " (in contact)";
      else
        s << "-";
      s << ", " << c.xi << "\n";
    });
  }
  return s.str();
}

}  // namespace crater::sim
