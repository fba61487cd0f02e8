#include "workbench/gui/model_panel.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "imgui.h"
#include "workbench/gui/chart_view.hpp"

namespace crater::gui {

const runs::PonceletFigure& ModelCurves::figure(const recipe::PonceletRecipe& m) {
  const std::string keys = fmt::format("{}|{}|{}|{}|{}|{}", m.A, m.B, m.shape, m.rho_g_over_rho_b, m.v0_max, m.points);
  if (keys != keys_) {
    figure_ = runs::poncelet_figure(m);
    keys_ = keys;
  }
  return figure_;
}

void draw_model_scene(ModelCurves& curves, const recipe::Recipe& r) {
  const runs::PonceletFigure& fig = curves.figure(r.model);
  ImGui::TextWrapped("Eq. (10), the generalized Poncelet model: %s. Edit model.* in the Parameters tab and the "
                     "curves are redrawn at once.",
                     r.description.empty() ? r.name.c_str() : r.description.c_str());
  const float rows = static_cast<float>(std::max<std::size_t>(1, fig.charts.size()));
  // Each chart's legend (one line a density ratio and a guide) sits under it.
  const float legend = 15.0f * 6.0f;
  const float height = std::max(140.0f, (ImGui::GetContentRegionAvail().y - 24.0f * rows) / rows - legend);
  for (const auto& [shape, chart] : fig.charts) {
    ImGui::TextUnformatted(plain_label(chart.title).c_str());
    draw_line_chart(shape.c_str(), chart, height);
  }
}

}  // namespace crater::gui
