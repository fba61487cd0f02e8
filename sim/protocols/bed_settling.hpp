#pragma once
// A bed at rest under the strike's law. A bed prepared with one contact law
// and struck with another is not at rest under the second: the paper's bed,
// compacted at μ = 0.5 and struck at μ = 0.3, has springs the lower cap cannot
// hold, and it creeps by itself while the ball penetrates. So before a
// release the bed runs free (gravity, no ball, no drag) under the strike's
// material until no grain moves, and then a little longer (the probe) to
// measure what it still does on its own: its potential energy and its
// fastest grain. What it lost there, spread over a strike's duration, is the
// floor below which an impact's ΔU_g is the bed's and not the ball's.
#include <cstdint>
#include <functional>

#include "sim/core/world.hpp"

namespace crater::sim {

struct SettleProtocol {
  // First a background drag (booked nowhere: no ledger runs here) takes out
  // the ringing of a bed that gives way, as the preparation's relaxation
  // does; it changes no static balance, which the law alone sets. Then free.
  double drag = 2.0;         // drag rate [sqrt(g/d_g)]; 0: none
  double drag_time = 3.0;    // [sqrt(d_g/g)]
  double min_time = 2.0;     // free, at least this long: a bed at rest at once may still give way [sqrt(d_g/g)]
  double rest_speed = 0.01;  // at rest: no free grain faster than this over rest_time [sqrt(g d_g)]
  double rest_time = 1.0;    // [sqrt(d_g/g)]
  double max_time = 60.0;    // give up (and say so) after [sqrt(d_g/g)]
  double probe_time = 5.0;   // after rest: the free run that measures the bed's own creep [sqrt(d_g/g)]
};

struct SettleRecord {
  bool at_rest = false;            // rest reached before max_time
  double time = 0.0;               // simulated time to rest, drag included, probe not [sqrt(d_g/g)]
  std::uint64_t steps = 0;         // steps, the probe included
  double max_displacement = 0.0;   // largest grain displacement, start to end of the probe [d_g]
  double mean_displacement = 0.0;  // mean over the free grains [d_g]
  double delta_potential = 0.0;    // ΔU_g of the free grains over the settling [m_g g d_g]
  double peak_speed = 0.0;         // fastest free grain at any sample of the settling [sqrt(g d_g)]
  double packing_before = 0.0, packing_after = 0.0;  // bulk packing fraction (measure_bed)
  double bed_density = 0.0;        // ρ_g of the settled bed (bed_bulk_density) [m_g/d_g²]
  // The probe: ΔU_g over probe_time after rest, and the fastest grain in it.
  double probe_time = 0.0;
  double probe_delta_potential = 0.0;  // [m_g g d_g]
  double probe_max_speed = 0.0;        // [sqrt(g d_g)]
  bool interrupted = false;
  // |probe ΔU_g| scaled to a run of `duration`: the creep a strike that long
  // would see from the bed alone, if it went on at the probe's rate.
  double creep_over(double duration) const;
};

// Called every sample with the settling time so far; return false to stop.
using SettleObserver = std::function<bool(const World& world, double t)>;

// Runs `world` (a bed under the strike's material, time step and effects;
// no ball) from rest under the drag, then free until its grains are at rest
// by the protocol, then for the probe, and measures all of it. The world is
// left in the settled state.
SettleRecord settle_bed(World& world, const SettleProtocol& protocol, const SettleObserver& observer = {});

// The fastest free grain's speed |v| + |ω| r [sqrt(g d_g)], and the free
// grains' potential energy Σ m g y [m_g g d_g]: what settling and the
// ball-free control watch.
double fastest_grain(const Particles& p);
// Every particle at rest (v = ω = 0): how a stored bed is released, by the
// settling, the impact and the control alike.
void bring_to_rest(Particles& p);
double grain_potential(const Particles& p, double g);

}  // namespace crater::sim
