#include "workbench/gui/log_panel.hpp"

#include "imgui.h"

namespace crater::gui {

void draw_log(const Workbench& wb) {
  static ImGuiTextFilter filter;
  filter.Draw("filter", 200);
  const std::vector<std::string> lines = wb.log().lines();
  if (const std::size_t dropped = wb.log().dropped(); dropped > 0)
    ImGui::TextDisabled("(%zu older lines dropped)", dropped);
  ImGui::BeginChild("log", ImVec2(0, 0), true);
  for (const std::string& line : lines)
    if (filter.PassFilter(line.c_str())) ImGui::TextWrapped("%s", line.c_str());
  // Follow the newest line unless the user scrolled up to read.
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 1.0f) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
}

}  // namespace crater::gui
