#pragma once
// Typing a value into a parameter's field: an edit that would discard
// simulated work (edit_policy.hpp: a restart from the release or earlier) is
// asked first in a modal dialog, Apply or Cancel; a live key, or the ball
// before its release, is applied at once; a value the loader refuses is
// refused with `crater check`'s message. The rows' rule tags come from here
// too, probed once per recipe state.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "workbench/gui/edit_policy.hpp"
#include "workbench/gui/workbench_model.hpp"

namespace crater::gui {

struct PendingEdit {
  std::string key, value;
  EditEffect effect;
  std::string question;  // confirmation_text
};

struct EditUi {
  std::optional<PendingEdit> pending;  // the dialog is open
  // A section of the Parameters tab to open on its next frame: a script's
  // edit shows its row, as the user's typing had it open.
  std::string reveal;
  // The rows' effects (probed_effect) for the recipe state `probed_for`.
  std::string probed_for;
  std::map<std::string, EditEffect> probed;
};

// The steps the live run has simulated that a restart would discard: a bed's
// preparation steps, an impact's steps since its release.
std::uint64_t steps_run_so_far(const Workbench& wb);

// Enter in KEY's field: "" when applied or asked (ui.pending), else the refusal.
std::string request_edit(Workbench& wb, EditUi& ui, const std::string& key, const std::string& value);
// Apply in the dialog: the pending edit is set ("" or the refusal, should the
// recipe have changed meanwhile); Cancel: recipe and run stay as they are.
std::string confirm_edit(Workbench& wb, EditUi& ui);
void cancel_edit(EditUi& ui);

// The effect an edit of `key` would have, for its row's tag and tooltip.
const EditEffect& row_effect(const Workbench& wb, EditUi& ui, const recipe::KeySpec& key);

// The row's tag ("live", "settle", ...) with what_happens as its tooltip.
void draw_rule_tag(const EditEffect& effect);
// The modal dialog of ui.pending, if any: call once per frame. True on the
// frame it is answered (the fields then show the recipe's values again).
bool draw_edit_confirm(Workbench& wb, EditUi& ui);

}  // namespace crater::gui
