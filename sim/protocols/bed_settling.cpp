#include "sim/protocols/bed_settling.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "sim/protocols/ball_placement.hpp"
#include "sim/protocols/bed_preparation.hpp"

namespace crater::sim {

namespace {

constexpr double kSample = 0.05;  // time between looks at the grains [sqrt(d_g/g)]

// Where each free grain is, by stable id (the world reorders its particles).
std::vector<double> positions_by_id(const Particles& p, bool y) {
  std::vector<double> out(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) out[p.id[i]] = y ? p.y[i] : p.x[i];
  return out;
}

}  // namespace

double fastest_grain(const Particles& p) {
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Grain)
      worst = std::max(worst, std::hypot(p.vx[i], p.vy[i]) + std::fabs(p.omega[i]) * p.radius[i]);
  return worst;
}

void bring_to_rest(Particles& p) {
  std::fill(p.vx.begin(), p.vx.end(), 0.0);
  std::fill(p.vy.begin(), p.vy.end(), 0.0);
  std::fill(p.omega.begin(), p.omega.end(), 0.0);
}

double grain_potential(const Particles& p, double g) {
  double u = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Grain) u += p.mass[i] * g * p.y[i];
  return u;
}

double SettleRecord::creep_over(double duration) const {
  return probe_time > 0.0 ? std::fabs(probe_delta_potential) * duration / probe_time : 0.0;
}

SettleRecord settle_bed(World& w, const SettleProtocol& prot, const SettleObserver& observer) {
  SettleRecord rec;
  const double g = w.config().effects.gravity ? w.config().gravity : 0.0;
  bring_to_rest(w.particles());  // from rest, as the bed was stored
  rec.packing_before = measure_bed(w).packing_bulk;
  const std::vector<double> x0 = positions_by_id(w.particles(), false), y0 = positions_by_id(w.particles(), true);
  const double u0 = grain_potential(w.particles(), g);
  const std::uint64_t steps0 = w.steps();
  const auto per_sample = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(kSample / w.dt())));
  const auto window = static_cast<std::size_t>(std::ceil(prot.rest_time / kSample));
  std::deque<double> recent;  // the fastest grain at each of the last `window` samples
  double t = 0.0;
  const auto sample = [&] {
    w.run(per_sample);
    t += static_cast<double>(per_sample) * w.dt();
    return fastest_grain(w.particles());
  };
  if (prot.drag > 0.0 && prot.drag_time > 0.0) {
    w.set_viscous_damping(prot.drag);
    while (t + 1e-9 < prot.drag_time) {
      rec.peak_speed = std::max(rec.peak_speed, sample());
      if (observer && !observer(w, t)) {
        w.set_viscous_damping(0.0);
        rec.interrupted = true;
        return rec;
      }
    }
    w.set_viscous_damping(0.0);
  }
  const double t_free = t;
  while (t - t_free < prot.max_time) {
    const double v = sample();
    rec.peak_speed = std::max(rec.peak_speed, v);
    recent.push_back(v);
    if (recent.size() > window) recent.pop_front();
    if (observer && !observer(w, t)) {
      rec.interrupted = true;
      return rec;
    }
    if (t - t_free + 1e-9 >= prot.min_time && recent.size() == window &&
        *std::max_element(recent.begin(), recent.end()) < prot.rest_speed) {
      rec.at_rest = true;
      break;
    }
  }
  rec.time = t;
  const double u_rest = grain_potential(w.particles(), g);
  rec.delta_potential = u_rest - u0;
  // The probe: what the bed does on its own once it is at rest.
  const double t_rest = t;
  while (t - t_rest + 1e-9 < prot.probe_time) {
    rec.probe_max_speed = std::max(rec.probe_max_speed, sample());
    if (observer && !observer(w, t)) {
      rec.interrupted = true;
      return rec;
    }
  }
  rec.probe_time = t - t_rest;
  rec.probe_delta_potential = grain_potential(w.particles(), g) - u_rest;
  rec.steps = w.steps() - steps0;
  rec.packing_after = measure_bed(w).packing_bulk;
  rec.bed_density = bed_bulk_density(w);
  const Particles& p = w.particles();
  const Box& box = w.config().box;
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Grain) continue;
    const double d = std::hypot(box.wrap_dx(p.x[i] - x0[p.id[i]]), p.y[i] - y0[p.id[i]]);
    rec.max_displacement = std::max(rec.max_displacement, d);
    sum += d;
    ++n;
  }
  rec.mean_displacement = n > 0 ? sum / n : 0.0;
  return rec;
}

}  // namespace crater::sim
