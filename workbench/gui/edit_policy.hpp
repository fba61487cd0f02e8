#pragma once
// What an edit of a recipe key does to the live run: the stage the run
// restarts from, and a sentence saying so. Every key may change; what must be
// simulated again follows from what the key shapes, and that is found the
// way the cache finds it: the recipe before and after the edit are given the
// same cache keys (runs/bed_runner.hpp, runs/settled_bed.hpp) and compared,
// so the rule cannot drift from what the cache reuses.
//   live     the live run reads nothing of it (captures, names, threads): applied, the run goes on
//   ball     the ball before its release: placed afresh on the same bed, nothing recomputed
//   release  the strike's run alone (or the ball after release): the impact restarts from its release
//   settle   the settled bed's key changes: the bed is settled afresh under the new law
//   bed      the bed's own key changes: the bed is prepared afresh
// A model recipe's keys are all live: its curves are computed anew (model_panel.hpp).
// No drawing here: the panel (panels.cpp) and its confirmation
// (edit_confirm.hpp) show these.
#include <cstdint>
#include <filesystem>
#include <string>

#include "workbench/recipe/recipe.hpp"
#include "workbench/recipe/schema.hpp"

namespace crater::gui {

// Ordered by how much a restart redoes: a restart from a stage redoes it and
// every stage after it in the run (the bed, then its settling, then the release).
enum class Stage { Live, Ball, Release, Settling, Bed };

// "live", "ball", "release", "settle", "bed": the parameter rows' tags.
const char* stage_tag(Stage stage);

struct EditEffect {
  // The first stage the key shapes (the row's tag).
  Stage shapes = Stage::Live;
  // Where the run really restarts: `shapes`, or later when the cache holds
  // what the edited recipe needs already (another bed found cached).
  Stage restart_from = Stage::Live;
  // "restarts from the settling: the bed (cached) is settled afresh under the new law, ..."
  std::string what_happens;
  // Anything beyond re-placing the ball discards simulated work: asked first.
  bool needs_confirmation() const { return restart_from >= Stage::Release; }
};

// What the edit of `key` that turned `before` into `after` (both loaded,
// `after` with the edit) does; `released`: the ball has been released.
// Reads the cache folder only to say what it holds already.
EditEffect edit_effect(const recipe::Recipe& before, const recipe::Recipe& after, const std::string& key,
                       bool released, const std::filesystem::path& cache_dir);

// The same for a row before anything is typed: `key` set to another value
// on a copy of `r` (not loaded: derived values stay as they were) stands for
// any edit of it.
EditEffect probed_effect(const recipe::Recipe& r, const recipe::KeySpec& key, bool released,
                         const std::filesystem::path& cache_dir);

// The confirmation's question: "Apply material.mu = 0.4? This restarts ...;
// the 3,412 steps run so far are discarded."
std::string confirmation_text(const std::string& key, const std::string& value, const EditEffect& effect,
                              std::uint64_t steps_so_far);

}  // namespace crater::gui
