#include "sim/protocols/bed_control.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/protocols/bed_settling.hpp"

namespace crater::sim {

double ControlResult::max_abs_delta_potential() const {
  double worst = 0.0;
  for (const ControlSample& s : samples) worst = std::max(worst, std::fabs(s.delta_potential));
  return worst;
}

double ControlResult::max_speed_after(double t) const {
  double worst = 0.0;
  for (const ControlSample& s : samples)
    if (s.t >= t) worst = std::max(worst, s.max_speed);
  return worst;
}

ControlResult run_control(World& w, const ImpactControl& control, const ImpactObserver& observer) {
  ControlResult out;
  bring_to_rest(w.particles());  // released from rest, as run_impact releases the bed
  w.reset_ledger();
  const bool ledger = w.config().effects.energy_ledger;
  const double g = w.config().effects.gravity ? w.config().gravity : 0.0;
  const double u0 = grain_potential(w.particles(), g);
  const double elastic0 = w.energy().elastic_total();
  const double t0 = w.time();
  const std::uint64_t steps0 = w.steps();
  const auto per_sample =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(control.sample_interval / control.step.dt)));
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  const auto record = [&] {
    const EnergyReport e = w.energy();
    out.samples.push_back({w.time() - t0, grain_potential(w.particles(), g) - u0,
                           e.kinetic_grain_translational + e.kinetic_grain_rotational,
                           ledger ? e.dissipated() : kNone, ledger ? e.elastic_total() - elastic0 : kNone,
                           ledger ? e.residual : kNone, fastest_grain(w.particles())});
  };
  record();
  constexpr int kObserveEvery = 20;
  while (w.time() - t0 + 1e-9 < control.max_time) {
    w.run(per_sample);
    record();
    if (observer && out.samples.size() % kObserveEvery == 0 && !observer(w, out.samples.back().t, 0.0, 0.0)) {
      out.interrupted = true;
      break;
    }
  }
  out.steps = w.steps() - steps0;
  return out;
}

}  // namespace crater::sim
