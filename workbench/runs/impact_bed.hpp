#pragma once
// The bed an impact recipe strikes, wherever it comes from: its bed recipe's
// (taken from the cache, prepared once if needed: obtain_bed) or its bed file
// (read and verified when the recipe loaded: recipe::bed_file_of). The
// impact runner, the LAMMPS export and the cross-check all take it here, so
// they strike the same bed.
#include <filesystem>
#include <memory>
#include <string>

#include "sim/core/world.hpp"
#include "sim/io/bed_file.hpp"
#include "sim/protocols/bed_settling.hpp"
#include "workbench/files/json_writer.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

struct ImpactBed {
  std::shared_ptr<const sim::BedFile> bed;
  bool from_cache = false;
  bool interrupted = false;  // the user stopped the bed's preparation or settling
  files::JsonObject info;    // summary.json's "bed": where it came from, and its settling
  bool settled = false;      // settle.enabled: `bed` is the settled bed and `settling` its record
  sim::SettleRecord settling;
};

// The bed as prepared (or read) and then, unless settle.enabled is false,
// settled under the strike's law (settled_bed.hpp), both cached.
ImpactBed impact_bed(const recipe::Recipe& r, const std::filesystem::path& cache_dir);

// The impact's world on that bed (sim::impact_world), without the ball of an earlier run that a final.bed holds:
// it is removed (and said on stderr and in `bed.info`), so the new ball
// strikes the crater it left.
sim::World impact_world_on(ImpactBed& bed, const recipe::Recipe& r);

// How an impact's world steps, for its log line and summary.json: the dt it
// uses, that dt over t_c of the lightest grain contact
// (recipe::lightest_contact_time), whether run.dt was "auto" or a number, and
// the force kernel its effects selected.
struct RunPhysics {
  double dt = 0.0;
  double dt_over_tc = 0.0;
  std::string dt_mode;  // "auto" or "explicit"
  std::string kernel;   // sim::World::kernel_name()
};
RunPhysics run_physics(const recipe::Recipe& r, const sim::World& world);
// "dt = 0.000224 = t_c/20.0 (auto), kernel friction+normal_damping+ledger"
std::string describe(const RunPhysics& p);
// Adds dt, dt_over_tc, dt_mode and kernel to a summary.
void add_run_physics(files::JsonObject& summary, const RunPhysics& p);

}  // namespace crater::runs
