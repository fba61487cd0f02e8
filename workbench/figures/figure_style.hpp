#pragma once
// What the figures share so they look like one set: series labels, marker
// shapes (filled at rest, hollow still moving, as the paper's Fig. 4
// markers), value ± error text, a legend kept clear of the data, and the
// JSON of a line fit.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "render/chart.hpp"
#include "workbench/figures/line_fit.hpp"
#include "workbench/files/json_writer.hpp"

namespace crater::figures {

std::string series_label(double diameter, double density_ratio);  // "D_b = 30, ρ_b/ρ_g = 1"
// Filled and hollow gnuplot point types for series i: one shape per series,
// filled at rest, hollow still moving.
std::pair<int, int> marker_types(std::size_t i);
// The legend entry that explains hollow markers (runs not at rest).
render::Series hollow_marker_key();
// "0.392 ± 0.015": as many decimals as the error's first two digits need.
std::string value_with_error(double v, double err);
files::JsonObject line_fit_json(const LineFit& f);
// Raises c.ymax until no marker, series line or fit line lies under a legend
// in the plot's top left (or top right) corner, the legend's size estimated
// from its labels and c.font_size. c.xmin, c.xmax, c.ymin and c.ymax must be
// set (otherwise nothing changes). panel_w × panel_h: the chart's panel in
// pixels (the plot area inside it is estimated from the font size and title).
void raise_above_legend(render::LineChart& c, bool left, double panel_w, double panel_h);

// The width in pixels gnuplot gives a key of these labels at c.font_size
// (measured on its pngcairo output: its sample, gaps and box included).
double legend_width_px(const render::LineChart& c);
// For a legend "outside right": ends the plot area (c.plot_right) where the
// key, estimated by legend_width_px, fits whole between it and the canvas's
// edge, widening the canvas when the plot area would be narrower than
// min_plot_px. No legend text is shortened.
void make_room_beside(render::LineChart& c, double min_plot_px);
// A JSON array of objects, laid out for files::JsonObject::add_json at the top level.
std::string json_array(const std::vector<files::JsonObject>& objects);

}  // namespace crater::figures
