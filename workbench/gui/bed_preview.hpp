#pragma once
// What the scene can show the moment a recipe is opened, before Play: the
// bed from the cache (for an impact, the bed it will strike, settled under
// the strike's law, with the ball drawn where run_impact will release it),
// or a line saying that the bed must be prepared and what that involves.
// Only cache reads happen here; preparing or settling waits for Play.
#include <filesystem>
#include <optional>
#include <string>

#include "sim/core/world.hpp"
#include "workbench/recipe/recipe.hpp"
#include "workbench/runs/impact_bed.hpp"

namespace crater::gui {

// Which parts of an impact's bed the cache holds already.
struct BedCacheState {
  bool bed = false;      // the bed as prepared (or a bed file, always at hand)
  bool settled = false;  // its settling under the strike's law (or settle.enabled = false)
};
BedCacheState impact_cache_state(const recipe::Recipe& impact, const std::filesystem::path& cache_dir);

// The struck bed exactly as impact_bed gives it, when the cache holds all of
// it (then impact_bed only reads files); nullopt when something must be computed.
std::optional<runs::ImpactBed> cached_impact_bed(const recipe::Recipe& impact, const std::filesystem::path& cache_dir);

// A bed recipe's bed from the cache, as a world to draw; nullopt if absent.
std::optional<sim::World> cached_bed_world(const recipe::Recipe& bed, const std::filesystem::path& cache_dir);

// A copy of an impact's world with its ball added where run_impact puts it
// (sim::place_ball on this bed: the same code, so the same place).
sim::World with_ball_at_release(const sim::World& bed, const sim::ImpactSpec& spec);

// What Play will have to do first, for the scene's note: "" when the whole
// bed is cached, else which stages run and what they amount to (grains and
// the planned preparation time on the run's clock).
std::string bed_work_note(const recipe::Recipe& r, const BedCacheState& cached);

}  // namespace crater::gui
