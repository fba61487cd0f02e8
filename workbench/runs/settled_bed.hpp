#pragma once
// The bed a strike lands on, at rest under the strike's own law: the bed as
// prepared (or read) run free under the recipe's [material], [run] dt and
// contact effects until no grain moves, then probed for what it still does
// alone (sim/protocols/bed_settling.hpp). Cached beside the bed it comes from,
// keyed by that bed and every key that shapes the settling, so a sweep over
// balls settles each bed once per law.
#include <filesystem>
#include <memory>
#include <string>

#include "sim/io/bed_file.hpp"
#include "sim/protocols/bed_settling.hpp"
#include "workbench/files/json_reader.hpp"
#include "workbench/files/json_writer.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

struct SettledBed {
  std::shared_ptr<const sim::BedFile> bed;
  sim::SettleRecord record;
  bool from_cache = false;
  bool interrupted = false;
  std::size_t removed_projectiles = 0;  // the ball(s) of an earlier run a final.bed held, taken out first
};

// The cache file of the settled bed of strike `r` on the bed whose own key
// (bed_cache_key of its recipe, or the content hash of its file) is `base_key`.
std::filesystem::path settled_bed_path(const std::filesystem::path& cache_dir, const recipe::Recipe& r,
                                       const std::string& base_key);
// The base key of the bed `r` strikes, without preparing or reading it
// beyond its file's bytes: what settled_bed_path needs.
std::string struck_bed_key(const recipe::Recipe& r);

// The settled bed from the cache, or settled now (and cached) from `bed`.
SettledBed settle_for_strike(const recipe::Recipe& r, const std::shared_ptr<const sim::BedFile>& bed,
                             const std::string& base_key, const std::filesystem::path& cache_dir);

files::JsonObject settle_json(const sim::SettleRecord& s);
sim::SettleRecord settle_record_from_json(const files::JsonValue& v);

// Whether the settled bed would creep under the strike: its probe's |ΔU_g|
// scaled to run.max_time against settle.creep_limit, or against 1 % of E0
// (E0 > 0: the strike's own; else its lower bound ½ m_b v0² + m_b g D_b/10,
// with m_b from `bed_density`).
struct CreepVerdict {
  double estimate = 0.0;  // [m_g g d_g]
  double limit = 0.0;     // [m_g g d_g]
  bool creeps = false;
  std::string text;       // one line, with the numbers
};
CreepVerdict creep_verdict(const recipe::Recipe& r, const sim::SettleRecord& s, double bed_density, double E0 = 0.0);

// What `crater check` says of a striking recipe's bed: the cached settled
// bed's verdict, or that it will be settled when the run starts.
std::string settle_check_line(const recipe::Recipe& r, const std::filesystem::path& cache_dir);

}  // namespace crater::runs
