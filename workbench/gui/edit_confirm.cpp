#include "workbench/gui/edit_confirm.hpp"

#include <cmath>

#include "imgui.h"

namespace crater::gui {

namespace {
constexpr const char* kDialog = "Apply this edit?";

// Everything a row's effect depends on: the recipe (its file and edits) and
// whether the ball is released. The cache is read when the state changes;
// a bed cached meanwhile shows at the next edit.
std::string recipe_state(const Workbench& wb) {
  std::string s = wb.recipe_path() + (wb.released() ? "\nreleased" : "\nwaiting");
  for (const std::string& e : wb.edits()) s += "\n" + e;
  return s;
}
}  // namespace

std::uint64_t steps_run_so_far(const Workbench& wb) {
  const LiveRun* run = wb.run();
  if (!run) return 0;
  const LiveStatus st = run->status();
  if (wb.recipe().kind != recipe::RecipeKind::Impact) return st.steps;
  // The impact's world carries the bed's clock on: count from the release.
  const auto world = run->world();
  if (!std::isfinite(st.release_time) || !world || world->dt() <= 0.0) return 0;
  return static_cast<std::uint64_t>(std::llround((st.sim_time - st.release_time) / world->dt()));
}

std::string request_edit(Workbench& wb, EditUi& ui, const std::string& key, const std::string& value) {
  EditEffect effect;
  const std::string refused = wb.preview(key, value, effect);
  if (!refused.empty()) return wb.message = refused;
  if (!effect.needs_confirmation()) return wb.set(key, value);
  ui.pending = PendingEdit{key, value, effect, confirmation_text(key, value, effect, steps_run_so_far(wb))};
  return "";
}

std::string confirm_edit(Workbench& wb, EditUi& ui) {
  if (!ui.pending) return "";
  const PendingEdit edit = *ui.pending;
  ui.pending.reset();
  return wb.set(edit.key, edit.value);
}

void cancel_edit(EditUi& ui) { ui.pending.reset(); }

const EditEffect& row_effect(const Workbench& wb, EditUi& ui, const recipe::KeySpec& key) {
  const std::string state = recipe_state(wb);
  if (state != ui.probed_for) {
    ui.probed.clear();
    ui.probed_for = state;
  }
  auto it = ui.probed.find(key.path);
  if (it == ui.probed.end())
    it = ui.probed.emplace(key.path, probed_effect(wb.recipe(), key, wb.released(), wb.cache_dir())).first;
  return it->second;
}

void draw_rule_tag(const EditEffect& effect) {
  // Colours by how much an edit redoes: green goes on, red prepares a bed.
  static const ImVec4 kColour[] = {{0.45f, 0.85f, 0.45f, 1}, {0.55f, 0.75f, 1.0f, 1}, {0.95f, 0.85f, 0.4f, 1},
                                   {1.0f, 0.6f, 0.3f, 1},    {1.0f, 0.4f, 0.4f, 1}};
  ImGui::TextColored(kColour[static_cast<int>(effect.shapes)], "%-7s", stage_tag(effect.shapes));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("an edit %s", effect.what_happens.c_str());
}

bool draw_edit_confirm(Workbench& wb, EditUi& ui) {
  if (ui.pending && !ImGui::IsPopupOpen(kDialog)) ImGui::OpenPopup(kDialog);
  const ImVec2 centre = ImGui::GetMainViewport()->GetCenter();
  ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(520, 0), ImGuiCond_Always);
  if (!ImGui::BeginPopupModal(kDialog, nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize)) return false;
  if (!ui.pending) {  // answered elsewhere (a script's confirm or cancel)
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return false;
  }
  ImGui::TextWrapped("%s", ui.pending->question.c_str());
  ImGui::Spacing();
  bool answered = false;
  if (ImGui::Button("Apply", ImVec2(120, 0))) {
    confirm_edit(wb, ui);
    answered = true;
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(120, 0))) {
    cancel_edit(ui);
    answered = true;
  }
  if (answered) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return answered;
}

}  // namespace crater::gui
