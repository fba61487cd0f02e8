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
  ImGui::TextWrapped("Eq. (10), the generalized Poncelet model: x'' = 1 - (rho_g/rho_b)(A f(x) + B x'^2), x = s/D_b, "
                     "now A = %g, B = %g. Edit model.* in the Parameters tab: the curves are redrawn at once.",
                     r.model.A, r.model.B);
  const float rows = static_cast<float>(std::max<std::size_t>(1, fig.charts.size()));
  // Each chart's title above it, its legend under it.
  const float legend = fig.charts.empty() ? 0.0f : legend_height(fig.charts.front().second);
  const float title = ImGui::GetTextLineHeightWithSpacing();
  const float height = std::max(140.0f, ImGui::GetContentRegionAvail().y / rows - legend - title);
  for (const auto& [shape, chart] : fig.charts) {
    ImGui::TextUnformatted(plain_label(chart.title).c_str());
    draw_line_chart(shape.c_str(), chart, height);
  }
}

}  // namespace crater::gui
