#pragma once
// The ball-free control of a strike: the strike's bed under the strike's law,
// released the way run_impact releases it (at rest, ledger reset), for the
// strike's duration, with no ball. Whatever the bed does here it also does
// under the ball, so its ΔU_g and dissipation are the floor below which an
// impact's channels are the bed's and not the ball's.
#include <cstdint>
#include <functional>
#include <vector>

#include "sim/core/world.hpp"
#include "sim/protocols/impact.hpp"

namespace crater::sim {

struct ControlSample {
  double t;                // since release [sqrt(d_g/g)]
  double delta_potential;  // ΔU_g of the free grains [m_g g d_g]
  double grain_kinetic;    // K_g, translational + rotational [m_g g d_g]
  double dissipated;       // every dissipation channel of the ledger (NaN without it) [m_g g d_g]
  double elastic_change;   // stored elastic energy − at release (NaN without the ledger)
  double residual;         // the ledger's closure residual (NaN without it)
  double max_speed;        // the fastest free grain, |v| + |ω| r [sqrt(g d_g)]
};

struct ControlResult {
  bool interrupted = false;
  std::uint64_t steps = 0;
  std::vector<ControlSample> samples;  // every control.sample_interval, from t = 0
  // The largest |ΔU_g| over the run, and the fastest grain after the first
  // time unit (the release's own jolt excluded).
  double max_abs_delta_potential() const;
  double max_speed_after(double t) const;
};

// Runs `world` (a settled bed in impact_world_config, no ball) for
// control.max_time, sampling every control.sample_interval. The observer is
// called as run_impact calls it (s and ṡ are 0); return false to stop.
ControlResult run_control(World& world, const ImpactControl& control, const ImpactObserver& observer = {});

}  // namespace crater::sim
