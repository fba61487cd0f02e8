#pragma once
// The energy ledger (the channels of the paper's Fig. 2): cumulative dissipation
// per channel and contact class, stored elastic energy, kinetic and
// gravitational energies, and the closure residual
//   residual = [K + U + E_elastic + D_contacts + D_drag + K_frozen − W_boundary − W_external] − [same at reset],
// which is zero up to integration error.
#include <array>
#include <cstdint>

#include "sim/core/particles.hpp"

namespace crater::sim {

enum class ContactClass : std::uint8_t {
  GrainGrain = 0,
  ProjectileGrain = 1,
  GrainFloor = 2,          // grain against a fixed grain
  GrainWall = 3,           // grain against a driven wall grain
  ProjectileBoundary = 4,  // projectile against a fixed or wall grain
};
inline constexpr int kNumContactClasses = 5;
const char* to_string(ContactClass c);

// Contact class of a pair of kinds (immobile–immobile pairs are never formed).
constexpr ContactClass contact_class(Kind a, Kind b) {
  const bool pa = a == Kind::Projectile, pb = b == Kind::Projectile;
  if (pa || pb) {
    const Kind other = pa ? b : a;
    return is_immobile(other) ? ContactClass::ProjectileBoundary : ContactClass::ProjectileGrain;
  }
  if (a == Kind::Wall || b == Kind::Wall) return ContactClass::GrainWall;
  if (a == Kind::Fixed || b == Kind::Fixed) return ContactClass::GrainFloor;
  return ContactClass::GrainGrain;
}

using PerClass = std::array<double, kNumContactClasses>;

// What the force kernel adds to on a ledger step.
struct LedgerSums {
  PerClass normal_dissipation{};      // work of the normal dashpot, Σ γ_n m_eff v_n² dt (1 − γ_n dt/2)
  PerClass tangential_dissipation{};  // tangential work minus Δ(½ k_t ξ²): Coulomb sliding + γ_t
  PerClass elastic{};                 // ½ k_n δ² + ½ k_t ξ² of the last force evaluation
  double boundary_work = 0.0;         // work done on the grains by driven walls
  double external_work = 0.0;         // work done by a hand holding a particle (World::set_pull)
  double drag_dissipation = 0.0;      // removed by background viscous drag (bed preparation)
  double frozen_kinetic = 0.0;        // kinetic energy of grains set to rest as they froze
};

// One reading of every channel.
struct EnergyReport {
  double kinetic_grain_translational = 0, kinetic_grain_rotational = 0;
  double kinetic_projectile_translational = 0, kinetic_projectile_rotational = 0;
  double delta_potential_grain = 0, delta_potential_projectile = 0;  // since reset
  PerClass elastic{}, normal_dissipation{}, tangential_dissipation{};
  double boundary_work = 0;
  double external_work = 0;
  double drag_dissipation = 0;
  double frozen_kinetic = 0;
  double residual = 0;

  double kinetic() const;
  double elastic_total() const;
  double dissipated() const;
};

class EnergyLedger {
 public:
  // Everything the ledger carries from step to step: its sums and the
  // reference the residual is measured from (what a checkpoint stores).
  struct State {
    LedgerSums sums;
    double reference_kinetic = 0, reference_potential_grain = 0, reference_potential_projectile = 0,
           reference_elastic = 0;
    bool started = false;
  };

  LedgerSums& sums() { return sums_; }
  const LedgerSums& sums() const { return sums_; }
  State state() const {
    return {sums_, reference_.kinetic, reference_.potential_grain, reference_.potential_projectile,
            reference_.elastic, started_};
  }
  void restore(const State& s) {
    sums_ = s.sums;
    reference_ = {s.reference_kinetic, s.reference_potential_grain, s.reference_potential_projectile,
                  s.reference_elastic};
    started_ = s.started;
  }

  // Zeroes the cumulative channels and takes the current state as reference.
  void reset(const Particles& p, double gx, double gy);
  EnergyReport report(const Particles& p, double gx, double gy) const;
  bool started() const { return started_; }

 private:
  struct Snapshot {
    double kinetic = 0, potential_grain = 0, potential_projectile = 0, elastic = 0;
  };
  static Snapshot measure(const Particles& p, double gx, double gy, const LedgerSums& sums,
                          EnergyReport* report);
  LedgerSums sums_;
  Snapshot reference_;
  bool started_ = false;
};

}  // namespace crater::sim
