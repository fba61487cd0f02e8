#include "workbench/gui/sweep_panel.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "imgui.h"
#include "workbench/gui/chart_view.hpp"

namespace crater::gui {

namespace {
ImVec4 state_colour(PointState s) {
  switch (s) {
    case PointState::Running: return {1.0f, 0.8f, 0.2f, 1.0f};
    case PointState::Done: return {0.4f, 0.9f, 0.4f, 1.0f};
    case PointState::Reused: return {0.5f, 0.8f, 1.0f, 1.0f};
    case PointState::Failed: return {1.0f, 0.4f, 0.4f, 1.0f};
    case PointState::Stopped: return {0.9f, 0.6f, 0.3f, 1.0f};
    case PointState::Waiting: break;
  }
  return {0.7f, 0.7f, 0.7f, 1.0f};
}

// "impact.density_ratio" -> "density_ratio": the column's header.
std::string short_key(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}
}  // namespace

void draw_sweep_status(const LiveSweep& sweep) {
  const SweepView& v = sweep.view();
  ImGui::Separator();
  ImGui::TextWrapped("sweep: %s", v.stage.c_str());
  ImGui::Text("%zu of %zu points done", v.done, v.rows.size());
  ImGui::ProgressBar(v.rows.empty() ? 0.0f : static_cast<float>(v.done) / static_cast<float>(v.rows.size()),
                     ImVec2(-1, 0));
  ImGui::TextWrapped("folder: %s (what `crater run` writes; Play resumes it)", sweep.folder().c_str());
  if (!v.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", v.error.c_str());
}

void draw_sweep_table(const LiveSweep& sweep) {
  const SweepView& v = sweep.view();
  ImGui::TextWrapped("Sweep of %zu points, %zu done (%s). Each runs as `crater run RECIPE --point K` would, "
                     "into %s.",
                     v.rows.size(), v.done, v.stage.c_str(), sweep.folder().c_str());
  const bool members = v.ensemble > 1;  // the runs of one combination differ only in where the ball lands
  const int columns = static_cast<int>(v.keys.size()) + 3 + (members ? 1 : 0);
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("points", columns, flags, ImVec2(0, ImGui::GetContentRegionAvail().y))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("#");
  for (const std::string& k : v.keys) ImGui::TableSetupColumn(short_key(k).c_str());
  if (members) ImGui::TableSetupColumn("member");
  ImGui::TableSetupColumn("status");
  ImGui::TableSetupColumn("d [d_g]");
  ImGui::TableHeadersRow();
  for (std::size_t i = 0; i < v.rows.size(); ++i) {
    const SweepRow& r = v.rows[i];
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::Text("%zu", i);
    for (const std::string& value : r.values) {
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(value.c_str());
    }
    if (members) {
      ImGui::TableNextColumn();
      ImGui::Text("%d of %d", r.member + 1, v.ensemble);
    }
    ImGui::TableNextColumn();
    ImGui::TextColored(state_colour(r.state), "%s", state_name(r.state));
    ImGui::TableNextColumn();
    if (std::isfinite(r.depth))
      ImGui::Text("%.3f%s", r.depth, r.at_rest ? "" : " (moving)");
    else
      ImGui::TextDisabled("-");
  }
  ImGui::EndTable();
}

void draw_sweep_scene(const LiveSweep& sweep) {
  const SweepChart& c = sweep.figure().latest();
  ImGui::TextUnformatted(c.heading.c_str());
  if (!c.note.empty()) ImGui::TextWrapped("%s", c.note.c_str());
  if (c.chart.series.empty()) return;
  ImGui::TextWrapped("%s", plain_label(c.chart.title).c_str());
  draw_line_chart("sweep_chart", c.chart,
                  std::max(160.0f, ImGui::GetContentRegionAvail().y - legend_height(c.chart)));
}

}  // namespace crater::gui
