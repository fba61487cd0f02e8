#pragma once
// A chart of the committed figures (render::LineChart, what the figures/
// functions build for gnuplot) drawn in a panel with axis_plot: the
// workbench shows the same series and fits as the PNG a run writes. A log
// axis is drawn as log10 of its values and says so in its label; gnuplot's
// enhanced text becomes what the panels' font can print.
#include <string>

#include "render/chart.hpp"

namespace crater::gui {

// "D_{gg}^n", "ΔU_b", "ρ_b/ρ_g" as the panels' ASCII font draws them ("D_gg^n", "dU_b", "rho_b/rho_g").
std::string plain_label(const std::string& gnuplot_text);

// The chart as wide as the window's content region, `height` pixels high,
// its legend under it. Fits (y = a x^b) are drawn across the data's x range.
void draw_line_chart(const char* id, const render::LineChart& chart, float height);
// The height of that legend [pixels]: what a caller leaves under the plot.
float legend_height(const render::LineChart& chart);

}  // namespace crater::gui
