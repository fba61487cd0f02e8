#include "sim/protocols/impact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "sim/core/contact_walk.hpp"
#include "sim/protocols/bed_settling.hpp"
#include "sim/protocols/surface.hpp"

namespace crater::sim {

namespace {

constexpr int kObserveEverySamples = 20;

double per_class(const PerClass& a, ContactClass c) { return a[static_cast<std::size_t>(c)]; }


double max_ball_overlap(const World& w, std::size_t ball) {
  const Particles& p = w.particles();
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i == ball) continue;
    const double dx = w.config().box.wrap_dx(p.x[i] - p.x[ball]), dy = p.y[i] - p.y[ball];
    worst = std::max(worst, p.radius[i] + p.radius[ball] - std::sqrt(dx * dx + dy * dy));
  }
  return worst;
}

// The largest overlap among the listed pairs (the lists are valid between
// steps: World::step rebuilds them before it evaluates forces), and its class.
// O(pairs), as one force evaluation: cheap at every sample.
struct PairOverlap {
  double overlap = 0.0;
  ContactClass cls = ContactClass::GrainGrain;
};
PairOverlap max_pair_overlap(const World& w) {
  PairOverlap worst;
  for_each_contact(w, [&](const ListedPair& c) {
    if (c.overlap > worst.overlap) worst = {c.overlap, c.cls};
  });
  return worst;
}

// Deceleration in the penetration phase (20–80% of the stopping time):
// a straight line fitted to ṡ(t), its R², and the spread of −s̈ there.
void penetration_phase(const std::vector<TrackSample>& track, double t_stop, ImpactResult& r) {
  double n = 0, st = 0, sv = 0, stt = 0, stv = 0, svv = 0;
  std::vector<double> dec;
  for (std::size_t k = 0; k + 1 < track.size(); ++k) {
    const TrackSample& a = track[k];
    if (a.t < 0.2 * t_stop || a.t > 0.8 * t_stop) continue;
    n += 1;
    st += a.t;
    sv += a.s_dot;
    stt += a.t * a.t;
    stv += a.t * a.s_dot;
    svv += a.s_dot * a.s_dot;
    dec.push_back(-(track[k + 1].s_dot - a.s_dot) / (track[k + 1].t - a.t));
  }
  if (n < 3) return;
  const double cov = stv / n - st / n * sv / n, var_t = stt / n - st / n * st / n,
               var_v = svv / n - sv / n * sv / n;
  if (var_t <= 0.0) return;
  const double slope = cov / var_t;
  r.penetration_deceleration = -slope;
  r.penetration_fit_r2 = var_v > 0.0 ? cov * cov / (var_t * var_v) : 1.0;
  double mean = 0.0, sq = 0.0;
  for (double d : dec) mean += d;
  mean /= static_cast<double>(dec.size());
  for (double d : dec) sq += (d - mean) * (d - mean);
  r.deceleration_cv = mean != 0.0 ? std::sqrt(sq / static_cast<double>(dec.size())) / std::fabs(mean) : 0.0;
}

// Rims: the highest rise of the surface on either side of the ball, looked
// for between the ball's edge and one diameter beyond it. Farther out the
// displaced grains of a periodic box raise the whole surface, which is no rim.
CraterShape crater_shape(const SurfaceProfile& before, const SurfaceProfile& after, const Box& box,
                         double x_ball, double R) {
  CraterShape c;
  const double reach = std::min(3.0 * R, 0.5 * box.width);
  double left = -HUGE_VAL, right = -HUGE_VAL, left_dx = 0.0, right_dx = 0.0;
  for (std::size_t k = 0; k < after.top.size(); ++k) {
    if (std::isnan(before.top[k]) || std::isnan(after.top[k])) continue;
    const double dx = box.wrap_dx(after.x_of(k, box) - x_ball);
    if (std::fabs(dx) < R || std::fabs(dx) > reach) continue;
    const double rise = after.top[k] - before.top[k];
    if (dx < 0 && rise > left) left = rise, left_dx = dx;
    if (dx > 0 && rise > right) right = rise, right_dx = dx;
  }
  if (!std::isfinite(left) || !std::isfinite(right)) return c;
  c.rim_height = std::max(left, right);
  c.rim_left_x = x_ball + left_dx;
  c.rim_right_x = x_ball + right_dx;
  c.width = right_dx - left_dx;
  return c;
}

// run_impact takes the world as impact_world_config made it; a world that
// differs was made some other way, and quietly fixing it would hide that.
void require_impact_world(const World& w, const ImpactControl& control) {
  if (w.dt() != control.step.dt) {
    std::ostringstream text;
    text.precision(17);
    text << "run_impact: the world's time step " << w.dt() << " is not the impact's dt " << control.step.dt
         << " (make the world with impact_world)";
    throw std::invalid_argument(text.str());
  }
}

}  // namespace

EnergySample energy_sample(double t, const EnergyReport& r, double elastic0, bool ledger) {
  using C = ContactClass;
  EnergySample e{};
  e.t = t;
  e.ball_kinetic = r.kinetic_projectile_translational + r.kinetic_projectile_rotational;
  e.grain_kinetic_trans = r.kinetic_grain_translational;
  e.grain_kinetic_rot = r.kinetic_grain_rotational;
  e.grain_potential = r.delta_potential_grain;
  if (!ledger) {  // kinetic and potential energies are read off the particles; the rest is the ledger's
    constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
    e.gg_normal = e.gg_tangential = e.bg_normal = e.bg_tangential = kNone;
    e.floor_dissipation = e.elastic_change = e.residual = kNone;
    return e;
  }
  e.gg_normal = per_class(r.normal_dissipation, C::GrainGrain);
  e.gg_tangential = per_class(r.tangential_dissipation, C::GrainGrain);
  e.bg_normal = per_class(r.normal_dissipation, C::ProjectileGrain);
  e.bg_tangential = per_class(r.tangential_dissipation, C::ProjectileGrain);
  for (C c : {C::GrainFloor, C::GrainWall, C::ProjectileBoundary})
    e.floor_dissipation += per_class(r.normal_dissipation, c) + per_class(r.tangential_dissipation, c);
  e.elastic_change = r.elastic_total() - elastic0;
  e.frozen_kinetic = r.frozen_kinetic;
  e.residual = r.residual;
  return e;
}

double stopping_time(const std::vector<TrackSample>& track, double moving_speed) {
  double top = 0.0;
  for (const TrackSample& s : track) top = std::max(top, s.s_dot);
  if (!(top > 0.0)) return track.empty() ? 0.0 : track.front().t;
  const double moving = std::min(moving_speed, 0.5 * top);
  bool moved = false;
  for (const TrackSample& s : track) {
    if (s.s_dot > moving) moved = true;
    if (moved && s.s_dot <= 0.0) return s.t;
  }
  return track.back().t;  // still sinking when the run ended
}

WorldConfig impact_world_config(const Box& box, const Material& material, const Effects& effects,
                                const ImpactControl& control) {
  WorldConfig cfg;
  cfg.box = box;
  cfg.material = material;
  cfg.effects = effects;
  cfg.step = control.step;
  return cfg;
}

World impact_world(const WorldState& bed, const Box& box, const Material& material, const Effects& effects,
                   const ImpactControl& control) {
  World world(impact_world_config(box, material, effects, control));
  world.restore(bed);
  return world;
}

ImpactRun::ImpactRun(World& w, const ImpactSpec& spec, const ImpactControl& control, const SampleHook& on_sample)
    : w_(w), spec_(spec), control_(control) {
  require_impact_world(w, control);
  ImpactResult& r = p_.result;
  bring_to_rest(w.particles());  // the bed is at rest at release
  // Release: lowest point on the local surface, moving at v0 along spec.angle.
  const BallPlacement ball = place_ball(w, spec);
  r.bed_density = ball.bed_density;
  r.surface0 = ball.surface;
  r.release_level = ball.release_level();
  p_.radius = ball.radius;
  p_.x_ball = ball.x;
  p_.before = surface_profile(w.particles(), w.config().box);  // for the crater's rims
  p_.ball_id = add_ball(w, ball);
  r.ball_mass = w.particles().mass[w.index_of(p_.ball_id)];
  r.placement_overlap = max_ball_overlap(w, w.index_of(p_.ball_id));
  w.reset_ledger();
  r.energy_ledger = w.config().effects.energy_ledger;
  p_.elastic0 = w.energy().elastic_total();
  p_.t_release = w.time();  // the bed's clock runs on from its preparation
  p_.steps_release = w.steps();
  record(on_sample);
}

ImpactRun::ImpactRun(World& w, const ImpactSpec& spec, const ImpactControl& control, ImpactProgress progress)
    : w_(w), spec_(spec), control_(control), p_(std::move(progress)) {
  require_impact_world(w, control);
  if (p_.ball_y.empty() || p_.ball_y.size() != p_.ball_speed.size() || p_.ball_y.size() != p_.result.track.size() ||
      p_.ball_id >= w.particles().size())
    throw std::invalid_argument("ImpactRun: the progress to continue does not match its world");
}

void ImpactRun::record(const SampleHook& on_sample) {
  ImpactResult& r = p_.result;
  const Particles& p = w_.particles();
  const auto b = w_.index_of(p_.ball_id);
  const double s = r.release_level - (p.y[b] - p_.radius);
  const double t = w_.time() - p_.t_release;
  r.track.push_back({t, s, -p.vy[b], -p.fy[b] / p.mass[b]});
  r.energy.push_back(energy_sample(t, w_.energy(), p_.elastic0, r.energy_ledger));
  p_.ball_y.push_back(p.y[b]);
  p_.ball_speed.push_back(std::hypot(p.vx[b], p.vy[b]));
  if (const PairOverlap o = max_pair_overlap(w_); o.overlap > r.max_overlap) {
    r.max_overlap = o.overlap;
    r.max_overlap_class = o.cls;
    r.max_overlap_time = t;
  }
  if (on_sample) on_sample(w_, t);
}

ImpactResult ImpactRun::run(const ImpactObserver& observer, const SampleHook& on_sample,
                            const std::function<void(const ImpactRun&)>& after_sample) {
  const auto steps_per_sample = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(control_.sample_interval / control_.step.dt)));
  const auto window = static_cast<std::size_t>(std::ceil(control_.rest_time / control_.sample_interval));
  const auto stopped = [&] {
    ImpactResult r = p_.result;
    r.interrupted = true;
    return r;
  };
  while (w_.time() - p_.t_release < control_.max_time) {
    const std::uint64_t before = w_.steps();
    w_.run(steps_per_sample - p_.steps_into_sample);
    p_.steps_into_sample += w_.steps() - before;
    if (p_.steps_into_sample < steps_per_sample) return stopped();  // a stop request, mid-sample
    p_.steps_into_sample = 0;
    record(on_sample);
    if (after_sample) after_sample(*this);
    const std::size_t n = p_.ball_y.size();
    if (n > window) {
      const auto last = static_cast<std::ptrdiff_t>(window);
      const double fastest = *std::max_element(p_.ball_speed.end() - last, p_.ball_speed.end());
      const double crept = std::fabs(p_.ball_y.back() - p_.ball_y[n - 1 - window]);
      if (fastest < control_.rest_speed && crept < control_.creep_distance) {
        p_.result.at_rest = true;
        break;
      }
    }
    const TrackSample& k = p_.result.track.back();
    if (observer && n % kObserveEverySamples == 0 && !observer(w_, k.t, k.s, k.s_dot)) return stopped();
  }
  return finish();
}

ImpactResult ImpactRun::finish() {
  ImpactResult r = p_.result;
  const double g = w_.config().gravity;
  const double y_end = p_.ball_y.back();
  r.duration = w_.time() - p_.t_release;
  r.steps = w_.steps() - p_.steps_release;
  r.depth = r.release_level - (y_end - p_.radius);  // the ball's drop from release
  // v0 is the whole release speed, |v|² = v0² at any angle, so ½ m_b v0² is
  // the whole kinetic energy at release and H stays d + v0²/2g (the abscissa
  // of the paper's Eq. (1)), with d the vertical drop.
  r.H = r.depth + spec_.v0 * spec_.v0 / (2.0 * g);
  r.E0 = released_energy(r.ball_mass, g, r.depth, spec_.v0);
  for (std::size_t k = 0; k < r.energy.size(); ++k) r.energy[k].ball_potential = r.ball_mass * g * (p_.ball_y[k] - y_end);

  r.stopping_time = stopping_time(r.track, control_.rest_speed);
  for (const TrackSample& s : r.track)
    if (s.t <= r.stopping_time) r.peak_deceleration = std::max(r.peak_deceleration, -s.s_ddot);
  penetration_phase(r.track, r.stopping_time, r);
  // Grains still in flight from the splash are not part of the crater.
  constexpr double kSettledSpeed = 0.5;
  r.crater = crater_shape(p_.before, surface_profile(w_.particles(), w_.config().box, 1.0, kSettledSpeed),
                          w_.config().box, p_.x_ball, p_.radius);
  return r;
}

ImpactResult run_impact(World& w, const ImpactSpec& spec, const ImpactControl& control,
                        const ImpactObserver& observer, const SampleHook& on_sample) {
  ImpactRun run(w, spec, control, on_sample);
  return run.run(observer, on_sample);
}

}  // namespace crater::sim
