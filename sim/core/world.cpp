#include "sim/core/world.hpp"

#include <algorithm>
#include <array>
#include <utility>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "sim/core/contact_kernel.hpp"
#include "sim/core/parallel/kick_drift.hpp"
#include "sim/core/parallel/thread_pool.hpp"
#include "sim/core/parallel/threads.hpp"
#include "sim/core/stop_request.hpp"

namespace crater::sim {

namespace {
template <bool F, bool TD, bool ND, bool L>
void kernel_instance(PairList& list, const KernelBody* body, KernelForce* force, const Kind* kind,
                     const Box& box, const ContactLaw& law, double dt, LedgerSums* sums) {
  accumulate_contact_forces<KernelPolicy<F, TD, ND, L>>(list, body, force, kind, box, law, dt,
                                                        sums);
}

using KernelFn = World::Kernel;

// All instantiations, indexed by [friction][tangential damping][normal damping][ledger].
template <int Bits>
constexpr KernelFn instance_for() {
  return &kernel_instance<(Bits & 8) != 0, (Bits & 4) != 0, (Bits & 2) != 0, (Bits & 1) != 0>;
}
template <int... B>
constexpr std::array<KernelFn, sizeof...(B)> make_table(std::integer_sequence<int, B...>) {
  return {instance_for<B>()...};
}
constexpr auto kKernels = make_table(std::make_integer_sequence<int, 16>{});
}  // namespace

World::World(WorldConfig config) : config_(config), neighbours_(config.step.skin) {
  set_threads(config_.step.threads);
  sim::validate(config_.material.grain, "material.grain");
  sim::validate(config_.material.projectile, "material.projectile");
  if (config_.box.periodic_x && !(config_.box.width > 0.0))
    throw std::invalid_argument("periodic box width must be > 0");
  select_kernel();
}

std::size_t World::add(Kind kind, double x, double y, double r, double density) {
  dirty_ = true;
  resuming_ = false;
  const std::size_t index = p_.add(kind, config_.box.wrap_x(x), y, r, density);
  region_.append();  // it starts moving; frozen grains it touches thaw once it does
  // A new particle is findable by id at once (ids equal indices until a sort).
  if (index_of_id_.size() <= p_.id[index]) index_of_id_.resize(p_.id[index] + 1);
  index_of_id_[p_.id[index]] = static_cast<std::uint32_t>(index);
  return index;
}

void World::set_time_step(double dt) {
  config_.step.dt = dt;
  dirty_ = true;
  resuming_ = false;
}
void World::set_material(const Material& m) {
  sim::validate(m.grain, "material.grain");
  sim::validate(m.projectile, "material.projectile");
  config_.material = m;
  dirty_ = true;
  resuming_ = false;
}
void World::set_effects(const Effects& e) {
  config_.effects = e;
  select_kernel();
}
void World::set_gravity(double g) { config_.gravity = g; }
void World::set_threads(int threads) {
  config_.step.threads = threads;
  threads_ = resolve_threads(threads);
  neighbours_.set_threads(threads_);
}

std::size_t World::bytes() const {
  const auto b = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t total = p_.bytes();
  for (const PairList* list : {&neighbours_.grains(), &neighbours_.large(), &neighbours_.dormant()})
    total += b(list->row_particle) + b(list->row_start) + b(list->partner) + b(list->history);
  total += b(neighbours_.x_at_build()) + b(neighbours_.y_at_build());
  return total + b(body_) + b(force_) + b(index_of_id_) + b(region_.frozen) + contact_.bytes();
}

void World::select_kernel() {
  kernel_ = kKernels[static_cast<std::size_t>(KernelChoice::of(config_.effects).index())];
}

std::string World::kernel_name() const {
  const KernelChoice k = KernelChoice::of(config_.effects);
  std::string name = k.friction ? "friction" : "frictionless";
  if (k.tangential_damping) name += "+tangential_damping";
  name += k.normal_damping ? "+normal_damping" : "+undamped";
  if (k.ledger) name += "+ledger";
  return name;
}

double World::lightest_mobile_mass() const {
  double m_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.inv_mass[i] > 0.0) m_min = std::min(m_min, p_.mass[i]);
  return std::isfinite(m_min) ? m_min : 1.0;  // nothing moves: a grain of mass 1 stands in
}

double World::collision_time() const {
  return sim::collision_time(config_.material.grain, 0.5 * lightest_mobile_mass());
}

void World::validate() const { check_time_step(config_.material, lightest_mobile_mass(), config_.step.dt); }

void World::refresh_id_index() {
  index_of_id_.assign(p_.size(), 0);
  for (std::size_t n = 0; n < p_.size(); ++n) index_of_id_[p_.id[n]] = static_cast<std::uint32_t>(n);
  driven_.clear();
  for (std::size_t n = 0; n < p_.size(); ++n)
    if (p_.kind[n] == Kind::Wall) driven_.push_back(static_cast<std::uint32_t>(n));
}

void World::prepare() {
  if (!dirty_) return;
  validate();
  neighbours_.set_skin(config_.step.skin);
  if (resuming_) {
    // The lists the interrupted run was using: built where it built them
    // (the order of particles has not changed since, a sort being a build).
    Particles at_build = p_;
    at_build.x = resume_x_;
    at_build.y = resume_y_;
    neighbours_.build(at_build, config_.box, neighbours_.remember_springs(p_), region_.mask());
    region_.dormant_elastic = {};  // restore() thawed everything
  } else {
    build_lists();
  }
  // Forces of the current state. No step has been taken, so the evaluation
  // advances no spring (it runs with a zero spring step) and books no
  // dissipation (the sums are restored). It does apply the law: a spring
  // beyond this material's Coulomb cap (a bed prepared with more friction
  // than it is now struck with) is truncated here, once, and kept so, and
  // the elastic energy the ledger starts from is that of the capped springs.
  // Restoring the uncapped springs would let the first step cap them again
  // and book ½ k_t (ξ² − ξ_cap²) as friction that was never in the reference.
  const LedgerSums before = ledger_.sums();
  // A resumed checkpoint keeps the forces and springs it stored: they are
  // what its run evaluated at the end of its last step, from the half-step
  // velocities, which this evaluation (from the full-step ones) cannot
  // reproduce, and its springs were capped by that run's own law.
  std::vector<double> fx, fy, torque, grain_springs, large_springs;
  if (resuming_) {
    fx = p_.fx;
    fy = p_.fy;
    torque = p_.torque;
    grain_springs = neighbours_.grains().history;
    large_springs = neighbours_.large().history;
  }
  compute_and_store_forces(false, 0.0);
  if (resuming_) {
    p_.fx = std::move(fx);
    p_.fy = std::move(fy);
    p_.torque = std::move(torque);
    neighbours_.grains().history = std::move(grain_springs);
    neighbours_.large().history = std::move(large_springs);
    resuming_ = false;
  }
  const PerClass elastic = ledger_.sums().elastic;
  ledger_.sums() = before;
  ledger_.sums().elastic = elastic;
  dirty_ = false;
}

std::size_t World::remove_kind(Kind kind) {
  std::vector<SpringMemory> springs = neighbours_.remember_springs(p_);
  std::vector<std::uint32_t> keep;
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.kind[i] != kind) keep.push_back(static_cast<std::uint32_t>(i));
  const std::size_t removed = p_.size() - keep.size();
  if (removed == 0) return 0;
  thaw_all();
  // New id = rank of the old id among the survivors.
  constexpr std::uint32_t kGone = 0xffffffffu;
  std::vector<std::uint32_t> new_id(p_.size(), kGone);
  for (std::uint32_t i : keep) new_id[p_.id[i]] = 0;
  std::uint32_t next = 0;
  for (auto& n : new_id)
    if (n != kGone) n = next++;
  p_.select(keep);
  for (auto& id : p_.id) id = new_id[id];
  std::vector<SpringMemory> kept;
  for (const SpringMemory& s : springs) {
    const std::uint32_t a = new_id[s.id_a], b = new_id[s.id_b];
    if (a != kGone && b != kGone) kept.push_back({std::min(a, b), std::max(a, b), s.xi});
  }
  std::sort(kept.begin(), kept.end(), spring_order);
  neighbours_.build(p_, config_.box, kept);
  refresh_id_index();
  dirty_ = true;
  resuming_ = false;
  return removed;
}

WorldState World::state() const {
  WorldState s{p_, neighbours_.remember_springs(p_), time_, steps_, {}, {}, builds_since_sort_};
  if (resuming_) {
    s.x_at_build = resume_x_;
    s.y_at_build = resume_y_;
  } else if (!dirty_ && neighbours_.x_at_build().size() == p_.size()) {
    s.x_at_build = neighbours_.x_at_build();
    s.y_at_build = neighbours_.y_at_build();
  } else {  // the next step builds the lists here
    s.x_at_build = p_.x;
    s.y_at_build = p_.y;
  }
  return s;
}

void World::restore(const WorldState& s) {
  p_ = s.particles;
  region_.clear(p_.size());
  time_ = s.time;
  steps_ = s.steps;
  neighbours_.build(p_, config_.box, s.springs);
  refresh_id_index();
  dirty_ = true;  // the next step validates dt and evaluates forces (springs kept)
  resuming_ = false;
}

void World::resume(const WorldState& s) {
  const bool clock = !s.x_at_build.empty() || !s.y_at_build.empty();
  if (clock && (s.x_at_build.size() != s.particles.size() || s.y_at_build.size() != s.particles.size()))
    throw std::invalid_argument("World::resume: the state's x_at_build/y_at_build do not match its " +
                                std::to_string(s.particles.size()) + " particles");
  restore(s);
  resuming_ = true;
  resume_x_ = clock ? s.x_at_build : s.particles.x;  // no clock: as if just built
  resume_y_ = clock ? s.y_at_build : s.particles.y;
  builds_since_sort_ = s.builds_since_sort;
}

void World::rebuild_neighbours() { build_lists(); }

void World::sort_spatially() {
  const std::vector<SpringMemory> springs = neighbours_.remember_springs(p_);
  const std::vector<std::uint32_t> order = neighbours_.grid_order(p_, config_.box);
  p_.permute(order);
  region_.permute(order);
  neighbours_.build(p_, config_.box, springs, region_.mask());
  refresh_id_index();
  if (region_.any()) refresh_region();
  builds_since_sort_ = 0;
}

void World::pack_bodies() {
  const std::size_t n = p_.size();
  body_.resize(n);
  KernelBody* __restrict b = body_.data();
  for (std::size_t i = 0; i < n; ++i)
    b[i] = KernelBody{p_.x[i],     p_.y[i],      p_.vx[i],       p_.vy[i],
                      p_.omega[i], p_.radius[i], p_.inv_mass[i], 0.0};
}

double World::compute_and_store_forces(bool count_work, double kick, bool rim_speeds_stored, bool next) {
  const ClosingKick closing{p_.fx.data(),   p_.fy.data(),       p_.torque.data(),
                            p_.vx.data(),   p_.vy.data(),       p_.omega.data(),
                            p_.mass.data(), p_.inv_mass.data(), p_.inv_inertia.data(),
                            config_.effects.gravity ? config_.gravity : 0.0, kick};
  double moved_next = 0.0;
  if (region_.any()) {
    // Frozen grains are out of the kick (their force is taken when they
    // thaw): the kick goes over the moving grains after the forces.
    compute_contact_forces(count_work, nullptr, rim_speeds_stored, false);
    const std::vector<std::uint32_t>& moving = region_.moving;
    parallel_for(threads_, moving.size(), items_per_thread(), [&](std::size_t begin, std::size_t end, int) {
      for (std::size_t k = begin; k < end; ++k) closing.apply(moving[k], force_[moving[k]]);
    });
  } else if (pull_ || pull_applied_) {
    // A hand adds its force between the contact forces and the kick.
    compute_contact_forces(count_work, nullptr, rim_speeds_stored, false);
    apply_pull(count_work);
    parallel_for(threads_, p_.size(), items_per_thread(), [&](std::size_t begin, std::size_t end, int) {
      for (std::size_t i = begin; i < end; ++i) closing.apply(i, force_[i]);
    });
  } else {
    moved_next = compute_contact_forces(count_work, &closing, rim_speeds_stored, next);
  }
  if (config_.viscous_damping > 0.0 && kick > 0.0) apply_viscous_damping();
  return moved_next;
}

void World::set_pull(const std::optional<Pull>& pull) {
  if (pull && config_.effects.freeze_at_rest)
    throw std::logic_error("World::set_pull: a frozen grain cannot be held (effects.freeze_at_rest)");
  if (pull && pull->id >= p_.size()) throw std::out_of_range("World::set_pull: no particle of id " + std::to_string(pull->id));
  pull_ = pull;
}

void World::apply_pull(bool count_work) {
  // The hand's force now, on the half-step velocity the forces are taken at.
  AppliedPull now;
  if (pull_) {
    const std::uint32_t i = index_of(pull_->id);
    const double m = p_.inv_mass[i] > 0.0 ? p_.mass[i] : 0.0;  // an immobile particle is not moved by hand
    now = {pull_->id, m * (pull_->stiffness * (pull_->x - p_.x[i]) - pull_->damping * p_.vx[i]),
           m * (pull_->stiffness * (pull_->y - p_.y[i]) - pull_->damping * p_.vy[i])};
    force_[i].fx += now.fx;
    force_[i].fy += now.fy;
  }
  // Its work over the step: the mean of the force the opening kick applied
  // (the last one) and this one's, each on its particle's displacement.
  if (count_work && config_.effects.energy_ledger) {
    double work = 0.0;
    const auto on = [&](const AppliedPull& f) {
      const std::uint32_t i = index_of(f.id);
      work += 0.5 * (f.fx * p_.vx[i] + f.fy * p_.vy[i]) * config_.step.dt;
    };
    if (pull_applied_) on(*pull_applied_);
    if (pull_) on(now);
    ledger_.sums().external_work += work;
  }
  if (pull_) pull_applied_ = now;
  else pull_applied_.reset();
}

bool World::keeps_contact_forces(bool closing) const {
  // The contact forces are kept apart from gravity only for those who read
  // them: the frozen-region kick, freezing and thawing, the driven walls'
  // work. Otherwise the closing kick alone takes them (32 bytes a grain saved).
  return !closing || config_.effects.freeze_at_rest || (config_.effects.energy_ledger && !driven_.empty());
}

bool World::can_chain() const {
  // Each of these acts between the closing kick and the next opening kick:
  // viscous damping, the active region (its update, a frozen region's own
  // kick), the health check (of the state at the end of the step), and
  // whoever reads the contact forces kept apart after the pass.
  const bool health_due = config_.step.health.every > 0 && (steps_ + 1) % config_.step.health.every == 0;
  return !region_.any() && !pull_ && !pull_applied_ && !keeps_contact_forces(true) && !(config_.viscous_damping > 0.0) &&
         !health_due;
}

double World::compute_contact_forces(bool count_work, const ClosingKick* closing, bool rim_speeds_stored, bool next) {
  const std::size_t n = p_.size();
  LedgerSums* sums = config_.effects.energy_ledger ? &ledger_.sums() : nullptr;
  const bool keep = keeps_contact_forces(closing != nullptr);
  if (keep) force_.resize(n);  // every entry is written
  if (sums) sums->elastic.fill(0.0);
  KickDrift next_kick_drift;
  if (next) {
    next_kick_drift = kick_drift_of(p_, neighbours_.x_at_build().data(), neighbours_.y_at_build().data(),
                                    config_.box, config_.step.dt);
    next_kick_drift.spin = contact_.spin_buffer(n);
  }
  // Without a step (count_work false: the state's own forces) the springs do
  // not advance: ξ at this instant, not ξ + v_t dt.
  const double spring_dt = count_work ? config_.step.dt : 0.0;
  ForcePass pass;
  pass.kernel = KernelChoice::of(config_.effects);
  pass.box = &config_.box;
  pass.material = &config_.material;
  pass.dt = spring_dt;
  pass.threads = threads_;
  pass.ledger = sums;
  pass.out = keep ? force_.data() : nullptr;
  pass.closing = closing;
  pass.next = next ? &next_kick_drift : nullptr;
  pass.rim_speeds_stored = rim_speeds_stored;
  const double moved_next = contact_.compute(neighbours_, p_, pass);
  if (sums && region_.any())  // frozen pairs store what they stored when last evaluated
    for (int c = 0; c < kNumContactClasses; ++c) sums->elastic[c] += region_.dormant_elastic[c];
  if (sums) {
    // Work done on the system by driven walls: minus the contact force on the
    // wall grain times its prescribed displacement, with the force averaged
    // over the step (trapezoid), as the grains feel it through the two kicks.
    // The previous force is kept by stable id, so reordering cannot mix it up.
    driven_force_.resize(2 * n, 0.0);
    for (const std::uint32_t w : driven_) {
      double* previous = &driven_force_[2 * p_.id[w]];
      const KernelForce& f = force_[w];
      const double fxm = 0.5 * (f.fx + previous[0]);
      const double fym = 0.5 * (f.fy + previous[1]);
      if (count_work) sums->boundary_work -= (fxm * p_.vx[w] + fym * p_.vy[w]) * config_.step.dt;
      previous[0] = f.fx;
      previous[1] = f.fy;
    }
  }
  return moved_next;
}

void World::apply_viscous_damping() {
  // Background drag for bed preparation (like LAMMPS's fix viscous): every
  // mobile velocity decays as exp(−c dt) per step. What it removes is booked
  // as drag dissipation, so the ledger still closes.
  const double factor = std::exp(-config_.viscous_damping * config_.step.dt);
  const double lost = 1.0 - factor * factor;
  double removed = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.inv_mass[i] == 0.0) continue;
    removed += 0.5 * lost *
               (p_.mass[i] * (p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i]) +
                p_.inertia[i] * p_.omega[i] * p_.omega[i]);
    p_.vx[i] *= factor;
    p_.vy[i] *= factor;
    p_.omega[i] *= factor;
  }
  if (config_.effects.energy_ledger) ledger_.sums().drag_dissipation += removed;
}

double World::kick_drift(bool& rim_speeds_stored) {
  KickDrift s = kick_drift_of(p_, neighbours_.x_at_build().data(), neighbours_.y_at_build().data(), config_.box,
                              config_.step.dt);
  // Each range's largest squared displacement; their maximum is the same whatever the cut.
  worst_of_.assign(static_cast<std::size_t>(std::max(threads_, 1)), 0.0);
  const bool some_frozen = region_.any();  // then only the moving grains, by index
  const std::uint32_t* moving = region_.moving.data();
  rim_speeds_stored = !some_frozen;  // frozen grains' ω is zeroed outside the kick-drift: ContactForces makes ω r
  if (rim_speeds_stored) s.spin = contact_.spin_buffer(p_.size());
  parallel_for(threads_, some_frozen ? region_.moving.size() : p_.size(), items_per_thread(),
               [&](std::size_t begin, std::size_t end, int t) {
                 worst_of_[static_cast<std::size_t>(t)] = some_frozen
                                                              ? kick_drift_indexed(s, moving + begin, end - begin)
                                                              : sim::kick_drift(s, begin, end);
               });
  return *std::max_element(worst_of_.begin(), worst_of_.end());
}

void World::step() {
  prepare();
  bool rim_speeds_stored = true;
  if (kick_drift_done_) ++fused_kick_drifts_;
  const double moved_sq = kick_drift_done_ ? kick_drift_moved_ : kick_drift(rim_speeds_stored);
  kick_drift_done_ = false;
  if (moved_sq > neighbours_.rebuild_threshold_sq()) {
    ++builds_since_sort_;
    if (config_.sort_every_builds > 0 &&
        builds_since_sort_ >= static_cast<std::uint64_t>(config_.sort_every_builds)) {
      sort_spatially();
      rim_speeds_stored = false;  // the particles were reordered, their ω r was not
    } else {
      rebuild_neighbours();
    }
  }
  // Within run(), this step's pass 2 may also do the next step's kick-drift
  // (velocity Verlet's closing and opening half kicks back to back, the
  // drift behind them) while each particle's state is in cache: one sweep
  // over the particles a step instead of two. The same operations on the
  // same numbers, so the same bits as step() after step().
  const bool next = chain_next_ && can_chain();
  const double moved_next = compute_and_store_forces(true, 0.5 * config_.step.dt, rim_speeds_stored, next);
  if (next) kick_drift_done_ = true, kick_drift_moved_ = moved_next;
  time_ += config_.step.dt;
  ++steps_;
  if (config_.effects.freeze_at_rest) update_active_region();
  if (config_.step.health.every > 0 && steps_ % config_.step.health.every == 0) check_health();
}

void World::check_health() const {
  const std::optional<HealthProblem> problem = find_health_problem(p_, neighbours_, config_.box, config_.material, config_.step.health);
  if (!problem) return;
  throw HealthError(*problem, health_report(*problem, p_, neighbours_, config_.box, config_.material, steps_, time_),
                    "health check failed at step " + std::to_string(steps_) + " (t = " + std::to_string(time_) +
                        "): " + problem->what);
}

void World::run(std::uint64_t n) {
  struct Unchain {  // however run ends, a step() called later is on its own
    bool& chain;
    ~Unchain() { chain = false; }
  } unchain{chain_next_};
  for (std::uint64_t s = 0; s < n; ++s) {
    // A stop request ends the run after a whole step: decided before the
    // step, so it fuses no kick-drift of a step that will not follow.
    // The countdown runs across calls, so runs of a few steps are checked too.
    const bool check = --steps_to_stop_check_ == 0;
    if (check) steps_to_stop_check_ = kStopCheckSteps;
    const bool stop_after = check && stop_requested();
    chain_next_ = s + 1 < n && !stop_after;
    step();
    if (stop_after) return;
  }
}

void World::reset_ledger() {
  prepare();
  const double g = config_.effects.gravity ? config_.gravity : 0.0;
  ledger_.reset(p_, 0.0, -g);
}

EnergyReport World::energy() const {
  const double g = config_.effects.gravity ? config_.gravity : 0.0;
  return ledger_.report(p_, 0.0, -g);
}

}  // namespace crater::sim
