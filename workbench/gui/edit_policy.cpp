#include "workbench/gui/edit_policy.hpp"

#include <array>

namespace crater::gui {

namespace {
bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// The ball's own keys: place_ball reads them at release, nothing before.
constexpr std::array<const char*, 5> kBallKeys = {"impact.diameter", "impact.density_ratio", "impact.v0",
                                                  "impact.angle", "impact.x_fraction"};
}  // namespace

EditRule edit_rule(const std::string& key, recipe::RecipeKind kind) {
  if (starts_with(key, "frames.")) return {EditWhen::Always, ""};
  if (kind == recipe::RecipeKind::Impact)
    for (const char* ball : kBallKeys)
      if (key == ball) return {EditWhen::BeforeRelease, "the ball is in the bed: Reset, then change it"};
  if (starts_with(key, "bed.") || starts_with(key, "preparation.") || starts_with(key, "impact.bed"))
    return {EditWhen::Never, "shapes the bed: change it in the bed recipe and reset"};
  if (starts_with(key, "material.") || starts_with(key, "effects."))
    return {EditWhen::Never, "the contact physics of the bed and the ball: change it in the recipe and reopen it"};
  if (starts_with(key, "run.") || starts_with(key, "health."))
    return {EditWhen::Never, "how the run integrates and ends: change it in the recipe and reopen it"};
  return {EditWhen::Never, "fixed for this run: change it in the recipe and reopen it"};
}

std::string edit_refusal(const std::string& key, recipe::RecipeKind kind, bool released) {
  const EditRule rule = edit_rule(key, kind);
  if (rule.when == EditWhen::Always || (rule.when == EditWhen::BeforeRelease && !released)) return "";
  return key + " is locked in the workbench: " + rule.why_locked;
}

}  // namespace crater::gui
