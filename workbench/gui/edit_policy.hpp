#pragma once
// Which recipe keys the workbench lets the user change on a live run, and
// why the others are locked. A change makes sense only where it does not
// contradict what has already been simulated: the ball (size, density,
// speed and its direction, where it lands) until the impact starts, the
// capture keys ([frames]: they shape films, not the physics) at any time.
// Everything else shapes the bed or the integration that is already under
// way, so it is shown read-only with the reason; changing it means a new
// recipe.
#include <string>

#include "workbench/recipe/recipe.hpp"

namespace crater::gui {

enum class EditWhen { Always, BeforeRelease, Never };

struct EditRule {
  EditWhen when = EditWhen::Never;
  std::string why_locked;  // the tooltip of a locked key
};

EditRule edit_rule(const std::string& key, recipe::RecipeKind kind);

// "" if `key` may be changed now, else the message a refused edit shows.
// `released`: the impact has started (the ball is placed and stepping).
std::string edit_refusal(const std::string& key, recipe::RecipeKind kind, bool released);

}  // namespace crater::gui
