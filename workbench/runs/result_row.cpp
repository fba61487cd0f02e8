#include "workbench/runs/result_row.hpp"

#include <fmt/format.h>

#include <cmath>

namespace crater::runs {

std::string result_header() {
  return "diameter,density_ratio,v0,mu,ball_mu,gamma_n,restitution,x_fraction,depth,H,scaled_energy,E0,at_rest,stopping_time,"
         "peak_deceleration,penetration_deceleration,penetration_fit_r2,deceleration_cv,D_gg_t,D_gg_n,dU_g,D_bg,"
         "D_floor,K_final,residual,steps,simulated_time,wall_seconds";
}

std::string result_row(const recipe::Recipe& r, const sim::ImpactResult& res, double wall_seconds, bool energy) {
  const sim::EnergySample& e = res.energy.back();
  const double E0 = res.E0;
  const sim::ImpactSpec& b = r.impact;
  // Fig. 4's abscissa: the scaled energy of Uehara et al., (ρ_b/ρ_g)^{3/2} D_b² H.
  const double scaled_energy = std::pow(b.density_ratio, 1.5) * b.diameter * b.diameter * res.H;
  const std::string shares =
      energy ? fmt::format("{},{},{},{},{},{},{}", e.gg_tangential / E0, e.gg_normal / E0, e.grain_potential / E0,
                           (e.bg_normal + e.bg_tangential) / E0, e.floor_dissipation / E0,
                           (e.ball_kinetic + e.grain_kinetic_trans + e.grain_kinetic_rot) / E0, e.residual / E0)
             : std::string(",,,,,,");
  // The grains' restitution at their lightest pair's contact, what γ_n sets (with k_n).
  const double restitution = sim::restitution_coefficient(r.material.grain, 0.5 * recipe::lightest_grain_mass(r));
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{:.1f}", b.diameter,
                     b.density_ratio, b.v0, r.material.grain.mu, r.material.projectile.mu, r.material.grain.gamma_n,
                     restitution, b.x_fraction, res.depth, res.H,
                     scaled_energy, E0, res.at_rest ? 1 : 0, res.stopping_time, res.peak_deceleration,
                     res.penetration_deceleration, res.penetration_fit_r2, res.deceleration_cv, shares, res.steps,
                     res.duration, wall_seconds);
}

}  // namespace crater::runs
