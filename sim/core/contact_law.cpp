#include "sim/core/contact_law.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <utility>

namespace crater::sim {

namespace {
double damped_frequency_squared(const ContactLaw& law, double m_eff) {
  return law.kn / m_eff - 0.25 * law.gamma_n * law.gamma_n;
}
}  // namespace

double collision_time(const ContactLaw& law, double m_eff) {
  const double w2 = damped_frequency_squared(law, m_eff);
  if (w2 <= 0.0) return std::numbers::pi * std::sqrt(m_eff / law.kn);
  return std::numbers::pi / std::sqrt(w2);
}

double restitution_coefficient(const ContactLaw& law, double m_eff) {
  if (damped_frequency_squared(law, m_eff) <= 0.0) return 0.0;
  return std::exp(-0.5 * law.gamma_n * collision_time(law, m_eff));
}

double auto_time_step(const Material& material, double lightest_mass, double fraction) {
  const double m_eff = 0.5 * lightest_mass;
  double dt = fraction * std::min(collision_time(material.grain, m_eff), collision_time(material.projectile, m_eff));
  for (const ContactLaw* law : {&material.grain, &material.projectile})
    for (double gamma : {law->gamma_n, law->gamma_t})
      if (gamma > 0.0) dt = std::min(dt, kAutoDampingStep / gamma);
  return dt;
}

void check_time_step(const Material& material, double lightest_mass, double dt) {
  const double m_eff = 0.5 * lightest_mass;
  const double tc = std::min(collision_time(material.grain, m_eff),
                             collision_time(material.projectile, m_eff));
  const double limit = kMaxTimeStepFraction * tc;
  if (!(dt > 0.0) || dt > limit) {
    std::ostringstream msg;
    msg.precision(4);
    msg << "time step dt = " << dt << " is " << (dt > 0.0 ? "above the stable limit" : "not positive")
        << ": the collision time of the lightest contact (m_eff = " << m_eff << ") is t_c = " << tc
        << ", and dt must be in (0, " << limit << "] (" << kMaxTimeStepFraction << " t_c)";
    throw TimeStepError(msg.str());
  }
  for (const auto& [law, which] : {std::pair{&material.grain, "grain"}, std::pair{&material.projectile, "projectile"}})
    for (const auto& [gamma, name] : {std::pair{law->gamma_n, "gamma_n"}, std::pair{law->gamma_t, "gamma_t"}})
      if (gamma * dt > kMaxDampingStep) {
        std::ostringstream msg;
        msg.precision(4);
        msg << "time step dt = " << dt << " is above the dashpot's stable limit: the " << which << " law's "
            << name << " = " << gamma << " gives " << name << " dt = " << gamma * dt << ", more than "
            << kMaxDampingStep << "; lower dt to at most " << kMaxDampingStep / gamma << " or " << name
            << " to at most " << kMaxDampingStep / dt;
        throw TimeStepError(msg.str());
      }
}

void validate(const ContactLaw& law, const std::string& name) {
  auto fail = [&](const char* what) {
    throw std::invalid_argument(name + ": " + what);
  };
  if (!(law.kn > 0.0)) fail("kn must be > 0");
  if (!(law.kt >= 0.0)) fail("kt must be >= 0");
  if (!(law.gamma_n >= 0.0)) fail("gamma_n must be >= 0");
  if (!(law.gamma_t >= 0.0)) fail("gamma_t must be >= 0");
  if (!(law.mu >= 0.0)) fail("mu must be >= 0");
}

}  // namespace crater::sim
