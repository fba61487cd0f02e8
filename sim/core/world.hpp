#pragma once
// The DEM world: particles, box, material, effects and the velocity-Verlet
// step. It can be stepped a few steps at a time and inspected between steps
// (the workbench and the probes rely on that).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/core/active_region.hpp"
#include "sim/core/box.hpp"
#include "sim/core/parallel/contact_forces.hpp"
#include "sim/core/contact_kernel.hpp"
#include "sim/core/contact_law.hpp"
#include "sim/core/effects.hpp"
#include "sim/core/energy_ledger.hpp"
#include "sim/core/health_check.hpp"
#include "sim/core/neighbour_list.hpp"
#include "sim/core/particles.hpp"
#include "sim/core/step_settings.hpp"

namespace crater::sim {

// Everything that evolves: what a bed file or checkpoint stores.
struct WorldState {
  Particles particles;
  std::vector<SpringMemory> springs;  // tangential springs by particle id, sorted
  double time = 0.0;
  std::uint64_t steps = 0;
  // The neighbour lists' clock: the positions they were last built at (by
  // index) and the list builds since the last spatial sort. When the lists
  // are rebuilt (a particle moved skin/2 from there) and when particles are
  // reordered (every sort_every_builds builds) depend on them, and a
  // reordering changes the order forces are summed in, so without them a
  // continued run is the same run only to rounding. resume() uses them;
  // restore() starts a new clock.
  std::vector<double> x_at_build, y_at_build;
  std::uint64_t builds_since_sort = 0;
};

struct WorldConfig {
  StepSettings step;         // dt, skin, threads, health checks
  Box box;
  Material material;
  Effects effects;
  double gravity = 1.0;      // magnitude, pointing to −y [g]
  // Reorder particles along the neighbour grid every this many list builds
  // (0: never). Keeps neighbours close in memory as the bed deforms.
  int sort_every_builds = 25;
  // Background viscous drag rate c [sqrt(g/d_g)]: v ← v·exp(−c dt) each step.
  // For bed preparation only; 0 (off) in every physical run.
  double viscous_damping = 0.0;
};

class World {
 public:
  using Kernel = void (*)(PairList&, const KernelBody*, KernelForce*, const Kind*, const Box&,
                          const ContactLaw&, double, LedgerSums*);
  explicit World(WorldConfig config);

  Particles& particles() { return p_; }
  const Particles& particles() const { return p_; }
  const WorldConfig& config() const { return config_; }

  // Adds a bed grain (or fixed/wall grain) of radius r; a projectile of radius
  // r and areal density `density` (a bed grain has kGrainDensity).
  std::size_t add(Kind kind, double x, double y, double r, double density = kGrainDensity);

  // Removes every particle of a kind (the compaction wall once it has done
  // its work). Ids are renumbered densely in their old order; springs between
  // survivors are kept. Returns how many were removed.
  std::size_t remove_kind(Kind kind);

  // Advances by one step (or n). The first step after a change of particles
  // or parameters validates the time step and builds the neighbour lists.
  // Every config().step.health.every steps the state is checked (check_health).
  void step();
  // n steps; all but the last may do the next step's kick-drift in their
  // force pass (can_chain), which gives step()'s bits in less time.
  void run(std::uint64_t n);
  // run() looks for a stop request (stop_request.hpp) every this many steps
  // and then ends at once: a cost of one relaxed load per 64 steps.
  static constexpr std::uint64_t kStopCheckSteps = 64;
  // How many steps so far had their kick-drift done by the step before.
  std::uint64_t fused_kick_drifts() const { return fused_kick_drifts_; }
  // The rim speeds ω r of the half-step velocities the last step's pair
  // sweep read, by current index (made by the kick-drift, so a reordering
  // after it must remake them: tested).
  const std::vector<double>& rim_speeds() const { return contact_.rim_speeds(); }
  // Validates and evaluates the forces of the current state without stepping
  // (what the next step starts from; nothing if they are current): the
  // springs as stored, except that one beyond the material's Coulomb cap is
  // truncated to it, once, and stays so (the state is made consistent with
  // the law before anything is booked; a resumed checkpoint keeps its own).
  void evaluate_forces() { prepare(); }

  double time() const { return time_; }
  std::uint64_t steps() const { return steps_; }
  double dt() const { return config_.step.dt; }

  // Changing dt, the material or the effects re-validates on the next step.
  void set_time_step(double dt);
  void set_material(const Material& m);
  void set_effects(const Effects& e);
  void set_gravity(double g);
  void set_viscous_damping(double rate) { config_.viscous_damping = rate; }
  void set_health(const HealthLimits& limits) { config_.step.health = limits; }
  // 0: every core of the machine.
  void set_threads(int threads);
  int threads() const { return threads_; }
  // Bytes the world holds for its particles, lists and force passes.
  std::size_t bytes() const;
  // Throws HealthError (its report names the step, the particle, its
  // neighbours and contacts) if the state breaks config().step.health's limits.
  void check_health() const;
  // The force kernel the effects selected, by what it computes:
  // "friction+normal_damping+ledger", "frictionless+undamped", ...
  std::string kernel_name() const;

  // The evolving state, and its replacement (particles, springs, clock).
  // restore() evaluates the forces of the restored state anew on the next
  // step (this world's physics may differ from the one that saved it).
  WorldState state() const;
  void restore(const WorldState& s);
  // restore() for a checkpoint of a run with this same configuration, to be
  // continued: the state's forces (fx, fy, torque, as that run evaluated them
  // from its half-step velocities) are kept as the current ones, and the
  // lists are built where that run built them, with its sort count, so the
  // continuation is the interrupted run bit for bit (without freeze_at_rest,
  // whose frozen set a state does not carry). A change before the next step
  // (add, remove_kind, set_material, set_time_step) falls back to restore().
  void resume(const WorldState& s);

  // Collision time of the lightest grain–grain contact of the current particles.
  double collision_time() const;
  // Throws TimeStepError if dt is above the stable limit (see contact_law.hpp).
  void validate() const;

  // The ledger is live only if effects.energy_ledger is on; reset() it to
  // start the accounting from the current state.
  void reset_ledger();
  EnergyReport energy() const;
  // The ledger's sums and reference, for a checkpoint; resume_ledger() after
  // resume() continues the accounting where that run left it.
  EnergyLedger::State ledger_state() const { return ledger_.state(); }
  void resume_ledger(const EnergyLedger::State& s) { ledger_.restore(s); }

  const NeighbourList& neighbours() const { return neighbours_; }
  // Mutable access to the lists (and their spring history) for inspection tools.
  NeighbourList& neighbours() { return neighbours_; }
  // Rebuilds now (tests), and reorders particles along the grid.
  void rebuild_neighbours();
  void sort_spatially();
  // The active region (Effects::freeze_at_rest): which grains are frozen now,
  // and what freezing has done so far.
  const ActiveRegionStats& active_region() const { return region_.stats; }
  bool is_frozen(std::size_t index) const { return region_.any() && region_.frozen[index] != 0; }

  // Current index of the particle with stable id `id` (ids never change).
  std::uint32_t index_of(std::uint32_t id) const { return index_of_id_[id]; }

  // A hand on one particle (the workbench's drag, as Box2D's mouse joint):
  // a damped spring from the particle's centre to the anchor, per unit mass
  // so any particle follows alike, F = m [stiffness (anchor − x) − damping v],
  // added to its force every step until released (set_pull(nullopt)). Its
  // work, by the trapezoid rule over each step as the two half kicks apply
  // it, is the ledger's external_work, so the ledger still closes. Not with
  // effects.freeze_at_rest (std::logic_error): a frozen grain cannot be held.
  struct Pull {
    std::uint32_t id = 0;   // stable id of the particle held
    double x = 0, y = 0;    // the anchor [d_g]
    // A period of 0.2 sqrt(d_g/g) at half the critical damping: the grain
    // keeps up with a hand moving at tens of d_g per unit time.
    double stiffness = 1000;  // [g/d_g]
    double damping = 30;      // [sqrt(g/d_g)]
  };
  void set_pull(const std::optional<Pull>& pull);
  const std::optional<Pull>& pull() const { return pull_; }

 private:
  void prepare();
  double lightest_mobile_mass() const;
  void select_kernel();
  void pack_bodies();
  // Contact forces, then the total forces stored and the closing half kick
  // (kick = dt/2, or 0): fused into the forces' second pass unless grains are
  // frozen. `rim_speeds_stored`: the kick-drift stored ω r (ContactForces::spin_buffer).
  // With `next` (only when can_chain()), the next step's kick-drift too,
  // whose largest squared displacement since the build it returns.
  double compute_and_store_forces(bool count_work, double kick, bool rim_speeds_stored = false, bool next = false);
  double compute_contact_forces(bool count_work, const ClosingKick* closing, bool rim_speeds_stored, bool next);
  double kick_drift(bool& rim_speeds_stored);  // returns the largest squared displacement since the last build
  // Whether this step's pass 2 may run the next step's kick-drift: nothing
  // between the two steps may read or change the state (run() asks for it
  // on all but its last step).
  bool can_chain() const;
  // Whether the contact forces are kept apart in force_ (someone reads them
  // after the force pass), given whether the pass does the closing kick.
  bool keeps_contact_forces(bool closing) const;
  // The active region (world_active_region.cpp).
  void build_lists();                 // neighbour lists with the frozen mask, then the region's own lists
  void refresh_region();              // moving, frontier and dormant forces after a build
  void reroute_region();              // the lists for a changed frozen mask, pairs unchanged
  void update_active_region();        // after a step: thaw, then (at check steps) freeze
  bool thaw_where_disturbed();
  bool freeze_quiet_grains();
  void thaw_all();
  void apply_viscous_damping();
  void refresh_id_index();

  WorldConfig config_;
  Particles p_;
  NeighbourList neighbours_;
  EnergyLedger ledger_;
  ActiveRegion region_;
  Kernel kernel_ = nullptr;  // the scalar kernel: the dormant pairs (once per build)
  ContactForces contact_;    // the per-step pairs, threaded and vectorised
  int threads_ = 1;
  std::vector<double> worst_of_;  // kick_drift: each thread's largest displacement (kept: no allocation per step)
  // run(): the next step follows at once (chain_next_); the previous step's
  // pass 2 did this step's kick-drift already (kick_drift_done_), which moved the particles
  // by at most sqrt(kick_drift_moved_) since the build.
  bool chain_next_ = false, kick_drift_done_ = false;
  std::uint64_t steps_to_stop_check_ = kStopCheckSteps;  // run(): steps left before it looks for a stop request
  double kick_drift_moved_ = 0.0;
  std::uint64_t fused_kick_drifts_ = 0;
  std::vector<std::uint32_t> index_of_id_;
  std::vector<std::uint32_t> driven_;  // wall grains: their work enters the ledger
  std::vector<KernelBody> body_;    // packed copy for the scalar kernel (the dormant pairs)
  std::vector<KernelForce> force_;  // what it accumulates
  // The hand, and the force it last applied (by stable id): the next step's
  // opening half kick still applies it, so its work is booked once more.
  std::optional<Pull> pull_;
  struct AppliedPull {
    std::uint32_t id = 0;
    double fx = 0, fy = 0;
  };
  std::optional<AppliedPull> pull_applied_;
  void apply_pull(bool count_work);
  std::vector<double> driven_force_;   // contact force of the previous step, by id (x, y)
  bool dirty_ = true;
  // resume(): the next prepare() keeps the state's forces and builds the
  // lists at these positions (the interrupted run's last build).
  bool resuming_ = false;
  std::vector<double> resume_x_, resume_y_;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  std::uint64_t builds_since_sort_ = 0;
};

}  // namespace crater::sim
