#pragma once
// The registry of recipe kinds: for each kind, what the command line, the
// experiment browser and the workbench need to know of it, in one entry. A
// kind's entry lives in a file of its own under kinds/ beside nothing else,
// so adding a kind is one file and one line in kinds.cpp, and no caller
// switches over the kinds.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

// How the workbench plays a kind live: a bed recipe's preparation, an impact
// (its bed from the cache, then the strike), a model's curves (computed at
// once from its keys, no simulation), or not at all (its runs are made by
// `crater run`, and the workbench says so). An impact recipe with a [sweep]
// is played as its sweep, whatever its kind's entry says.
enum class LivePlay { PrepareBed, StrikeBed, ModelCurves, NotLive };

struct RunOutcome {
  bool interrupted = false;  // stopped by the user; the folder holds what is listed in run_folder.hpp
};

using KindRunner = RunOutcome (*)(const recipe::Recipe& r, const std::filesystem::path& run_dir,
                                  const std::filesystem::path& cache_dir);

struct Kind {
  recipe::RecipeKind kind;
  // The schema section that holds what only this kind reads ([bed],
  // [impact], [model], [lammps], [box2d]): the workbench's Parameters panel
  // opens it first, and the section's entry in the schema must list the kind.
  std::string_view own_section;
  std::string_view browser_group;  // the experiment browser's group: "beds", "impacts", "models", "cross-checks"
  KindRunner run;                  // the whole `crater run` of one recipe of the kind into run_dir
  LivePlay live;
};

// A kind's runner from a runner function whose result says `interrupted`.
template <auto Runner>
RunOutcome run_with(const recipe::Recipe& r, const std::filesystem::path& run_dir,
                    const std::filesystem::path& cache_dir) {
  return {Runner(r, run_dir, cache_dir).interrupted};
}

// Every registered kind, in recipe::recipe_kinds() order.
const std::vector<const Kind*>& registered_kinds();
// The entry of a kind (every RecipeKind has one: a test checks it).
const Kind& kind_of(recipe::RecipeKind kind);

}  // namespace crater::runs
