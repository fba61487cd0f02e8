#include "sim/core/energy_ledger.hpp"

#include <numeric>

namespace crater::sim {

const char* to_string(ContactClass c) {
  switch (c) {
    case ContactClass::GrainGrain: return "grain_grain";
    case ContactClass::ProjectileGrain: return "projectile_grain";
    case ContactClass::GrainFloor: return "grain_floor";
    case ContactClass::GrainWall: return "grain_wall";
    case ContactClass::ProjectileBoundary: return "projectile_boundary";
  }
  return "unknown";
}

namespace {
double sum(const PerClass& a) { return std::accumulate(a.begin(), a.end(), 0.0); }
}  // namespace

double EnergyReport::kinetic() const {
  return kinetic_grain_translational + kinetic_grain_rotational +
         kinetic_projectile_translational + kinetic_projectile_rotational;
}
double EnergyReport::elastic_total() const { return sum(elastic); }
double EnergyReport::dissipated() const {
  return sum(normal_dissipation) + sum(tangential_dissipation);
}

EnergyLedger::Snapshot EnergyLedger::measure(const Particles& p, double gx, double gy,
                                             const LedgerSums& sums, EnergyReport* r) {
  Snapshot s;
  EnergyReport local;
  EnergyReport& out = r ? *r : local;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.inv_mass[i] == 0.0) continue;  // immobile: prescribed motion, outside the system
    const double kt = 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
    const double kr = 0.5 * p.inertia[i] * p.omega[i] * p.omega[i];
    const double u = -p.mass[i] * (gx * p.x[i] + gy * p.y[i]);
    if (p.kind[i] == Kind::Projectile) {
      out.kinetic_projectile_translational += kt;
      out.kinetic_projectile_rotational += kr;
      s.potential_projectile += u;
    } else {
      out.kinetic_grain_translational += kt;
      out.kinetic_grain_rotational += kr;
      s.potential_grain += u;
    }
  }
  s.kinetic = out.kinetic();
  s.elastic = sum(sums.elastic);
  return s;
}

void EnergyLedger::reset(const Particles& p, double gx, double gy) {
  const PerClass elastic = sums_.elastic;
  sums_ = LedgerSums{};
  sums_.elastic = elastic;
  reference_ = measure(p, gx, gy, sums_, nullptr);
  started_ = true;
}

EnergyReport EnergyLedger::report(const Particles& p, double gx, double gy) const {
  EnergyReport r;
  const Snapshot now = measure(p, gx, gy, sums_, &r);
  r.delta_potential_grain = now.potential_grain - reference_.potential_grain;
  r.delta_potential_projectile = now.potential_projectile - reference_.potential_projectile;
  r.elastic = sums_.elastic;
  r.normal_dissipation = sums_.normal_dissipation;
  r.tangential_dissipation = sums_.tangential_dissipation;
  r.boundary_work = sums_.boundary_work;
  r.external_work = sums_.external_work;
  r.drag_dissipation = sums_.drag_dissipation;
  r.frozen_kinetic = sums_.frozen_kinetic;
  const double before = reference_.kinetic + reference_.potential_grain +
                        reference_.potential_projectile + reference_.elastic;
  const double after = now.kinetic + now.potential_grain + now.potential_projectile + now.elastic;
  r.residual = after + r.dissipated() + r.drag_dissipation + r.frozen_kinetic - r.boundary_work - r.external_work - before;
  return r;
}

}  // namespace crater::sim
