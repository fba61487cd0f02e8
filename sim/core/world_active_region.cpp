// World's active region (active_region.hpp): freezing grains at rest and
// thawing them when something reaches them.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "sim/core/world.hpp"

namespace crater::sim {

void ActiveRegion::clear(std::size_t n) {
  frozen.assign(n, 0);
  quiet_checks.assign(n, 0);
  ref_fx.assign(n, 0.0);
  ref_fy.assign(n, 0.0);
  ref_scale.assign(n, 0.0);
  moving.clear();
  frontier.clear();
  frontier_grains.clear();
  wall_touched.clear();
  dormant_force.clear();
  dormant_elastic = {};
  stats.frozen = 0;
}

void ActiveRegion::append() {
  frozen.push_back(0);
  quiet_checks.push_back(0);
  ref_fx.push_back(0.0);
  ref_fy.push_back(0.0);
  ref_scale.push_back(0.0);
}

void ActiveRegion::permute(const std::vector<std::uint32_t>& order) {
  if (frozen.size() != order.size()) return clear(order.size());
  const auto apply = [&](auto& v) {
    auto out = v;
    for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
    v.swap(out);
  };
  apply(frozen);
  apply(quiet_checks);
  apply(ref_fx);
  apply(ref_fy);
  apply(ref_scale);
}

namespace {
// How far (in neighbour layers) a grain must be from any motion to freeze.
constexpr int kQuietLayers = 2;

// Speed of a particle's fastest point: |v| + |ω| r.
double speed(const Particles& p, std::size_t i) {
  return std::hypot(p.vx[i], p.vy[i]) + std::fabs(p.omega[i]) * p.radius[i];
}

template <class F>
void for_each_pair(const PairList& list, F&& f) {
  for (std::size_t r = 0; r < list.rows(); ++r) {
    const std::uint32_t i = list.row_particle[r];
    for (std::uint32_t k = list.row_start[r]; k < list.row_start[r + 1]; ++k) f(i, list.partner[k]);
  }
}
}  // namespace

void World::thaw_all() {
  region_.clear(p_.size());
  neighbours_.dormant().clear();
}

void World::build_lists() {
  neighbours_.build(p_, config_.box, region_.mask());
  refresh_id_index();
  if (region_.any())
    refresh_region();
  else
    region_.dormant_elastic = {};
}

void World::reroute_region() {
  neighbours_.reroute(p_, region_.mask());
  ++region_.stats.rebuilds;
  if (region_.any())
    refresh_region();
  else
    region_.dormant_elastic = {};
}

void World::refresh_region() {
  const std::size_t n = p_.size();
  ActiveRegion& a = region_;
  a.moving.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (!a.frozen[i]) a.moving.push_back(static_cast<std::uint32_t>(i));
  a.frontier.clear();
  a.frontier_grains.clear();
  std::vector<std::uint8_t> listed(n, 0);
  const auto frontier_pair = [&](std::uint32_t i, std::uint32_t j) {
    if (a.frozen[i] == a.frozen[j]) return;
    const std::uint32_t f = a.frozen[i] ? i : j, other = a.frozen[i] ? j : i;
    a.frontier.emplace_back(f, other);
    if (!listed[f]) listed[f] = 1, a.frontier_grains.push_back(f);
  };
  for_each_pair(neighbours_.grains(), frontier_pair);
  for_each_pair(neighbours_.large(), frontier_pair);
  // A wall grain is immobile, so the lists file its pairs with frozen grains
  // as dormant; but it is driven: those grains thaw at the end of the step.
  a.wall_touched.clear();
  for_each_pair(neighbours_.dormant(), [&](std::uint32_t i, std::uint32_t j) {
    if (p_.kind[i] == Kind::Wall && a.frozen[j]) a.wall_touched.push_back(j);
    if (p_.kind[j] == Kind::Wall && a.frozen[i]) a.wall_touched.push_back(i);
  });
  // Pairs of two still particles: their force is constant while both stay,
  // so it is evaluated here, once. Both sides are at rest, so v_n = v_t = 0:
  // the evaluation dissipates nothing and leaves the springs as they are
  // (save one that has opened or must slide, booked as in any step).
  a.dormant_force.assign(n, KernelForce{0.0, 0.0, 0.0, 0.0});
  pack_bodies();  // the scalar kernel reads packed bodies
  LedgerSums local;
  const bool ledger = config_.effects.energy_ledger;
  kernel_(neighbours_.dormant(), body_.data(), a.dormant_force.data(), p_.kind.data(), config_.box,
          config_.material.grain, config_.step.dt, ledger ? &local : nullptr);
  a.dormant_elastic = local.elastic;
  if (ledger)
    for (int c = 0; c < kNumContactClasses; ++c) {
      ledger_.sums().normal_dissipation[c] += local.normal_dissipation[c];
      ledger_.sums().tangential_dissipation[c] += local.tangential_dissipation[c];
    }
}

bool World::thaw_where_disturbed() {
  ActiveRegion& a = region_;
  const Effects& e = config_.effects;
  const double g = e.gravity ? config_.gravity : 0.0;
  std::vector<std::uint32_t> thaw = a.wall_touched;
  for (const auto& [f, other] : a.frontier)
    if (speed(p_, other) > e.thaw_speed) thaw.push_back(f);
  const std::size_t by_speed = thaw.size();
  for (const std::uint32_t f : a.frontier_grains) {
    const double fx = force_[f].fx + a.dormant_force[f].fx, fy = force_[f].fy + a.dormant_force[f].fy;
    if (std::hypot(fx - a.ref_fx[f], fy - a.ref_fy[f]) > e.thaw_force_fraction * a.ref_scale[f])
      thaw.push_back(f);
  }
  if (thaw.empty()) return false;
  for (std::size_t k = 0; k < thaw.size(); ++k) {
    const std::uint32_t f = thaw[k];
    if (!a.frozen[f]) continue;  // listed twice
    if (k >= by_speed) ++a.stats.thaws_by_force;
    a.frozen[f] = 0;
    a.quiet_checks[f] = 0;
    --a.stats.frozen;
    ++a.stats.thaws;
    // Its force now: what the moving partners exerted this step plus the
    // still ones' (constant), and gravity; its velocity is zero.
    p_.fx[f] = force_[f].fx + a.dormant_force[f].fx;
    p_.fy[f] = force_[f].fy + a.dormant_force[f].fy - p_.mass[f] * g;
    p_.torque[f] = force_[f].torque + a.dormant_force[f].torque;
  }
  return true;
}

bool World::freeze_quiet_grains() {
  ActiveRegion& a = region_;
  const Effects& e = config_.effects;
  const std::size_t n = p_.size();
  const double v_rest = e.freeze_speed;
  // A grain is quiet if nothing within kQuietLayers neighbour layers moves
  // faster than v_rest: the quiet grains between a frozen region and the
  // motion are a buffer, so a disturbance that dies out in it thaws nothing.
  std::vector<std::uint8_t> loud(n, 0);
  // A driven wall grain is loud whatever its velocity now: it may move at any step.
  for (std::size_t i = 0; i < n; ++i)
    loud[i] = p_.kind[i] == Kind::Wall || (!a.frozen[i] && !(speed(p_, i) < v_rest));
  std::vector<std::uint8_t> loud_near = loud;
  for (int layer = 0; layer < kQuietLayers; ++layer) {
    std::vector<std::uint8_t> grown = loud_near;
    const auto mark = [&](std::uint32_t i, std::uint32_t j) {
      grown[i] |= loud_near[j];
      grown[j] |= loud_near[i];
    };
    for_each_pair(neighbours_.grains(), mark);
    for_each_pair(neighbours_.large(), mark);
    loud_near.swap(grown);
  }
  // The contact forces each grain carries, Σ k_n δ (what a thaw by force is
  // measured against); the dormant pairs of frozen neighbours count too.
  std::vector<double> carried(n, 0.0);
  const Box& box = config_.box;
  const auto carry = [&](const PairList& list, double kn) {
    for_each_pair(list, [&](std::uint32_t i, std::uint32_t j) {
      const double dx = box.wrap_dx(p_.x[i] - p_.x[j]), dy = p_.y[i] - p_.y[j];
      const double overlap = p_.radius[i] + p_.radius[j] - std::sqrt(dx * dx + dy * dy);
      if (overlap <= 0.0) return;
      carried[i] += kn * overlap;
      carried[j] += kn * overlap;
    });
  };
  carry(neighbours_.grains(), config_.material.grain.kn);
  carry(neighbours_.large(), config_.material.projectile.kn);
  const double g = e.gravity ? config_.gravity : 0.0;
  std::vector<std::uint8_t> large(n, 0);
  for (const std::uint32_t L : neighbours_.large_particles()) large[L] = 1;
  bool froze = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (a.frozen[i] || p_.kind[i] != Kind::Grain || large[i]) continue;
    if (loud[i] || loud_near[i]) {
      a.quiet_checks[i] = 0;
      continue;
    }
    // In balance: the net force (contact + weight) and the torque over the
    // radius within the thaw tolerance of what the grain carries. A grain
    // frozen out of balance would be held against that force.
    const double scale = e.thaw_force_fraction * std::max(carried[i], p_.mass[i] * g);
    const double net = std::hypot(force_[i].fx, force_[i].fy - p_.mass[i] * g);
    if (net > scale || std::fabs(force_[i].torque) > scale * p_.radius[i]) {
      a.quiet_checks[i] = 0;
      continue;
    }
    if (++a.quiet_checks[i] < 2) continue;
    // Freeze: set to rest, the kinetic energy it had booked so the ledger closes.
    if (e.energy_ledger)
      ledger_.sums().frozen_kinetic += 0.5 * p_.mass[i] * (p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i]) +
                                       0.5 * p_.inertia[i] * p_.omega[i] * p_.omega[i];
    p_.vx[i] = p_.vy[i] = p_.omega[i] = 0.0;
    a.ref_fx[i] = force_[i].fx;  // every pair of a moving grain is per-step: this is its whole contact force
    a.ref_fy[i] = force_[i].fy;
    a.ref_scale[i] = std::max(carried[i], p_.mass[i] * g);
    a.frozen[i] = 1;
    ++a.stats.frozen;
    ++a.stats.freezes;
    froze = true;
  }
  return froze;
}

void World::update_active_region() {
  ActiveRegion& a = region_;
  if (a.frozen.size() != p_.size()) a.clear(p_.size());
  if (a.any() && thaw_where_disturbed()) reroute_region();
  if (steps_ >= a.next_check_step) {
    const double every = std::max(config_.effects.freeze_check_interval, config_.step.dt);
    a.next_check_step = steps_ + static_cast<std::uint64_t>(std::llround(every / config_.step.dt));
    if (freeze_quiet_grains()) reroute_region();
  }
  a.stats.frozen_particle_steps += static_cast<double>(a.stats.frozen);
}

}  // namespace crater::sim
