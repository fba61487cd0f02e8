#include "workbench/gui/edit_policy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "sim/protocols/bed_preparation.hpp"
#include "workbench/gui/bed_preview.hpp"
#include "workbench/runs/bed_runner.hpp"
#include "workbench/runs/kind.hpp"
#include "workbench/runs/settled_bed.hpp"

namespace crater::gui {

namespace fs = std::filesystem;

namespace {

// The ball's own keys: place_ball reads them at release, nothing before.
constexpr std::array<const char*, 5> kBallKeys = {"impact.diameter", "impact.density_ratio", "impact.v0",
                                                  "impact.angle", "impact.x_fraction"};

bool is_ball_key(const std::string& key) {
  return std::find(kBallKeys.begin(), kBallKeys.end(), key) != kBallKeys.end();
}

// Keys the live run never reads: it writes no run folder (no films, captures,
// energy.csv, progress lines or checkpoints), and any thread count steps the
// same bits. The cache leaves them out too, so no comparison can tell them.
bool live_key(const recipe::KeySpec& key) {
  const std::string section = key.section();
  if (section == "frames" || section == "output") return true;
  return !key.changes_results || key.path == "name" || key.path == "description" || key.path == "checkpoint_every";
}

bool strikes_a_bed(const recipe::Recipe& r) { return runs::kind_of(r.kind).live == runs::LivePlay::StrikeBed; }
bool draws_curves(const recipe::Recipe& r) { return runs::kind_of(r.kind).live == runs::LivePlay::ModelCurves; }

// What the cache knows the recipe by: the bed's own key, and the key of the
// bed the ball strikes (settled under the strike's law, or as stored).
struct CacheIds {
  std::string bed, struck;
};
CacheIds cache_ids(const recipe::Recipe& r) {
  if (!strikes_a_bed(r)) {
    const std::string key = runs::bed_cache_key(r);
    return {key, key};
  }
  const std::string bed = runs::struck_bed_key(r);
  return {bed, r.settle_enabled ? runs::settled_bed_path("", r, bed).filename().string() : "as stored " + bed};
}

Stage stage_shaped(const recipe::Recipe& before, const recipe::Recipe& after, const recipe::KeySpec& key,
                   bool released) {
  if (live_key(key)) return Stage::Live;
  if (before.kind != after.kind) return Stage::Bed;  // another experiment: all of it starts afresh
  if (draws_curves(before)) return Stage::Live;  // nothing simulated: its curves are drawn anew
  const bool impact = strikes_a_bed(before);
  if (impact && is_ball_key(key.path)) return released ? Stage::Release : Stage::Ball;
  const CacheIds a = cache_ids(before), b = cache_ids(after);
  if (a.bed != b.bed) return Stage::Bed;
  if (a.struck != b.struck) return Stage::Settling;
  // A bed recipe's preparation is all there is: what its key leaves out
  // does not shape it (the effects preparation sets itself, [health]).
  return impact ? Stage::Release : Stage::Live;
}

double settling_bound(const recipe::Recipe& r) {
  return r.settle.drag_time + r.settle.max_time + r.settle.probe_time;
}

std::string bed_preparation_text(const recipe::Recipe& bed_recipe) {
  return fmt::format("{} grains, {:g} (d_g/g)^1/2 of preparation on the run's clock", bed_recipe.bed.n_grains,
                     sim::planned_duration(bed_recipe.preparation));
}

// `unread`: a key the live run never reads (live_key).
EditEffect describe(Stage shapes, bool unread, const recipe::Recipe& after, const fs::path& cache_dir) {
  EditEffect e;
  e.shapes = e.restart_from = shapes;
  switch (shapes) {
    case Stage::Live:
      if (draws_curves(after)) {
        e.what_happens = "is applied at once: the model's curves are computed anew from it";
        return e;
      }
      e.what_happens = unread ? "is applied at once and the run goes on: it changes nothing the live run computes "
                                "(Reset takes it up)"
                              : "is applied at once and the preparation goes on: it does not shape the bed (the "
                                "bed's cache key leaves it out; Reset takes it up)";
      return e;
    case Stage::Ball:
      e.what_happens = "re-places the ball on the same bed; nothing is recomputed";
      return e;
    default:
      break;
  }
  if (!strikes_a_bed(after)) {
    e.what_happens = fmt::format("restarts from the bed preparation: the bed is prepared afresh from the pour ({}){}",
                                 bed_preparation_text(after),
                                 fs::exists(runs::bed_cache_path(cache_dir, after))
                                     ? "; a bed of this recipe is cached, shown until Play"
                                     : "");
    return e;
  }
  // The run restarts at the first stage the edited recipe finds missing in
  // the cache: a new bed found cached is not prepared again, and a bed never
  // prepared yet (a fresh cache) is prepared whatever the key.
  const BedCacheState cached = impact_cache_state(after, cache_dir);
  e.restart_from = !cached.bed ? Stage::Bed : !cached.settled ? Stage::Settling : Stage::Release;
  switch (e.restart_from) {
    case Stage::Bed:
      e.what_happens = fmt::format(
          "restarts from the bed preparation: the bed is prepared afresh ({}{}), then the ball is released",
          after.bed_file.empty() ? bed_preparation_text(recipe::bed_of(after)) : "read from its file",
          after.settle_enabled ? ", then settled under the strike's law" : "");
      break;
    case Stage::Settling:
      e.what_happens = fmt::format(
          "restarts from the settling: the bed ({}) is settled afresh under the {} law, at most {:g} (d_g/g)^1/2 on "
          "the run's clock, then the ball is released",
          shapes == Stage::Bed ? "another one, found in the cache" : "from the cache",
          shapes == Stage::Bed ? "strike's" : "new", settling_bound(after));
      break;
    default:
      e.what_happens = shapes == Stage::Release
                           ? "restarts the impact from its release: the settled bed from the cache, the ball "
                             "released afresh"
                           : fmt::format("restarts the impact from its release: the {} is in the cache already",
                                         shapes == Stage::Bed ? "other bed, settled under the strike's law,"
                                                              : "bed settled under the new law");
      break;
  }
  return e;
}

}  // namespace

const char* stage_tag(Stage stage) {
  switch (stage) {
    case Stage::Live: return "live";
    case Stage::Ball: return "ball";
    case Stage::Release: return "release";
    case Stage::Settling: return "settle";
    case Stage::Bed: return "bed";
  }
  return "?";
}

EditEffect edit_effect(const recipe::Recipe& before, const recipe::Recipe& after, const std::string& key,
                       bool released, const fs::path& cache_dir) {
  const recipe::KeySpec* spec = recipe::find_key(key);
  if (!spec) return describe(Stage::Release, false, after, cache_dir);  // the loader refuses it first
  return describe(stage_shaped(before, after, *spec, released), live_key(*spec), after, cache_dir);
}

EditEffect probed_effect(const recipe::Recipe& r, const recipe::KeySpec& key, bool released,
                         const fs::path& cache_dir) {
  // A key that names the impact's bed, or the recipe's kind, cannot be
  // probed with a made-up value (what it names is read when the recipe
  // loads): it restarts everything the cache does not hold for the new value.
  EditEffect picks;
  picks.shapes = picks.restart_from = Stage::Bed;
  if (key.path == "kind") {
    picks.what_happens = "makes it another kind of experiment: the run starts afresh";
    return picks;
  }
  if (key.type == recipe::ValueType::String && key.section() == "impact" && strikes_a_bed(r)) {
    picks.what_happens = "picks the bed: restarts from the bed preparation, or from the settling or the release "
                         "when the cache holds the new bed already";
    return picks;
  }
  recipe::Recipe probe = r;
  const recipe::Value v = key.get(r);
  if (const auto* i = std::get_if<std::int64_t>(&v)) key.set(probe, *i + 1);
  else if (const auto* d = std::get_if<double>(&v)) key.set(probe, *d * 1.25 + 0.5);
  else if (const auto* b = std::get_if<bool>(&v)) key.set(probe, !*b);
  else if (key.type == recipe::ValueType::Enum && key.choices.size() > 1) {
    const std::string& now = std::get<std::string>(v);
    key.set(probe, key.choices[0] == now ? key.choices[1] : key.choices[0]);
  } else if (const auto* s = std::get_if<std::string>(&v)) key.set(probe, *s + "~");
  return describe(stage_shaped(r, probe, key, released), live_key(key), probe, cache_dir);
}

std::string confirmation_text(const std::string& key, const std::string& value, const EditEffect& effect,
                              std::uint64_t steps_so_far) {
  // 3,412: thousands apart whatever the locale.
  const std::string digits = std::to_string(steps_so_far);
  std::string steps;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) steps += ',';
    steps += digits[i];
  }
  return fmt::format("Apply {} = {}? This {}; {}.", key, value, effect.what_happens,
                     steps_so_far == 0 ? "nothing has run yet" : "the " + steps + " steps run so far are discarded");
}

}  // namespace crater::gui
