#pragma once
// The paper's bed (Tsimring & Volfson 2005, §2): N slightly polydisperse
// grains dropped into a container periodic in x with fixed grains at the
// bottom, compacted by shearing and tapping with a rough upper wall (a rigid
// row of glued grains) that is then removed, and left to relax.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/core/world.hpp"

namespace crater::sim {

struct BedSpec {
  int n_grains = 2000;
  double width = 40.0;          // container width, periodic in x [d_g]
  double diameter_min = 0.9;    // grain diameters uniform in [min, max] [d_g]
  double diameter_max = 1.1;
  double floor_diameter = 1.0;  // fixed floor grains [d_g]
  std::string insertion = "lattice";  // "lattice" (triangular, jittered) or "random" (non-overlapping)
  double insertion_packing = 0.35;    // target packing of the random insertion region
  std::uint64_t seed = 1;
};

// The preparation's step: t_c/20 of a grain of diameter 1 under the default material.
inline StepSettings preparation_step() {
  StepSettings s;
  s.dt = 2.5e-4;
  return s;
}

struct PreparationProtocol {
  // The preparation world's dt, skin, threads and health checks.
  StepSettings step = preparation_step();
  double pour_time = 12.0;      // free pour under gravity [sqrt(d_g/g)]
  // Grain friction while the grains are dropped and come to rest: a higher
  // μ freezes a looser pile (deposition "with friction", the usual way to
  // make a loose random packing); compaction and relaxation use the
  // material's μ.
  double pour_mu = 0.5;
  // A bulk packing fraction to stop at (0: none, the whole protocol runs).
  // The compaction is checked after the press, every half time unit of
  // the shear and after every tap, and ends (the wall is removed) at the first
  // check at or above the target; compaction only raises the packing, so a
  // pour already above it skips the compaction and the summary says so.
  double target_packing = 0.0;
  // Compaction by the rough wall.
  bool compaction = true;
  double wall_pressure = 20.0;  // load on the wall per unit width [m_g g / d_g]
  double wall_mass = 200.0;     // inertia of the wall's vertical motion [m_g]
  double press_time = 3.0;      // pressing before shearing [sqrt(d_g/g)]
  double shear_velocity = 2.0;  // horizontal wall speed while shearing [sqrt(g d_g)]
  double shear_time = 5.0;      // [sqrt(d_g/g)]
  int taps = 5;
  double tap_amplitude = 2.0;   // lift of each tap [d_g]
  double tap_period = 3.0;      // lift + drop + settle of one tap [sqrt(d_g/g)]
  // Relaxation after the wall is removed.
  double relax_drag = 2.0;       // background drag rate while the bed settles [sqrt(g/d_g)]
  double relax_drag_time = 3.0;  // [sqrt(d_g/g)]
  double ke_threshold = 1.0e-6;  // stop when kinetic energy per grain falls below [m_g g d_g]
  double max_relax_time = 20.0;  // give up (and say so) after [sqrt(d_g/g)]
};

// How the compaction went against preparation.target_packing.
struct CompactionRecord {
  double target = 0.0;          // 0: no target
  double after_pour = 0.0;      // bulk packing when the pour had settled
  double at_stop = 0.0;         // bulk packing at the check that ended the compaction (or its end)
  std::string stopped_after;    // "pour", "press", "shear", "tap k", or "protocol end"
  bool reached = false;         // at_stop >= target
};

// What the preparation measured at the end.
struct BedDiagnostics {
  int n_grains = 0;
  // In the slab [floor + 10, surface − 10]; a bed less than 20 deep has no
  // such slab and gets the packing of all its grains between floor and surface.
  double packing_bulk = 0.0;
  std::vector<double> packing_height;  // bin centres [d_g]
  std::vector<double> packing_profile; // packing fraction per bin
  double coordination = 0.0;           // mean contacts per free grain
  double coordination_nonrattlers = 0.0;  // excluding grains with fewer than 2 contacts
  double surface_height = 0.0;         // mean top of the grains per 1-wide column [d_g]
  double surface_roughness = 0.0;      // standard deviation of those tops [d_g]
  double kinetic_per_grain = 0.0;      // [m_g g d_g]
  double max_overlap = 0.0;            // largest overlap of two disks [d_g]
  bool reached_rest = false;           // kinetic energy fell below the threshold
};

BedDiagnostics measure_bed(const World& world);

// Called every few hundred steps with the phase name and simulated time, so a
// command line can draw a progress line or stop the run (return false).
using PreparationObserver = std::function<bool(const std::string& phase, const World& world)>;

// Called after every step of the preparation with its phase, and once more
// with phase_end = true when a phase is over (the state it leaves), in
// protocol order: "insertion" (before the first step), "pour", "press",
// "shear", "tap k/n" for each tap, "wall removed" (the instant the rough wall
// goes), "relax (drag)", "relax". Phases the protocol skips (no compaction,
// or the target packing reached early) are not announced. For frames and
// timelines of a preparation; it must not change the world.
using PreparationSampler = std::function<void(const std::string& phase, bool phase_end, const World& world)>;

// Where a preparation is, for a checkpoint: with the world's state, all that
// prepare_bed needs to continue it as the run never stopped. The protocol's
// decisions (the target packing reached, the bed at rest) depend on the
// measurements it took, so a continued run replays the protocol up to the
// step it stopped at, taking those measurements from here instead of from a
// world that has not yet moved, and then takes the stopped run's state.
struct PreparationProgress {
  std::uint64_t steps_done = 0;  // protocol steps taken, over every phase
  std::vector<double> readings;  // every measurement the protocol decided on so far, in order
  double wall_speed = 0.0;       // the rough wall's vertical speed (0 without a wall)
};

// A preparation to continue: the stopped run's state and progress.
struct PreparationResume {
  WorldState state;
  PreparationProgress progress;
};

struct PreparedBed {
  World world;
  BedDiagnostics diagnostics;
  CompactionRecord compaction;
  bool interrupted = false;
  PreparationProgress progress;  // where it stopped (interrupted) or ended
};

// Called with the observer (every few hundred steps) with where the
// preparation is: what a periodic checkpoint stores.
using PreparationCheckpointHook = std::function<void(const World& world, const PreparationProgress& progress)>;

// Runs the whole protocol. `material` and `effects` are the bed's physics;
// gravity is always on and the ledger off (nobody reads it here). With
// `resume`, continues the run that stopped there: the result is that run's,
// bit for bit, and the sampler is called only for the steps after it.
PreparedBed prepare_bed(const BedSpec& bed, const PreparationProtocol& protocol,
                        const Material& material, const Effects& effects,
                        const PreparationObserver& observer = {}, const PreparationSampler& sampler = {},
                        const PreparationResume* resume = nullptr, const PreparationCheckpointHook& at_check = {});

// Simulated time the protocol will take before its final free relaxation
// (which lasts until rest, at most max_relax_time): for progress and ETA.
double planned_duration(const PreparationProtocol& protocol);

}  // namespace crater::sim
