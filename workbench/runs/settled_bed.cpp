#include "workbench/runs/settled_bed.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

#include "sim/protocols/impact.hpp"
#include "workbench/runs/bed_runner.hpp"
#include "workbench/runs/progress.hpp"
#include "workbench/files/output_folder.hpp"
#include "workbench/runs/run_log.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

namespace {

// The settling steps at t_c/20 of the strike's material and the default
// skin, whatever run.dt and run.skin the strike itself takes: the bed at rest
// is a property of the material, so the Fig. 2 run (dt "auto") and the
// Fig. 4 sweep (an explicit dt) strike one settled bed.
double settle_dt(const recipe::Recipe& r) {
  return sim::auto_time_step(r.material, recipe::lightest_grain_mass(r), sim::kDefaultTimeStepFraction);
}

// Every number that shapes the settling: the strike's grain law (the floor's
// contacts take it too; no ball is there), the step and skin it settles at,
// the contact effects, gravity, and the protocol. Threads are left out (they
// change no bit).
std::string settling_shape(const recipe::Recipe& r) {
  const sim::ContactLaw& g = r.material.grain;
  const sim::SettleProtocol& s = r.settle;
  const sim::Effects& e = r.effects;
  return fmt::format(
      "settle v2 drag {:.17g} drag_time {:.17g}\nkn {:.17g} kt {:.17g} gamma_n {:.17g} gamma_t {:.17g} mu {:.17g}\ndt {:.17g} skin {:.17g}\n"
      "friction {} normal_damping {} tangential_damping {} gravity {}\n"
      "min_time {:.17g} rest_speed {:.17g} rest_time {:.17g} max_time {:.17g} probe_time {:.17g}\n",
      s.drag, s.drag_time, g.kn, g.kt, g.gamma_n, g.gamma_t, g.mu, settle_dt(r), sim::ImpactControl{}.step.skin, e.friction, e.normal_damping,
      e.tangential_damping, e.gravity, s.min_time, s.rest_speed, s.rest_time, s.max_time, s.probe_time);
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

fs::path settled_bed_path(const fs::path& cache_dir, const recipe::Recipe& r, const std::string& base_key) {
  return cache_dir / "beds" / (base_key + ".settled-" + sim::content_hash(settling_shape(r)) + ".bed");
}

std::string struck_bed_key(const recipe::Recipe& r) {
  if (!r.bed_file.empty()) return sim::content_hash(file_bytes(recipe::resolve_beside(r, r.bed_file)));
  return bed_cache_key(recipe::bed_of(r));
}

files::JsonObject settle_json(const sim::SettleRecord& s) {
  files::JsonObject o;
  o.add("at_rest", s.at_rest)
      .add("time", s.time)
      .add("steps", static_cast<unsigned long long>(s.steps))
      .add("max_displacement", s.max_displacement)
      .add("mean_displacement", s.mean_displacement)
      .add("delta_potential", s.delta_potential)
      .add("peak_speed", s.peak_speed)
      .add("packing_before", s.packing_before)
      .add("packing_after", s.packing_after)
      .add("bed_density", s.bed_density)
      .add("probe_time", s.probe_time)
      .add("probe_delta_potential", s.probe_delta_potential)
      .add("probe_max_speed", s.probe_max_speed);
  return o;
}

sim::SettleRecord settle_record_from_json(const files::JsonValue& v) {
  sim::SettleRecord s;
  const files::JsonValue* rest = v.find("at_rest");
  s.at_rest = rest && rest->type == files::JsonValue::Type::Boolean && rest->boolean;
  s.time = v.number_or("time", 0.0);
  s.steps = static_cast<std::uint64_t>(v.number_or("steps", 0.0));
  s.max_displacement = v.number_or("max_displacement", 0.0);
  s.mean_displacement = v.number_or("mean_displacement", 0.0);
  s.delta_potential = v.number_or("delta_potential", 0.0);
  s.peak_speed = v.number_or("peak_speed", 0.0);
  s.packing_before = v.number_or("packing_before", 0.0);
  s.packing_after = v.number_or("packing_after", 0.0);
  s.bed_density = v.number_or("bed_density", 0.0);
  s.probe_time = v.number_or("probe_time", 0.0);
  s.probe_delta_potential = v.number_or("probe_delta_potential", 0.0);
  s.probe_max_speed = v.number_or("probe_max_speed", 0.0);
  return s;
}

SettledBed settle_for_strike(const recipe::Recipe& r, const std::shared_ptr<const sim::BedFile>& bed,
                             const std::string& base_key, const fs::path& cache_dir) {
  SettledBed out;
  const fs::path cached = settled_bed_path(cache_dir, r, base_key);
  if (fs::exists(cached)) {
    try {
      auto file = std::make_shared<sim::BedFile>(sim::read_bed_file(cached.string()));
      const files::JsonValue summary = files::parse_json(file->summary, cached.string());
      out.record = settle_record_from_json(summary);
      out.removed_projectiles = static_cast<std::size_t>(summary.number_or("removed_projectiles", 0.0));
      out.bed = std::move(file);
      out.from_cache = true;
      runs::say("bed: reusing the bed settled under the strike's law, %s\n", cached.c_str());
      return out;
    } catch (const std::exception& e) {  // a damaged entry is made again
      runs::say("bed: ignoring damaged settled bed (%s)\n", e.what());
    }
  }
  // The strike's world without the ledger (nobody reads it) and without a
  // ball an earlier run's final.bed may hold.
  sim::Effects effects = r.effects;
  effects.energy_ledger = false;
  effects.freeze_at_rest = false;
  sim::ImpactControl control = r.run;
  control.step.dt = settle_dt(r);
  control.step.skin = sim::ImpactControl{}.step.skin;
  sim::World world = sim::impact_world(bed->state, bed->box, r.material, effects, control);
  out.removed_projectiles = world.remove_kind(sim::Kind::Projectile);
  runs::say("bed: settling under the strike's law (mu = %g, gamma_n = %g, dt = %g): drag %g for %g, then free "
                       "until no grain moves faster than %g for %g, then a probe of %g\n",
               r.material.grain.mu, r.material.grain.gamma_n, control.step.dt, r.settle.drag, r.settle.drag_time,
               r.settle.rest_speed, r.settle.rest_time, r.settle.probe_time);
  Progress progress(r.settle.drag_time + r.settle.max_time + r.settle.probe_time, r.progress_interval);
  out.record = sim::settle_bed(world, r.settle, [&](const sim::World& w, double t) {
    return progress.update(fmt::format("settling, fastest grain {:.2g}", sim::fastest_grain(w.particles())), t,
                           w.steps());
  });
  progress.finish();
  if (out.record.interrupted) {
    out.interrupted = true;
    return out;
  }
  files::JsonObject summary = settle_json(out.record);
  summary.add("removed_projectiles", static_cast<unsigned long long>(out.removed_projectiles));
  auto file = std::make_shared<sim::BedFile>(
      sim::BedFile{world.state(), world.config().box, bed->preparation, summary.str()});
  files::ensure_writable_dir(cached.parent_path());
  sim::write_bed_file(cached.string(), *file);
  out.bed = std::move(file);
  return out;
}

CreepVerdict creep_verdict(const recipe::Recipe& r, const sim::SettleRecord& s, double bed_density, double E0) {
  CreepVerdict v;
  v.estimate = s.creep_over(r.run.max_time);
  const double R = 0.5 * r.impact.diameter;
  const double m_b = r.impact.density_ratio * bed_density * std::numbers::pi * R * R;
  const double E0_floor = 0.5 * m_b * r.impact.v0 * r.impact.v0 + m_b * 0.1 * r.impact.diameter;
  const double basis = E0 > 0.0 ? E0 : E0_floor;
  v.limit = r.creep_limit > 0.0 ? r.creep_limit : 0.01 * basis;
  v.creeps = v.estimate > v.limit || !s.at_rest;
  const std::string limit_text =
      r.creep_limit > 0.0 ? fmt::format("settle.creep_limit {:.3g}", v.limit)
                          : fmt::format("1 % of {} {:.4g}: {:.3g}", E0 > 0.0 ? "E0" : "the strike's lower bound of E0",
                                        basis, v.limit);
  v.text = fmt::format(
      "settled under the strike's law in {:.2f} ({}; grains moved at most {:.3g}, on average {:.3g} d_g; packing "
      "{:.4f} -> {:.4f}); then alone for {:.2f}: Delta U_g = {:+.3g} m_g g d_g, fastest grain {:.3g}; over "
      "run.max_time = {:g} that is {:.3g} against {}: {}",
      s.time, s.at_rest ? "at rest" : "NOT at rest by settle.max_time", s.max_displacement, s.mean_displacement,
      s.packing_before, s.packing_after, s.probe_time, s.probe_delta_potential, s.probe_max_speed, r.run.max_time,
      v.estimate, limit_text, v.creeps ? "the bed CREEPS: its own motion is not below the limit" : "at rest");
  return v;
}

std::string settle_check_line(const recipe::Recipe& r, const fs::path& cache_dir) {
  if (!r.settle_enabled)
    return "settle.enabled = false: the bed is struck as stored; a bed made with more friction than the strike's "
           "creeps under it";
  const fs::path cached = settled_bed_path(cache_dir, r, struck_bed_key(r));
  if (!fs::exists(cached))
    return fmt::format("the bed will be settled under the strike's law when the run starts (not in the cache: {})",
                       cached.string());
  try {
    const sim::BedFile bed = sim::read_bed_file(cached.string());
    const sim::SettleRecord s = settle_record_from_json(files::parse_json(bed.summary, cached.string()));
    const CreepVerdict v = creep_verdict(r, s, s.bed_density);
    return (v.creeps ? "warning: " : "") + v.text;
  } catch (const std::exception& e) {
    return fmt::format("the settled bed in the cache is damaged and will be made again ({})", e.what());
  }
}

}  // namespace crater::runs
