#include "sim/protocols/bed_preparation.hpp"
#include "sim/core/contact_walk.hpp"
#include "sim/core/fixed_row.hpp"
#include "sim/protocols/surface.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace crater::sim {

namespace {

constexpr int kObserveEvery = 500;  // steps between observer calls
constexpr double kTargetCheck = 0.5;  // shear time between checks of the target packing [sqrt(d_g/g)]

// Where the protocol is: its steps and the measurements it decided on. A
// continued preparation (PreparationResume) replays the protocol without
// stepping up to the stopped run's step, answering each measurement from the
// stopped run's record, and there takes that run's state; from then on it
// steps, measures and records as a fresh one.
class ProtocolClock {
 public:
  ProtocolClock(World& w, const PreparationResume* resume) : w_(w), resume_(resume) {}
  bool replaying() const { return resume_ != nullptr && !resumed_; }
  // Before a protocol step: true if the stopped run took it already (then
  // nothing is stepped); the last of those steps brings in its state.
  bool skip_step() {
    if (!replaying()) return false;
    if (++progress_.steps_done == resume_->progress.steps_done) take_over();
    return true;
  }
  void stepped() { ++progress_.steps_done; }
  // A measurement the protocol decides on.
  template <class Measure>
  double reading(Measure&& measure) {
    const std::size_t k = progress_.readings.size();
    const double value = replaying() && k < resume_->progress.readings.size() ? resume_->progress.readings[k] : measure();
    progress_.readings.push_back(value);
    return value;
  }
  // The rough wall while it exists (its speed is part of the progress).
  void set_wall_speed(double* speed) { wall_speed_ = speed; }
  PreparationProgress progress() const {
    PreparationProgress p = progress_;
    p.wall_speed = wall_speed_ ? *wall_speed_ : 0.0;
    return p;
  }

 private:
  void take_over() {
    w_.resume(resume_->state);
    if (wall_speed_) *wall_speed_ = resume_->progress.wall_speed;
    resumed_ = true;
  }
  World& w_;
  const PreparationResume* resume_;
  bool resumed_ = false;
  PreparationProgress progress_;
  double* wall_speed_ = nullptr;
};

// What a phase reports to: the progress observer (and the checkpoint hook)
// every kObserveEvery steps, the sampler after every step; none of them for
// the steps a continued preparation replays.
struct PhaseHooks {
  const PreparationObserver& observer;
  const PreparationSampler& sampler;
  const PreparationCheckpointHook& at_check;
  ProtocolClock& clock;
  void end(const std::string& phase, const World& w) const {
    if (sampler && !clock.replaying()) sampler(phase, true, w);
  }
};

// Runs `duration` of simulated time, calling `each_step` before every step.
// Returns false if interrupted.
template <class EachStep>
bool run_phase(World& w, double duration, const std::string& phase, const PhaseHooks& hooks,
               EachStep&& each_step) {
  const auto steps = static_cast<std::uint64_t>(std::llround(duration / w.dt()));
  for (std::uint64_t s = 0; s < steps; ++s) {
    if (hooks.clock.skip_step()) continue;
    each_step();
    w.step();
    hooks.clock.stepped();
    if (hooks.sampler) hooks.sampler(phase, false, w);
    if ((s + 1) % kObserveEvery != 0) continue;
    if (hooks.at_check) hooks.at_check(w, hooks.clock.progress());
    if (hooks.observer && !hooks.observer(phase, w)) return false;
  }
  return true;
}
bool run_phase(World& w, double duration, const std::string& phase, const PhaseHooks& hooks) {
  return run_phase(w, duration, phase, hooks, [] {});
}

double highest_grain_top(const Particles& p) {
  double top = -HUGE_VAL;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Grain) top = std::max(top, p.y[i] + p.radius[i]);
  return top;
}

// Triangular lattice of pitch d_max: the densest start that cannot overlap.
// Each grain gets a small random offset inside its site and a random velocity
// so that the pile does not remember the lattice.
void insert_lattice(World& w, const BedSpec& bed, double y0, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> diameter(bed.diameter_min, bed.diameter_max);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double site = bed.diameter_max * 1.001;
  const int per_row = std::max(1, static_cast<int>(std::floor(bed.width / site)));
  const double pitch = bed.width / per_row;
  const double row_height = std::sqrt(3.0) / 2.0 * pitch;
  for (int k = 0; k < bed.n_grains; ++k) {
    const int row = k / per_row, col = k % per_row;
    const double d = diameter(rng);
    const double play = 0.5 * (pitch - d) * 0.5;  // stays inside the site's circle
    const double x = (col + 0.5 + 0.5 * (row % 2)) * pitch + play * unit(rng);
    const double y = y0 + 0.5 * pitch + row * row_height + play * unit(rng);
    const auto i = w.add(Kind::Grain, x, y, 0.5 * d);
    w.particles().vx[i] = 0.3 * unit(rng);
    w.particles().vy[i] = 0.3 * unit(rng);
  }
}

// Random sequential addition into a region sized for `insertion_packing`:
// every grain at a uniformly random spot that overlaps nobody.
void insert_random(World& w, const BedSpec& bed, double y0, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> diameter(bed.diameter_min, bed.diameter_max);
  const double mean_d2 = (bed.diameter_min * bed.diameter_min + bed.diameter_min * bed.diameter_max +
                          bed.diameter_max * bed.diameter_max) / 3.0;
  const double area = bed.n_grains * std::numbers::pi / 4.0 * mean_d2;
  const double height = area / (bed.width * bed.insertion_packing);
  std::uniform_real_distribution<double> ux(0.0, bed.width), uy(y0, y0 + height);
  // A grid of cells one maximum diameter wide for the overlap checks.
  const double cell = bed.diameter_max;
  const int nx = std::max(1, static_cast<int>(bed.width / cell));
  const int ny = static_cast<int>(height / cell) + 2;
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(nx * ny));
  const Box& box = w.config().box;
  auto cell_of = [&](double x, double y) {
    const int cx = std::clamp(static_cast<int>(x / (bed.width / nx)), 0, nx - 1);
    const int cy = std::clamp(static_cast<int>((y - y0) / cell), 0, ny - 1);
    return std::pair{cx, cy};
  };
  const Particles& p = w.particles();
  for (int k = 0; k < bed.n_grains; ++k) {
    const double r = 0.5 * diameter(rng);
    for (int attempt = 0;; ++attempt) {
      if (attempt > 100000)
        throw std::runtime_error("random insertion could not place grain " + std::to_string(k) +
                                 ": insertion_packing is too high for random placement (try <= 0.45)");
      const double x = ux(rng), y = std::clamp(uy(rng), y0 + r, y0 + height - r);
      const auto [cx, cy] = cell_of(x, y);
      bool free = true;
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dx = -1; dx <= 1 && free; ++dx) {
          const int gy = cy + dy;
          if (gy < 0 || gy >= ny) continue;
          const int gx = (cx + dx + nx) % nx;
          for (std::uint32_t j : grid[static_cast<std::size_t>(gy * nx + gx)]) {
            const double ddx = box.wrap_dx(x - p.x[j]), ddy = y - p.y[j];
            const double reach = r + p.radius[j];
            if (ddx * ddx + ddy * ddy < reach * reach) {
              free = false;
              break;
            }
          }
        }
      if (!free) continue;
      const auto i = static_cast<std::uint32_t>(w.add(Kind::Grain, x, y, r));
      grid[static_cast<std::size_t>(cy * nx + cx)].push_back(i);
      break;
    }
  }
}

// The rough wall: a rigid row of glued grains whose vertical motion is
// load-controlled (mass M, load P·W downward, contact forces upward, a light
// damping so it settles instead of rattling) and whose horizontal motion is
// prescribed. Its grains are immobile particles moved by their velocity.
class RoughWall {
 public:
  RoughWall(World& w, const BedSpec& bed, const PreparationProtocol& prot, ProtocolClock& clock)
      : w_(w), clock_(clock), load_(prot.wall_pressure * bed.width), mass_(prot.wall_mass) {
    const double y = highest_grain_top(w.particles()) + 0.5 + 0.05;
    const int n = std::max(1, static_cast<int>(std::floor(bed.width / 1.0)));
    for (int k = 0; k < n; ++k) ids_.push_back(static_cast<std::uint32_t>(w.add(Kind::Wall, (k + 0.5) * bed.width / n, y, 0.5)));
    clock_.set_wall_speed(&vy_);
  }
  ~RoughWall() { clock_.set_wall_speed(nullptr); }
  RoughWall(const RoughWall&) = delete;
  RoughWall& operator=(const RoughWall&) = delete;

  // Load-controlled vertical motion (called before each step).
  void press(double shear_velocity) {
    double contact = 0.0;
    for (std::uint32_t id : ids_) contact += w_.particles().fy[w_.index_of(id)];
    // While it touches the bed a light damping (rate kWallDamping) keeps the
    // wall from bouncing on the grain springs; in free flight it just falls.
    const double damping = contact > 0.0 ? kWallDamping : 0.0;
    const double accel = (contact - load_) / mass_ - damping * vy_;
    vy_ += accel * w_.dt();
    set_velocity(shear_velocity, vy_);
  }
  // Prescribed lift (ignores the load).
  void lift(double vy) {
    vy_ = 0.0;
    set_velocity(0.0, vy);
  }

 private:
  void set_velocity(double vx, double vy) {
    Particles& p = w_.particles();
    for (std::uint32_t id : ids_) {
      const auto i = w_.index_of(id);
      p.vx[i] = vx;
      p.vy[i] = vy;
    }
  }
  static constexpr double kWallDamping = 5.0;  // [sqrt(g/d_g)]
  World& w_;
  ProtocolClock& clock_;
  double load_, mass_, vy_ = 0.0;
  std::vector<std::uint32_t> ids_;
};

double kinetic_per_grain(const Particles& p) {
  double k = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Grain) continue;
    k += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) +
         0.5 * p.inertia[i] * p.omega[i] * p.omega[i];
    ++n;
  }
  return n > 0 ? k / n : 0.0;
}

}  // namespace

BedDiagnostics measure_bed(const World& world) {
  const Particles& p = world.particles();
  const Box& box = world.config().box;
  BedDiagnostics d;
  for (Kind k : p.kind) d.n_grains += k == Kind::Grain ? 1 : 0;
  const SurfaceStats surface = surface_stats(surface_profile(p, box), box);
  d.surface_height = surface.mean;
  d.surface_roughness = surface.roughness;
  // Packing fraction per 5-wide horizontal bin, each disk counted in the bin
  // of its centre, and in the bulk slab away from floor and surface.
  const double y_floor = floor_top(p);
  constexpr double kBin = 5.0;
  const int bins = std::max(1, static_cast<int>(std::ceil((d.surface_height - y_floor) / kBin)));
  std::vector<double> area(static_cast<std::size_t>(bins), 0.0);
  const double bulk_lo = y_floor + 10.0, bulk_hi = d.surface_height - 10.0;
  double bulk_area = 0.0, total_area = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Grain) continue;
    const double a = std::numbers::pi * p.radius[i] * p.radius[i];
    const int b = static_cast<int>(std::floor((p.y[i] - y_floor) / kBin));
    if (b >= 0 && b < bins) area[static_cast<std::size_t>(b)] += a;
    if (p.y[i] >= bulk_lo && p.y[i] < bulk_hi) bulk_area += a;
    total_area += a;
  }
  for (int b = 0; b < bins; ++b) {
    d.packing_height.push_back(y_floor + (b + 0.5) * kBin);
    d.packing_profile.push_back(area[static_cast<std::size_t>(b)] / (box.width * kBin));
  }
  // A bed too thin for that slab has no bulk away from floor and surface: its
  // packing is that of the whole bed, every grain over floor to surface.
  if (bulk_hi > bulk_lo)
    d.packing_bulk = bulk_area / (box.width * (bulk_hi - bulk_lo));
  else if (d.surface_height > y_floor)
    d.packing_bulk = total_area / (box.width * (d.surface_height - y_floor));
  // Contacts and overlaps from the neighbour lists (valid between steps).
  std::vector<int> contacts(p.size(), 0);
  for_each_contact(world, [&](const ListedPair& c) {
    ++contacts[c.i];
    ++contacts[c.j];
    d.max_overlap = std::max(d.max_overlap, c.overlap);
  });
  long total = 0, total_nr = 0, nonrattlers = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Grain) continue;
    total += contacts[i];
    if (contacts[i] >= 2) {
      total_nr += contacts[i];
      ++nonrattlers;
    }
  }
  if (d.n_grains > 0) d.coordination = static_cast<double>(total) / d.n_grains;
  if (nonrattlers > 0) d.coordination_nonrattlers = static_cast<double>(total_nr) / static_cast<double>(nonrattlers);
  d.kinetic_per_grain = kinetic_per_grain(p);
  return d;
}

double planned_duration(const PreparationProtocol& prot) {
  double t = prot.pour_time + prot.relax_drag_time;
  if (prot.compaction) t += prot.press_time + prot.shear_time + prot.taps * prot.tap_period;
  return t;
}

PreparedBed prepare_bed(const BedSpec& bed, const PreparationProtocol& prot,
                        const Material& material, const Effects& effects,
                        const PreparationObserver& observer, const PreparationSampler& sampler,
                        const PreparationResume* resume, const PreparationCheckpointHook& at_check) {
  WorldConfig cfg;
  cfg.box = Box{.periodic_x = true, .x_min = 0.0, .width = bed.width};
  cfg.material = material;
  cfg.effects = effects;
  cfg.effects.gravity = true;
  cfg.effects.energy_ledger = false;
  // Every phase of a preparation moves the whole bed (pour, press, shear,
  // taps), and its end is judged by the kinetic energy of every grain.
  cfg.effects.freeze_at_rest = false;
  cfg.step = prot.step;
  PreparedBed out{World(cfg), {}, {}, false, {}};
  World& w = out.world;
  ProtocolClock clock(w, resume);
  const PhaseHooks hooks{observer, sampler, at_check, clock};
  std::mt19937_64 rng(bed.seed);

  add_fixed_row(w, 0.0, bed.floor_diameter);
  const double y0 = 0.5 * bed.floor_diameter;
  if (bed.insertion == "random")
    insert_random(w, bed, y0, rng);
  else
    insert_lattice(w, bed, y0, rng);
  w.sort_spatially();
  hooks.end("insertion", w);

  auto interrupted = [&](bool ok) {
    out.interrupted = !ok;
    out.progress = clock.progress();
    return out.interrupted;
  };
  // The pour at its own friction; the material's μ from then on.
  Material pour_material = material;
  pour_material.grain.mu = prot.pour_mu;
  w.set_material(pour_material);
  if (interrupted(run_phase(w, prot.pour_time, "pour", hooks))) return out;
  hooks.end("pour", w);
  w.set_material(material);

  CompactionRecord& record = out.compaction;
  record.target = prot.target_packing;
  record.after_pour = clock.reading([&] { return measure_bed(w).packing_bulk; });
  record.at_stop = record.after_pour;
  record.stopped_after = "pour";
  // True once the bulk packing has reached the target (never without one).
  const auto at_target = [&](const std::string& stage) {
    if (!(prot.target_packing > 0.0)) return false;
    record.at_stop = clock.reading([&] { return measure_bed(w).packing_bulk; });
    record.stopped_after = stage;
    return record.at_stop >= prot.target_packing;
  };
  const bool compact = prot.compaction && !(prot.target_packing > 0.0 && record.after_pour >= prot.target_packing);
  if (compact) {
    RoughWall wall(w, bed, prot, clock);
    const auto compaction = [&]() -> bool {  // false: interrupted; returns at the target
      if (interrupted(run_phase(w, prot.press_time, "press", hooks, [&] { wall.press(0.0); }))) return false;
      hooks.end("press", w);
      if (at_target("press")) return true;
      for (double t = 0.0; t < prot.shear_time - 1e-9; t += kTargetCheck) {
        const double chunk = std::min(kTargetCheck, prot.shear_time - t);
        if (interrupted(run_phase(w, chunk, "shear", hooks, [&] { wall.press(prot.shear_velocity); })))
          return false;
        if (at_target("shear")) {
          hooks.end("shear", w);
          return true;
        }
      }
      hooks.end("shear", w);
      // Each tap: lift by the amplitude in a quarter period, then the loaded
      // wall falls back and presses for the rest of the period.
      const double lift_time = 0.25 * prot.tap_period;
      for (int t = 0; t < prot.taps; ++t) {
        const std::string phase = "tap " + std::to_string(t + 1) + "/" + std::to_string(prot.taps);
        if (interrupted(run_phase(w, lift_time, phase, hooks,
                                  [&] { wall.lift(prot.tap_amplitude / lift_time); })))
          return false;
        if (interrupted(run_phase(w, prot.tap_period - lift_time, phase, hooks,
                                  [&] { wall.press(0.0); })))
          return false;
        hooks.end(phase, w);
        if (at_target("tap " + std::to_string(t + 1))) return true;
      }
      if (!(prot.target_packing > 0.0)) record.at_stop = clock.reading([&] { return measure_bed(w).packing_bulk; });
      record.stopped_after = "protocol end";
      return true;
    };
    if (!compaction()) return out;
    w.remove_kind(Kind::Wall);
    hooks.end("wall removed", w);
  }
  record.reached = prot.target_packing > 0.0 && record.at_stop >= prot.target_packing;

  w.set_viscous_damping(prot.relax_drag);
  if (interrupted(run_phase(w, prot.relax_drag_time, "relax (drag)", hooks))) return out;
  hooks.end("relax (drag)", w);
  w.set_viscous_damping(0.0);
  // Free relaxation until the kinetic energy per grain is below the threshold.
  const double chunk = 0.25;
  for (double t = 0.0; t < prot.max_relax_time; t += chunk) {
    if (clock.reading([&] { return kinetic_per_grain(w.particles()); }) < prot.ke_threshold) break;
    if (interrupted(run_phase(w, chunk, "relax", hooks))) return out;
  }
  if (clock.replaying())
    throw std::invalid_argument("prepare_bed: the preparation to continue stopped at protocol step " +
                                std::to_string(resume->progress.steps_done) + ", past this protocol's last");
  hooks.end("relax", w);
  out.progress = clock.progress();
  out.diagnostics = measure_bed(w);
  out.diagnostics.reached_rest = out.diagnostics.kinetic_per_grain < prot.ke_threshold;
  return out;
}

}  // namespace crater::sim
