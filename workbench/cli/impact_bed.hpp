#pragma once
// The bed an impact recipe strikes, wherever it comes from: its bed recipe's
// (taken from the cache, prepared once if needed: obtain_bed) or its bed file
// (read and verified when the recipe loaded: recipe::bed_file_of). The
// impact runner, the LAMMPS export and the cross-check all take it here, so
// they strike the same bed.
#include <filesystem>
#include <memory>

#include "sim/core/world.hpp"
#include "sim/io/bed_file.hpp"
#include "workbench/files/json_writer.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::cli {

struct ImpactBed {
  std::shared_ptr<const sim::BedFile> bed;
  bool from_cache = false;
  bool interrupted = false;  // the user stopped the bed's preparation
  files::JsonObject info;    // summary.json's "bed": where it came from
};

ImpactBed impact_bed(const recipe::Recipe& r, const std::filesystem::path& cache_dir);

// The impact's world on that bed (sim::impact_world), without the ball of an earlier run that a final.bed holds:
// it is removed (and said on stderr and in `bed.info`), so the new ball
// strikes the crater it left.
sim::World impact_world_on(ImpactBed& bed, const recipe::Recipe& r);

}  // namespace crater::cli
