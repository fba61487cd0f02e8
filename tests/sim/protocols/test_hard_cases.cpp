// Hard cases: crater pushed past the paper's settings. Each
// case must stay numerically stable and honest, checked by one helper
// (expect_stable_and_honest) at every sample of the run:
//  - every position, velocity, force and energy channel finite;
//  - no particle leaves the domain: x inside the periodic box [x_min, x_min + W)
//    as the world keeps it, no centre below the floor's centre line (a grain
//    there has tunnelled through the fixed floor, whose pitch leaves no gap),
//    none above the bed's top plus E0 / (m_min g) (higher than all the
//    released energy could lift the lightest grain);
//  - the largest overlap below a per-case bound, derived from the head-on
//    estimate δ ≈ v sqrt(m/k_n) and justified where it is set;
//  - the ledger closes: max |residual| < 1 % of E0;
//  - the run ends by its end condition (the ball at rest), not at max_time;
//  - no contact gives energy back: every dissipation channel (dashpots and
//    Coulomb sliding, per class) is non-decreasing from sample to sample, to
//    a measured bound for the trapezoid's booking (kChannelDecrease);
//  - the mechanical energy read from the state (kinetic + potential + elastic,
//    the ledger's state channels, not its flows) never rises above what it
//    was at an earlier sample by more than kMechanicalRise of E0: passive
//    contacts and gravity cannot lift it, and a kernel that pushed a sliding
//    contact along its slip (booking the work it did as a negative
//    dissipation, so the ledger still closed) would.
// Every run takes dt from the default rule, auto_time_step (what run.dt =
// "auto" does: kDefaultTimeStepFraction × t_c, capped by the dashpots'
// γ dt), unless the case is the time step itself. Each case prints one line (overlap, closure,
// duration, steps, wall time) for the record.
//
// What the cases taught:
//  - ShallowBedBallReachesFloor and LargeBall (a 14-deep bed) first threw
//    "particle density must be positive" before the run: measure_bed left the
//    bulk packing of a bed under 20 deep at 0, so the ball's density was 0.
//    Fixed in measure_bed (the whole bed's packing for a thin bed).
//  - ShallowBedBallReachesFloor then found a grain at x = W: a drift a hair
//    left of the seam wrapped to x_min + W by rounding. Fixed in the drift
//    (GrainAHairLeftOfTheSeamStaysInTheBox pins it).
//  - VerySoftContact did not come to rest in 30: the soft bed rings in its
//    slowest vertical mode for ~50 more (physics, not a bug; see the case).
//    Its bed likewise needs longer than the protocol's 20 to relax. Once the
//    ledger booked the dashpot exactly, its closure at
//    t_c/20 was 1.4 % of E0, first order in dt (0.72 % at t_c/40, 0.36 % at
//    t_c/80): γ_n dt = 0.11 there. run.dt = "auto" now also caps γ dt at
//    kAutoDampingStep = 0.05 (the defaults' 0.011 is far below).
//  - Bidisperse: a small grain rolling on the large ones at the surface
//    keeps the bed above the rest threshold for ~30 after the pour.
//  - FastImpact (v0 = 40), HeavySmallBall, Frictionless, VeryRough, the seam,
//    StrongPolydispersity and TimeStepAtTheLimit passed at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "sim/core/contact_law.hpp"
#include "sim/core/fixed_row.hpp"
#include "sim/protocols/ball_placement.hpp"
#include "sim/protocols/bed_preparation.hpp"
#include "sim/protocols/impact.hpp"

using namespace crater::sim;

namespace {

// ---- Estimates and beds -------------------------------------------------

// The head-on overlap of a contact of effective mass m closing at speed v:
// the spring's amplitude, damping aside, δ = v sqrt(m / k_n).
double head_on(double v, double m, double kn) { return v * std::sqrt(m / kn); }

// A ball stopped on the fixed floor through a thin layer of grains: each of
// the N ≈ 2 sqrt(D_b d_g) columns under its lowest grain diameter (the chord
// 1 d_g above its lowest point) pinches a grain against the floor, two springs
// in series (k_n/2), and they share the ball's momentum: δ ≈ v sqrt(m_b / (2 N k_n)).
double pinched(double v, double m_b, double D_b, double kn) {
  const double columns = 2.0 * std::sqrt(D_b);
  return v * std::sqrt(m_b / (2.0 * columns * kn));
}

// Mass of a grain of diameter d.
double grain_mass(double d) { return kGrainDensity * 0.25 * std::numbers::pi * d * d; }

// The recipe's refusal of a too fast impact (check_impact_overlap in
// workbench/recipe/schema.cpp): the lightest grain struck head-on at v0 must
// overlap the ball by at most half its radius, v0 sqrt(m_min/k_n) ≤ 0.5 r_min.
bool recipe_accepts(double v0, double d_min, double kn) { return head_on(v0, grain_mass(d_min), kn) <= 0.25 * d_min; }

// The lightest free grain of a world [m_g].
double lightest_grain_mass(const World& w) {
  const Particles& p = w.particles();
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Grain) m = std::min(m, p.mass[i]);
  return m;
}

// A material whose grain and projectile laws are one law of stiffness k_n
// (k_t = 2/7 k_n as by default) and friction μ.
Material material(double kn = ContactLaw{}.kn, double mu = ContactLaw{}.mu) {
  ContactLaw law;
  law.kn = kn;
  law.kt = 2.0 / 7.0 * kn;
  law.mu = mu;
  return Material{law, law};
}

// Friction on only where some μ is above zero, as a recipe derives it.
Effects effects_for(const Material& m) {
  Effects e;
  e.friction = m.grain.mu > 0.0 || m.projectile.mu > 0.0;
  return e;
}

// The paper's protocol, shortened for a test (8 time units of pour, 2 taps),
// at the default time-step rule of the bed's own lightest contact (the
// protocol's fixed 2.5e-4 is refused for grains of diameter 0.5, and wastes
// steps on a soft contact).
World prepared(const BedSpec& spec, const Material& m, bool compaction = true, double pour_time = 8.0) {
  PreparationProtocol prot;
  prot.taps = 2;
  prot.pour_time = pour_time;
  prot.pour_mu = m.grain.mu;
  prot.compaction = compaction;
  const double m_min = grain_mass(spec.diameter_min);
  prot.step.dt = kDefaultTimeStepFraction * collision_time(m.grain, 0.5 * m_min);
  // A bed that rings for long (the soft one: its slow collective modes are
  // damped only through the contacts' relative velocities) gets the time to
  // come to rest; one at rest stops relaxing at once.
  prot.max_relax_time = 120.0;
  PreparedBed bed = prepare_bed(spec, prot, m, effects_for(m));
  EXPECT_TRUE(bed.diagnostics.reached_rest) << "kinetic energy per grain " << bed.diagnostics.kinetic_per_grain;
  return std::move(bed.world);
}

BedSpec bed_spec(int n, double width, double d_min = 0.9, double d_max = 1.1) {
  BedSpec s;
  s.n_grains = n;
  s.width = width;
  s.diameter_min = d_min;
  s.diameter_max = d_max;
  return s;
}

// 1,200 grains of the default material, 40 wide (~28 deep): the bed of most cases.
const World& default_bed() {
  static const World bed = prepared(bed_spec(1200, 40.0), material());
  return bed;
}

// The same bed prepared frictionless (μ = 0 in the pour and after): a bed
// prepared with friction is not in equilibrium without it and would release
// potential energy the moment μ went to zero.
const World& frictionless_bed() {
  static const World bed = prepared(bed_spec(1200, 40.0), material(2.0e5, 0.0));
  return bed;
}

// The same bed prepared with the very soft contact, which compresses it ~100×
// more under its own weight than the default.
constexpr double kSoftKn = 2.0e3;
const World& soft_bed() {
  static const World bed = prepared(bed_spec(1200, 40.0), material(kSoftKn));
  return bed;
}

// Diameters uniform in [0.5, 1.5] (the paper's are in [0.9, 1.1]): 800
// grains 30 wide (~27 deep).
const World& polydisperse_bed() {
  static const World bed = prepared(bed_spec(800, 30.0, 0.5, 1.5), material());
  return bed;
}

// Kinetic energy per free grain [m_g g d_g].
double kinetic_per_grain(const World& w) {
  const Particles& p = w.particles();
  double k = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Grain) continue;
    k += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) + 0.5 * p.inertia[i] * p.omega[i] * p.omega[i];
    ++n;
  }
  return k / n;
}

// A bidisperse bed, diameters 1 and 3 (1:3), equal areas of each (nine small
// grains to one large). BedSpec draws diameters uniformly only, so the bed is
// made here, as prepare_bed makes one without compaction: grains placed at
// random without overlap in a loose region above the floor, poured under
// gravity, settled by the protocol's background drag and then left to relax
// to the protocol's kinetic-energy threshold. 700 grains 40 wide (~30 deep).
const World& bidisperse_bed() {
  static const World bed = [] {
    const Material m = material();
    const PreparationProtocol prot;
    WorldConfig cfg;
    cfg.box = Box{.periodic_x = true, .x_min = 0.0, .width = 40.0};
    cfg.material = m;
    cfg.effects = effects_for(m);
    cfg.step.dt = kDefaultTimeStepFraction * collision_time(m.grain, 0.5 * grain_mass(1.0));
    World w(cfg);
    add_fixed_row(w, 0.0, 1.0);
    std::mt19937_64 rng(7);
    const double height = 990.0 / (40.0 * 0.3);  // total grain area / (width × packing 0.3)
    std::uniform_real_distribution<double> ux(0.0, 40.0), uy(0.0, 1.0);
    std::vector<double> xs, ys, rs;
    for (int k = 0; k < 700; ++k) {
      const double r = k % 10 == 0 ? 1.5 : 0.5;
      for (;;) {
        const double x = ux(rng), y = 0.5 + r + uy(rng) * (height - 2.0 * r);
        bool free = true;
        for (std::size_t j = 0; j < xs.size() && free; ++j) {
          const double dx = cfg.box.wrap_dx(x - xs[j]), dy = y - ys[j];
          free = dx * dx + dy * dy >= (r + rs[j]) * (r + rs[j]);
        }
        if (!free) continue;
        xs.push_back(x), ys.push_back(y), rs.push_back(r);
        w.add(Kind::Grain, x, y, r);
        break;
      }
    }
    w.sort_spatially();
    w.run(static_cast<std::uint64_t>(15.0 / w.dt()));  // pour: the top falls ~80 d_g in ~13
    w.set_viscous_damping(prot.relax_drag);
    w.run(static_cast<std::uint64_t>(prot.relax_drag_time / w.dt()));
    w.set_viscous_damping(0.0);
    // A small grain rolling on the large ones at the surface takes ~30 to stop.
    for (double t = 0.0; t < 60.0 && kinetic_per_grain(w) >= prot.ke_threshold; t += 0.25)
      w.run(static_cast<std::uint64_t>(0.25 / w.dt()));
    EXPECT_LT(kinetic_per_grain(w), prot.ke_threshold) << "the bidisperse bed did not settle";
    return w;
  }();
  return bed;
}

// A bed two grains deep (80 grains 40 wide): the ball reaches the floor.
const World& shallow_bed() {
  static const World bed = prepared(bed_spec(80, 40.0), material());
  return bed;
}

// A bed for a 50-wide ball: 200 wide (4 D_b), 3,000 grains (~14 deep), poured
// and relaxed without the compaction (which would cost ~20 s here).
const World& wide_bed() {
  static const World bed = prepared(bed_spec(3000, 200.0), material(), /*compaction=*/false, /*pour_time=*/5.0);
  return bed;
}

// ---- One run and its scan -------------------------------------------------

// What the sample hook saw over a run.
struct Scan {
  bool finite = true;
  std::string first_bad;  // what was not finite, and when
  bool x_in_box = true;
  double x_worst = 0.0;   // an x outside [x_min, x_min + W), if any
  double lowest = HUGE_VAL, highest = -HUGE_VAL;  // extreme centres of mobile particles [d_g]
  double max_spin = 0.0;  // largest |ω| of a mobile particle
  int samples = 0;
};

struct Outcome {
  ImpactResult r;
  Scan scan;
  double dt = 0.0, tc = 0.0;
  double floor_y = 0.0;   // centre line of the fixed floor
  double top0 = 0.0;      // highest grain top at release
  double m_min = 0.0;     // lightest free grain
  double wall_seconds = 0.0;
};

struct Drop {
  const World* bed = nullptr;
  Material material;
  ImpactSpec spec;
  double max_time = 30.0;
  // dt = dt_fraction × collision_time() of the impact's world.
  double dt_fraction = kDefaultTimeStepFraction;
};

// A ball of diameter D_b and density ratio rho released at v0 on `bed`.
Drop ball_on(const World& bed, double D_b, double rho, double v0, const Material& m = material()) {
  Drop d{&bed, m, {}};
  d.spec.diameter = D_b;
  d.spec.density_ratio = rho;
  d.spec.v0 = v0;
  return d;
}

Outcome drop(const Drop& d) {
  const World& bed = *d.bed;
  Outcome out;
  Effects e = effects_for(d.material);
  e.energy_ledger = true;  // the closure and the energy bound read it
  ImpactControl control;
  control.max_time = d.max_time;
  World w = impact_world(bed.state(), bed.config().box, d.material, e, control);
  out.tc = w.collision_time();
  control.step.dt = auto_time_step(d.material, lightest_grain_mass(w), d.dt_fraction);
  w.set_time_step(control.step.dt);
  out.dt = control.step.dt;
  out.m_min = lightest_grain_mass(w);
  const Particles& p0 = w.particles();
  out.floor_y = HUGE_VAL;
  out.top0 = -HUGE_VAL;
  for (std::size_t i = 0; i < p0.size(); ++i) {
    if (p0.kind[i] == Kind::Fixed) out.floor_y = std::min(out.floor_y, p0.y[i]);
    if (p0.kind[i] == Kind::Grain) out.top0 = std::max(out.top0, p0.y[i] + p0.radius[i]);
  }
  Scan& s = out.scan;
  const auto hook = [&](const World& world, double t) {
    ++s.samples;
    const Particles& p = world.particles();
    const Box& box = world.config().box;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double v[] = {p.x[i], p.y[i], p.vx[i], p.vy[i], p.omega[i], p.fx[i], p.fy[i], p.torque[i]};
      for (double x : v)
        if (!std::isfinite(x) && s.finite) {
          s.finite = false;
          s.first_bad = "particle " + std::to_string(p.id[i]) + " at t = " + std::to_string(t);
        }
      if (is_immobile(p.kind[i])) continue;
      if (!(p.x[i] >= box.x_min && p.x[i] < box.x_min + box.width) && s.x_in_box) {
        s.x_in_box = false;
        s.x_worst = p.x[i];
      }
      s.max_spin = std::max(s.max_spin, std::fabs(p.omega[i]));
      s.lowest = std::min(s.lowest, p.y[i]);
      s.highest = std::max(s.highest, p.y[i]);
    }
  };
  const auto start = std::chrono::steady_clock::now();
  out.r = run_impact(w, d.spec, control, {}, hook);
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

// ---- The one set of checks ---------------------------------------------------

struct Tolerances {
  double max_overlap;       // [d_g], justified by the caller
  double closure = 0.01;    // max |residual| / E0
  // The ball may end rolling along a flat pad (a disk on it has nothing but
  // bumps to brake it): then it must have settled vertically instead, its
  // lowest point riding over the grains (0.22 d_g measured), not bouncing
  // (up to 4 d_g) or sinking: within 0.5 d_g over the last 10 time units.
  bool may_roll = false;
};

// How far the ball's lowest point moved over the last `span` of the track.
double late_vertical_range(const ImpactResult& r, double span) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const TrackSample& t : r.track)
    if (t.t >= r.track.back().t - span) lo = std::min(lo, t.s), hi = std::max(hi, t.s);
  return hi - lo;
}

double worst_closure(const ImpactResult& r) {
  double worst = 0.0;
  for (const EnergySample& e : r.energy) worst = std::max(worst, std::fabs(e.residual));
  return worst / r.E0;
}

// The mechanical energy at a sample, from the state alone (kinetic,
// potential, elastic; the ball's potential from its rest height, so it starts
// at E0): what the ledger's flows have not taken.
double mechanical(const EnergySample& e) {
  return e.ball_potential + e.ball_kinetic + e.grain_kinetic_trans + e.grain_kinetic_rot + e.grain_potential +
         e.elastic_change;
}

// The largest decrease of a dissipation channel between two samples [E0].
// A dashpot books γ_n m_eff v_n² dt (1 − γ_n dt/2) ≥ 0 and a sliding
// contact ½ k_t (ξ_old + ξ_new)(v_t dt − Δξ), the slip against the spring's
// mean force: ≥ 0 but for a step in which the spring reverses through zero
// while the contact unloads (ξ_old above the new cap) or the contact opens
// against its spring (½ k_t ξ (ξ + v_t dt)): a trapezoid error of order
// k_t (v_t dt)², not a gain. Measured: at most 3.6e-8 E0 (VeryRough, the
// ball's contacts at μ = 1; 3.3e-8 Bidisperse, 6e-9 ShallowBed, 5e-9 at
// t_c/10, under 1e-9 in the other cases, all in D_bg^t), so the bound is
// kChannelDecrease = 1e-6 E0, thirty times that. A kernel that pushed a
// sliding contact along its slip would book whole fractions of E0 negative.
constexpr double kChannelDecrease = 1e-6;
double worst_channel_decrease(const ImpactResult& r, std::string& which) {
  double worst = 0.0;
  for (std::size_t k = 1; k < r.energy.size(); ++k) {
    const EnergySample &a = r.energy[k - 1], &b = r.energy[k];
    const std::pair<const char*, double> drops[] = {
        {"D_gg^n", a.gg_normal - b.gg_normal},       {"D_gg^t", a.gg_tangential - b.gg_tangential},
        {"D_bg^n", a.bg_normal - b.bg_normal},       {"D_bg^t", a.bg_tangential - b.bg_tangential},
        {"D_floor", a.floor_dissipation - b.floor_dissipation}};
    for (const auto& [name, drop] : drops)
      if (drop / r.E0 > worst) worst = drop / r.E0, which = std::string(name) + " at t = " + std::to_string(b.t);
  }
  return worst;
}

// The largest rise of the mechanical energy over any earlier sample [E0].
// Velocity Verlet keeps a contact's energy only on average (it oscillates by
// about (ω dt)²/8 of what the contact holds), but between two samples (0.01
// apart, 40 steps at t_c/20) the dashpots and friction take more than that:
// measured, the mechanical energy never rose from one sample to a later one
// in any case (0 to the last bit). The bound, kMechanicalRise = 1e-6 E0,
// leaves room for a rounding; a kernel that gave energy would exceed it by
// orders of magnitude.
constexpr double kMechanicalRise = 1e-6;
double worst_mechanical_rise(const ImpactResult& r, double& when) {
  double lowest = HUGE_VAL, worst = 0.0;
  for (const EnergySample& e : r.energy) {
    const double m = mechanical(e);
    lowest = std::min(lowest, m);
    if ((m - lowest) / r.E0 > worst) worst = (m - lowest) / r.E0, when = e.t;
  }
  return worst;
}

void expect_stable_and_honest(const std::string& name, const Outcome& run, const Tolerances& tol) {
  const ImpactResult& r = run.r;
  SCOPED_TRACE(name);
  std::string channel;
  double rise_t = 0.0;
  const double channel_drop = worst_channel_decrease(r, channel), rise = worst_mechanical_rise(r, rise_t);
  std::printf("[hard case] %-28s dt/tc=%.3f max_overlap=%.4f d_g (%s, t=%.2f; bound %.3f) closure=%.2e E0 "
              "E0=%.4g channel_drop=%.2e E0 mech_rise=%.2e E0 (t=%.2f) duration=%.2f steps=%llu at_rest=%d "
              "depth=%.2f highest=%.1f wall=%.2f s\n",
              name.c_str(), run.dt / run.tc, r.max_overlap, to_string(r.max_overlap_class), r.max_overlap_time,
              tol.max_overlap, worst_closure(r), r.E0, channel_drop, rise, rise_t, r.duration,
              static_cast<unsigned long long>(r.steps),
              r.at_rest ? 1 : 0, r.depth, run.scan.highest, run.wall_seconds);
  std::fflush(stdout);

  // Finite everywhere.
  EXPECT_TRUE(run.scan.finite) << "not finite: " << run.scan.first_bad;
  EXPECT_GT(run.scan.samples, 1);
  EXPECT_TRUE(std::isfinite(r.E0) && r.E0 > 0.0) << r.E0;
  EXPECT_TRUE(std::isfinite(r.depth)) << r.depth;
  bool energies_finite = true;
  for (const EnergySample& e : r.energy)
    for (double x : {e.ball_potential, e.ball_kinetic, e.grain_kinetic_trans, e.grain_kinetic_rot, e.grain_potential,
                     e.gg_normal, e.gg_tangential, e.bg_normal, e.bg_tangential, e.floor_dissipation,
                     e.elastic_change, e.residual})
      energies_finite = energies_finite && std::isfinite(x);
  for (const TrackSample& t : r.track)
    energies_finite = energies_finite && std::isfinite(t.s) && std::isfinite(t.s_dot);
  EXPECT_TRUE(energies_finite) << "an energy or track sample is not finite";

  // In the domain.
  EXPECT_TRUE(run.scan.x_in_box) << "x = " << run.scan.x_worst << " outside the periodic box";
  EXPECT_GT(run.scan.lowest, run.floor_y) << "a centre below the floor's centre line: through the floor";
  const double ceiling = run.top0 + r.E0 / (run.m_min * 1.0);
  EXPECT_LT(run.scan.highest, ceiling) << "higher than the released energy can lift the lightest grain";

  // Overlap.
  EXPECT_LT(r.max_overlap, tol.max_overlap) << "class " << to_string(r.max_overlap_class) << " at t = "
                                            << r.max_overlap_time;

  // The ledger closes, no contact gives energy back, and the state's
  // mechanical energy never rises.
  EXPECT_TRUE(r.energy_ledger);
  EXPECT_LT(worst_closure(r), tol.closure);
  EXPECT_LE(channel_drop, kChannelDecrease) << channel << " decreased by " << channel_drop << " E0";
  EXPECT_LE(rise, kMechanicalRise) << "the mechanical energy rose by " << rise << " E0 by t = " << rise_t;

  // Ends by its end condition.
  EXPECT_FALSE(r.interrupted);
  if (tol.may_roll && !r.at_rest) {
    EXPECT_LT(late_vertical_range(r, 10.0), 0.5) << "neither at rest nor settled vertically by max_time";
  } else {
    EXPECT_TRUE(r.at_rest) << "still moving at max_time (duration " << r.duration << ")";
  }
  EXPECT_GT(r.steps, 0u);
}

}  // namespace

// A ball at 10× the paper's fastest speed. The recipe's refusal
// (check_impact_overlap: v0 sqrt(m/k_n) ≤ 0.5 r_min for the lightest grain,
// here d = 0.9, m = 0.81: 40 × sqrt(0.81/2e5) = 0.080 ≤ 0.225) accepts it at the
// default k_n = 2e5, so it runs at the default contact and dt.
TEST(HardCases, FastImpact) {
  Drop d = ball_on(default_bed(), 8.0, 2.0, 40.0);
  EXPECT_TRUE(recipe_accepts(d.spec.v0, 0.9, 2.0e5));
  // Grains splashed up to ~250 d_g fall back for ~45 time units, some onto
  // the ball: it rested by 18.8 on one bed, was still being struck at 30 on
  // another (the same protocol, rounding apart).
  d.max_time = 60.0;
  const Outcome r = drop(d);
  // A struck grain (the heaviest, d = 1.1) head-on at v0: 0.099 d_g; a grain
  // caught between the ball and the bed closes at up to ~v0 on both sides.
  // Bound: twice the head-on estimate.
  expect_stable_and_honest("FastImpact", r, {2.0 * head_on(40.0, grain_mass(1.1), 2.0e5)});
}

// A small, very dense ball: D_b = 10 at ρ_b/ρ_g = 7 (the paper's densest is 4).
TEST(HardCases, HeavySmallBall) {
  Drop d = ball_on(default_bed(), 10.0, 7.0, 4.0);
  const Outcome r = drop(d);
  // Head-on at v0 on the heaviest grain: 0.010 d_g. The heavy ball is
  // stopped through force chains, whose contacts carry its deceleration
  // m_b a between a few grains: well under 0.05 d_g (5 % of a diameter).
  expect_stable_and_honest("HeavySmallBall", r, {0.05});
}

// A ball of 50 grain diameters (the paper's largest) on a bed 4 D_b wide.
TEST(HardCases, LargeBall) {
  Drop d = ball_on(wide_bed(), 50.0, 2.0, 2.0);
  const Outcome r = drop(d);
  // The bed is 0.3 D_b deep: the ball stops on the floor through the last
  // layers, and bounces there (pinched(v0): 0.055 d_g); bound twice that.
  expect_stable_and_honest("LargeBall", r, {2.0 * pinched(2.0, r.r.ball_mass, 50.0, 2.0e5)});
}

// No friction anywhere: μ = 0 for grains and ball (the frictionless kernel).
TEST(HardCases, Frictionless) {
  Drop d = ball_on(frictionless_bed(), 8.0, 2.0, 4.0, material(2.0e5, 0.0));
  const Outcome r = drop(d);
  // Head-on on the heaviest grain at v0: 0.010 d_g.
  expect_stable_and_honest("Frictionless", r, {0.05});
  // Without friction no contact exerts a torque: the bed was prepared
  // frictionless and the ball released without spin, so nothing ever spins.
  EXPECT_EQ(r.scan.max_spin, 0.0);
}

// μ = 1 for grains and ball. The default bed (prepared at μ = 0.5) is in
// equilibrium at μ = 1 too: its tangential forces are within the larger cap.
TEST(HardCases, VeryRough) {
  Drop d = ball_on(default_bed(), 8.0, 2.0, 4.0, material(2.0e5, 1.0));
  const Outcome r = drop(d);
  expect_stable_and_honest("VeryRough", r, {0.05});
}

// The ball's centre on the periodic seam (x_fraction = 0): it straddles the
// boundary, half its contacts across it.
TEST(HardCases, BallAcrossPeriodicSeam) {
  Drop d = ball_on(default_bed(), 8.0, 2.0, 4.0);
  d.spec.x_fraction = 0.0;
  const Outcome r = drop(d);
  expect_stable_and_honest("BallAcrossPeriodicSeam", r, {0.05});
  EXPECT_GT(r.r.depth, 0.5);
  EXPECT_TRUE(std::isfinite(r.r.crater.width));
}

// Two layers of grains: a dense ball strikes the fixed floor through them.
TEST(HardCases, ShallowBedBallReachesFloor) {
  Drop d = ball_on(shallow_bed(), 8.0, 4.0, 4.0);
  // The two layers on the rigid floor are an elastic pad: the ball bounces on
  // it a few times (up to ~4 d_g) and then rolls on it: it came to rest at
  // 29 on one bed and still rolled at 150 on another (the same protocol,
  // rounding apart): nothing but the pad's bumps brakes a rolling disk.
  d.max_time = 60.0;
  const Outcome r = drop(d);
  // pinched(v0) = 0.039 d_g for this ball; bound twice that.
  expect_stable_and_honest("ShallowBedBallReachesFloor", r,
                           {std::max(0.05, 2.0 * pinched(4.0, r.r.ball_mass, 8.0, 2.0e5)), 0.01, true});
  const double floor_top = r.floor_y + 0.5;
  const double bottom = r.r.surface0 - r.r.depth;  // lowest point of the ball at rest
  EXPECT_LT(bottom - floor_top, 2.0) << "the ball rests on the floor, at most two layers between";
  // The floor takes a large share of the energy (in the default 28-deep bed, none).
  EXPECT_GT(r.r.energy.back().floor_dissipation / r.r.E0, 0.1);
  // The bed is too thin for the bulk slab of measure_bed: its packing is the whole bed's.
  EXPECT_NEAR(r.r.bed_density / kGrainDensity, 0.8, 0.08);
}

// Diameters in [0.5, 1.5].
TEST(HardCases, StrongPolydispersity) {
  Drop d = ball_on(polydisperse_bed(), 8.0, 2.0, 4.0);
  const Outcome r = drop(d);
  // Head-on on the heaviest grain (d = 1.5): 0.013 d_g.
  expect_stable_and_honest("StrongPolydispersity", r, {0.05});
}

// Diameters 1 and 3.
TEST(HardCases, Bidisperse) {
  Drop d = ball_on(bidisperse_bed(), 10.0, 2.0, 4.0);
  const Outcome r = drop(d);
  // Head-on on a large grain (m = 9): 0.027 d_g; bound twice that.
  expect_stable_and_honest("Bidisperse", r, {2.0 * head_on(4.0, grain_mass(3.0), 2.0e5)});
}

// k_n = 2·10^3, a hundred times softer than the default, at the dt the rule
// gives it (t_c ten times longer). The recipe accepts v0 = 4 on it:
// 4 × sqrt(0.81 / 2e3) = 0.080 ≤ 0.225.
TEST(HardCases, VerySoftContact) {
  Drop d = ball_on(soft_bed(), 8.0, 2.0, 4.0, material(kSoftKn));
  // The bed under the ball rings in its slowest vertical mode (period 3.3
  // measured; 4H/c ≈ 2.5 with c = sqrt(k_n/m) d_g ≈ 45 per time unit), damped only through
  // the contacts' relative velocities, at a rate that does not depend on
  // k_n; but the ball sinks 100× deeper under its weight into a soft bed and
  // sets it ringing ~10× faster, above rest_speed for ~50 time units
  // (the default contact's run rests after ~7). The run gets the time.
  d.max_time = 90.0;
  EXPECT_TRUE(recipe_accepts(d.spec.v0, 0.9, kSoftKn));
  const Outcome r = drop(d);
  // Head-on on the heaviest grain: 0.098 d_g (the static loads, ~0.01 d_g
  // at the bed's bottom, are far smaller); bound twice that.
  expect_stable_and_honest("VerySoftContact", r, {2.0 * head_on(4.0, grain_mass(1.1), kSoftKn)});
  // "auto" is capped by the dashpot here: γ_n dt = 0.05, t_c/47, not t_c/20
  // (γ_n dt = 0.11 closed the ledger only to 1.4 % of E0; see kAutoDampingStep).
  EXPECT_NEAR(r.dt, kAutoDampingStep / ContactLaw{}.gamma_n, 1e-15);
  EXPECT_LT(r.dt, kDefaultTimeStepFraction * r.tc);
}

// dt exactly at the documented limit, kMaxTimeStepFraction × collision_time():
// accepted (a step one ulp longer is refused), and still stable and honest.
TEST(HardCases, TimeStepAtTheLimit) {
  Drop d = ball_on(default_bed(), 8.0, 2.0, 4.0);
  d.dt_fraction = kMaxTimeStepFraction;
  const Outcome r = drop(d);
  EXPECT_NO_THROW(check_time_step(d.material, r.m_min, r.dt));
  EXPECT_THROW(check_time_step(d.material, r.m_min, std::nextafter(r.dt, 1.0)), TimeStepError);
  expect_stable_and_honest("TimeStepAtTheLimit", r, {0.05});
}

// A grain that steps a hair (less than half an ulp of the width) left of the
// seam wraps to x_min + W − hair, which rounds to x_min + W: outside
// [x_min, x_min + W). ShallowBedBallReachesFloor found one at x = 40 in a
// 40-wide box; the drift now maps it to x_min, as Box::wrap_x does.
TEST(HardCases, GrainAHairLeftOfTheSeamStaysInTheBox) {
  WorldConfig cfg;
  cfg.box = Box{.periodic_x = true, .x_min = 0.0, .width = 40.0};
  cfg.effects.gravity = false;
  World w(cfg);
  w.add(Kind::Grain, 0.0, 5.0, 0.5);
  w.particles().vx[0] = -1e-16 / cfg.step.dt;  // one step moves it 1e-16 left of the seam
  w.step();
  const double x = w.particles().x[0];
  EXPECT_GE(x, cfg.box.x_min);
  EXPECT_LT(x, cfg.box.x_min + cfg.box.width);
}
