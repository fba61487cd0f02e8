#pragma once
// Linear spring-dashpot normal force with a Cundall-Strack tangential spring
// (Schäfer et al. 1996; Cundall & Strack 1979), as used by Silbert et al.
// (2001) and Volfson et al. (2003), with the paper's notation:
//   F_n = k_n δ − γ_n m_eff v_n
//   F_t = −k_t ξ − γ_t m_eff v_t,   |F_t| ≤ μ |F_n|  (ξ truncated when sliding)
// m_eff = m_i m_j / (m_i + m_j); an immobile partner counts as infinitely heavy.
#include <stdexcept>
#include <string>

namespace crater::sim {

struct ContactLaw {
  double kn = 2.0e5;                // normal stiffness [m_g g / d_g]
  double kt = 2.0 / 7.0 * 2.0e5;    // tangential stiffness
  double gamma_n = 50.0;            // normal damping rate [sqrt(g/d_g)]
  double gamma_t = 0.0;             // tangential damping rate
  double mu = 0.5;                  // Coulomb friction coefficient
};

// Every default material parameter, so recipes and docs can name them.
struct Material {
  ContactLaw grain;       // grain–grain, grain–floor, grain–wall contacts
  ContactLaw projectile;  // projectile–anything contacts
};

// Collision time of one linear spring-dashpot contact of effective mass m_eff:
//   t_c = π / sqrt(k_n/m_eff − (γ_n/2)²).
// For an overdamped contact (no oscillation) it returns the undamped π sqrt(m_eff/k_n),
// which still bounds the integrator's stability.
double collision_time(const ContactLaw& law, double m_eff);

// Restitution coefficient of the same contact: e = exp(−γ_n t_c / 2).
double restitution_coefficient(const ContactLaw& law, double m_eff);

// The largest time step accepted, as a fraction of the shortest collision time.
// Velocity Verlet on a linear spring is stable up to ω dt < 2 (dt < 0.64 t_c);
// we ask for at least 10 steps per collision. The dashpot switches on mid-step,
// an O(dt/t_c) error: restitution and contact duration are resolved to 1% at
// dt ≤ t_c/50 (the usual choice) and to 3% at this limit
// (tests/sim/core/test_collision.cpp measures both).
inline constexpr double kMaxTimeStepFraction = 0.1;
// The dashpots are integrated explicitly too: a damping rate γ kicks a
// velocity by −γ v dt per step (at most: m_eff ≤ m), which must stay a small
// fraction of v. Refused above γ dt = 0.2 (for the defaults, γ_n = 50 at
// t_c/10, γ_n dt = 0.022).
inline constexpr double kMaxDampingStep = 0.2;

// The default time step of an impact (run.dt = "auto", run.dt_fraction), as a
// fraction of the same t_c: t_c/20. The one place it is set; the accuracy
// study (docs/accuracy.md) measured it.
inline constexpr double kDefaultTimeStepFraction = 0.05;
static_assert(kDefaultTimeStepFraction > 0.0 && kDefaultTimeStepFraction <= kMaxTimeStepFraction);

// run.dt = "auto" also keeps every dashpot's γ dt at or below this. The
// ledger books a dashpot to first order in γ dt: on the soft bed of
// HardCases.VerySoftContact (k_n = 2e3, γ_n = 50, γ_n dt = 0.11 at t_c/20)
// the closure residual is 1.4 % of E0, 0.72 % at half that step and 0.36 %
// at a quarter (tests/sim/protocols/test_hard_cases.cpp). The defaults' γ_n dt at t_c/20
// is 0.011, so the cap leaves them alone; it binds only for γ_n above
// ~250 at the default k_n, or for contacts much softer than the dashpot.
inline constexpr double kAutoDampingStep = 0.05;

// The step of run.dt = "auto": `fraction` of the shortest collision time
// (either law, m_eff = lightest_mass/2), lowered if need be so that no
// dashpot's γ dt exceeds kAutoDampingStep.
double auto_time_step(const Material& material, double lightest_mass, double fraction);

struct TimeStepError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws TimeStepError, naming dt, t_c and the limit, if dt is not positive or
// exceeds kMaxTimeStepFraction · t_c for the lightest contact (m_eff = m_min/2),
// or if γ dt exceeds kMaxDampingStep for either dashpot of either law.
void check_time_step(const Material& material, double lightest_mass, double dt);

// The law's validity (k_n > 0, k_t ≥ 0, γ ≥ 0, μ ≥ 0); throws std::invalid_argument.
void validate(const ContactLaw& law, const std::string& name);

}  // namespace crater::sim
