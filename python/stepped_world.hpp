#pragma once
// A sim::World a Python user steps by hand, made the way the runners make
// theirs so that its steps are theirs bit for bit: an impact recipe's world
// is its bed (from the bed cache, or prepared and settled as `crater run`
// would: runs::impact_bed) in the impact's configuration
// (runs::impact_world_on), with the ball released by sim::ImpactRun, the
// impact runner's own release; a bed recipe's is its prepared bed under the
// bed recipe's law; a bed file's is the file's state under a recipe's law
// or the defaults. Nothing here steps differently from World::run.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>

#include "sim/core/world.hpp"
#include "sim/io/bed_file.hpp"
#include "sim/protocols/impact.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::python {

class SteppedWorld {
 public:
  // An impact recipe's world at release, or a bed recipe's prepared bed.
  // Throws StopRequested if a stop was asked for while the bed was made.
  static std::unique_ptr<SteppedWorld> from_recipe(const recipe::Recipe& r, const std::filesystem::path& cache_dir);
  // A bed file's state (no ball is added) under `law`'s physics: an impact
  // recipe's impact configuration, a bed recipe's preparation step; with no
  // recipe, the schema's defaults (runs::world_under_default_law).
  static std::unique_ptr<SteppedWorld> from_bed(const sim::BedFile& bed, const recipe::Recipe* law);

  sim::World& world() { return *world_; }
  const sim::World& world() const { return *world_; }
  // n steps (World::run); a stop request ends them early at a whole step.
  void step(std::uint64_t n) { world_->run(n); }
  // The ball of an impact recipe's world, and the world's clock at its release.
  std::optional<std::uint32_t> ball_id() const;
  std::optional<double> release_time() const;

 private:
  explicit SteppedWorld(sim::World world);
  // Heap-held: the release keeps a reference to it.
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<sim::ImpactRun> release_;  // an impact recipe's: what placed the ball
};

}  // namespace crater::python
