#pragma once
// An impact run (the paper's §2–3): a disk of diameter D_b and density ρ_b is
// released touching the free surface of a prepared bed at speed v0 (straight
// down, or oblique along ImpactSpec::angle) and penetrates until it comes to
// rest. The run records the ball's trajectory s(t) (depth of its lowest point
// below the unperturbed surface, positive downward, vertical at any angle)
// and, if the world's energy ledger is on, every energy channel, and measures
// the crater.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/core/world.hpp"
#include "sim/protocols/ball_placement.hpp"
#include "sim/protocols/surface.hpp"

namespace crater::sim {

struct ImpactControl {
  StepSettings step;            // the impact world's dt, skin, threads and health checks
  // The ball is at rest once, over the last rest_time, its speed never
  // exceeded rest_speed (which rules out rocking: a ball that still rocks
  // swings faster than that) and its lowest point moved less than
  // creep_distance (which rules out slow creeping below that speed). A ball
  // trembling on its contacts at a few hundredths of sqrt(g d_g) moves by
  // less than 0.01 d_g and counts as at rest.
  double rest_speed = 0.05;     // [sqrt(g d_g)]
  double rest_time = 2.0;       // [sqrt(d_g/g)]
  double creep_distance = 0.02; // [d_g]
  double max_time = 60.0;       // give up (and say so) after [sqrt(d_g/g)]
  double sample_interval = 0.01;  // time between rows of track.csv / energy.csv
};

// The energy a ball of `mass` released at v0 has given up once it is `depth`
// below its release point: E = m g H with H = depth + v0²/2g (the paper's
// E0 when depth is the final one). v0 is the whole speed |v|: an oblique
// release (ImpactSpec::angle) brings the same ½ m v0², and depth is vertical.
inline double released_energy(double mass, double g, double depth, double v0) {
  return mass * g * (depth + v0 * v0 / (2.0 * g));
}

struct TrackSample {
  double t, s, s_dot, s_ddot;  // s̈ from the total force on the ball
};

// Energy channels at one instant, not yet normalised [m_g g d_g]. With the
// ledger off only what needs no ledger is recorded (t, U_b, K_b, K_g, ΔU_g);
// the dissipation channels, the elastic change and the residual are NaN.
struct EnergySample {
  double t;
  double ball_potential;       // U_b(t) − U_b(end): potential still to be released by the ball
  double ball_kinetic;         // K_b, translational + rotational
  double grain_kinetic_trans;  // K_g
  double grain_kinetic_rot;
  double grain_potential;      // ΔU_g since release
  double gg_normal, gg_tangential;      // D_gg^n, D_gg^tμ
  double bg_normal, bg_tangential;      // ball–grain dissipation
  double floor_dissipation;             // at the fixed floor (grains and ball)
  double elastic_change;                // stored elastic energy − at release
  double frozen_kinetic;                // set aside as grains froze (effects.freeze_at_rest)
  double residual;                      // closure residual of the ledger
};

// The Fig. 2 channels at time t from the world's energy report (`elastic0`:
// the stored elastic energy at release). ball_potential is left 0: it is
// U_b(t) - U_b(end), known when the run ends. Without the ledger only the
// kinetic and potential energies (read off the particles) are numbers, the
// rest NaN. The impact's energy.csv and the workbench's live plots both take it.
EnergySample energy_sample(double t, const EnergyReport& r, double elastic0, bool ledger);

struct CraterShape {
  // Highest rise of the settled surface above its initial level within one
  // ball diameter of the crater's edge, on either side [d_g].
  double rim_height = 0.0;
  double rim_left_x = 0.0, rim_right_x = 0.0;  // where the rims stand (unwrapped about the ball)
  double width = 0.0;        // distance between the two rims [d_g]
};

struct ImpactResult {
  bool interrupted = false;
  bool at_rest = false;           // false: stopped at max_time
  double surface0 = 0.0;          // unperturbed mean free surface, away from the ball [d_g]
  double release_level = 0.0;     // the ball's lowest point at release: the reference of s, d, H (BallPlacement) [d_g]
  double ball_mass = 0.0, bed_density = 0.0;  // m_b [m_g], ρ_g [m_g/d_g²]
  double depth = 0.0;             // d: release_level − lowest point of the ball at rest [d_g]
  double H = 0.0;                 // d + v0²/2g: the ball's whole drop [d_g]
  double E0 = 0.0;                // m_b g H = ½ m_b v0² + m_b g (y_b(0) − y_b(end)) [m_g g d_g]
  double stopping_time = 0.0;     // first time ṡ returns to zero after the ball moved
  double peak_deceleration = 0.0; // max of −s̈ before stopping [g]
  double penetration_deceleration = 0.0;  // slope of a line fitted to ṡ(t) over 20–80% of the stop
  double penetration_fit_r2 = 0.0;        // how straight ṡ(t) is there (1: constant deceleration)
  double deceleration_cv = 0.0;           // std/mean of the deceleration there
  double placement_overlap = 0.0;         // largest ball–grain overlap at release [d_g]
  // Largest overlap of two particles in contact (any listed pair: grain–grain,
  // ball–grain, grain–floor) over the samples of the run, its class and when [d_g].
  double max_overlap = 0.0;
  ContactClass max_overlap_class = ContactClass::GrainGrain;
  double max_overlap_time = 0.0;
  double duration = 0.0;                  // simulated time from release to the end [sqrt(d_g/g)]
  std::uint64_t steps = 0;                // steps from release to the end
  bool energy_ledger = false;             // the energy samples carry the ledger's channels
  CraterShape crater;
  std::vector<TrackSample> track;
  std::vector<EnergySample> energy;
};

// Called every few samples with the time since release, s and ṡ; return
// false to stop.
using ImpactObserver = std::function<bool(const World& world, double t, double s, double s_dot)>;
// Called after every sample with the time since release (frame capture).
using SampleHook = std::function<void(const World& world, double t)>;

// The configuration of the world an impact runs in, decided here and only
// here: the bed's box, the impact's material and effects (the energy ledger
// among them: on when energy.csv and the shares are wanted; E0, the depth and
// the track need no ledger), control.dt, control.skin and control.health.
WorldConfig impact_world_config(const Box& box, const Material& material, const Effects& effects,
                                const ImpactControl& control);

// Stopping time of a track: the first time ṡ comes back to zero after the
// ball has moved faster than `moving_speed`, or than half its own top speed
// if it never did (a ball released at v0 = 0 that sinks slower than
// run.rest_speed); ImpactResult::stopping_time with run.rest_speed, and the
// LAMMPS cross-check reads its track the same way. A ball that never moved
// down at all stops at t = 0.
double stopping_time(const std::vector<TrackSample>& track, double moving_speed);

// A world ready for run_impact: a prepared bed's state (particles, springs,
// clock) in impact_world_config.
World impact_world(const WorldState& bed, const Box& box, const Material& material, const Effects& effects,
                   const ImpactControl& control);

// Everything an impact carries from sample to sample besides the world: what
// a checkpoint stores beside the world's state and ledger, so that a resumed
// run is the uninterrupted run bit for bit.
struct ImpactProgress {
  ImpactResult result;          // so far: the release's measurements, track, energy, worst overlap
  SurfaceProfile before;        // the surface at release, which the crater's rims are measured against
  double radius = 0.0, x_ball = 0.0;
  std::uint32_t ball_id = 0;
  double elastic0 = 0.0;        // stored elastic energy at release
  double t_release = 0.0;       // the world's clock at release (it runs on from the bed's preparation)
  std::uint64_t steps_release = 0;
  std::vector<double> ball_y, ball_speed;  // the rest test's history, one entry a sample
  std::uint64_t steps_into_sample = 0;     // steps of the next sample already done (stopped between two)
};

// An impact run that can stop at any whole step and be continued: run_impact
// is one of these run to its end.
class ImpactRun {
 public:
  // Releases the ball in `world` (a prepared bed, as impact_world makes it)
  // as place_ball does and records the first sample. A world whose dt is
  // not control.dt is refused (std::invalid_argument).
  ImpactRun(World& world, const ImpactSpec& spec, const ImpactControl& control, const SampleHook& on_sample = {});
  // Continues from `progress`, in a world resume()d and resume_ledger()ed
  // from the same checkpoint.
  ImpactRun(World& world, const ImpactSpec& spec, const ImpactControl& control, ImpactProgress progress);

  // Steps to rest or max_time and measures. Stops early, with
  // result.interrupted and progress() ready for a checkpoint, when the
  // observer returns false or a stop is requested (stop_request.hpp); then
  // the result holds only what progress() holds. `after_sample` is called
  // after every sample with this run (periodic checkpoints).
  ImpactResult run(const ImpactObserver& observer = {}, const SampleHook& on_sample = {},
                   const std::function<void(const ImpactRun&)>& after_sample = {});
  const ImpactProgress& progress() const { return p_; }
  const World& world() const { return w_; }

 private:
  void record(const SampleHook& on_sample);
  ImpactResult finish();
  World& w_;
  ImpactSpec spec_;
  ImpactControl control_;
  ImpactProgress p_;
};

// Places the ball in `world` (a prepared bed, as impact_world makes it) as
// place_ball does (ball_placement.hpp), runs
// to rest and measures. The world is used as given: one whose dt is not
// control.dt is refused with std::invalid_argument rather than reconfigured
// behind its maker's back. With its ledger off the run measures everything
// but the ledger's channels (ImpactResult::energy_ledger is false).
ImpactResult run_impact(World& world, const ImpactSpec& spec, const ImpactControl& control,
                        const ImpactObserver& observer = {}, const SampleHook& on_sample = {});

}  // namespace crater::sim
