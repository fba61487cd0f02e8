#include "workbench/gui/history_panel.hpp"

#include <fmt/format.h>

#include "imgui.h"

namespace crater::gui {

void draw_tools(Workbench& wb) {
  int tool = static_cast<int>(wb.tool);
  ImGui::TextUnformatted("drag:");
  ImGui::SameLine();
  ImGui::RadioButton("look", &tool, static_cast<int>(Workbench::Tool::Look));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("drag pans the view, a click selects a grain");
  ImGui::SameLine();
  ImGui::RadioButton("pull", &tool, static_cast<int>(Workbench::Tool::Pull));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("hold a grain by a spring to the cursor during an impact; its work is the ledger's external channel");
  ImGui::SameLine();
  ImGui::RadioButton("aim", &tool, static_cast<int>(Workbench::Tool::Aim));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("before release: press where the ball lands, drag its launch velocity (0.5 sqrt(g d_g) per d_g), let go to launch");
  wb.tool = static_cast<Workbench::Tool>(tool);
}

std::string scrub_note(const Workbench& wb) {
  const LiveRun* run = wb.run();
  if (!run || wb.scrubbed() < 0) return "";
  const HistorySummary h = run->history();
  const auto state = run->history_state(static_cast<std::size_t>(wb.scrubbed()));
  if (!state) return "";
  return fmt::format("state {} (of 0 to {}): t = {:.3f} after release; Branch continues from here, Live returns",
                     wb.scrubbed(), h.states - 1, state->t);
}

void draw_history(Workbench& wb) {
  LiveRun* run = wb.run();
  if (!run) return;
  const HistorySummary h = run->history();
  if (h.states == 0) {
    ImGui::TextDisabled("history: the impact's states, once it runs");
    return;
  }
  ImGui::Text("history: %zu states, t = %.2f to %.2f", h.states, h.t_first, h.t_last);
  ImGui::Text("every %zu sample(s), %.0f of %.0f MB", h.stride, static_cast<double>(h.bytes) / (1 << 20),
              static_cast<double>(h.budget) / (1 << 20));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("past the budget every other state goes and the spacing doubles, so the history spans the whole impact");
  int k = wb.scrubbed() >= 0 ? static_cast<int>(wb.scrubbed()) : static_cast<int>(h.states) - 1;
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderInt("##history", &k, 0, static_cast<int>(h.states) - 1, "state %d")) wb.scrub(k);
  if (ImGui::Button("Branch")) {
    const std::string refused = wb.branch();
    if (!refused.empty()) wb.note("branch: " + refused);
  }
  ImGui::SameLine();
  if (ImGui::Button("Live")) wb.live();
}

}  // namespace crater::gui
