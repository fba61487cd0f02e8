#pragma once
// A small line plot for the panels with what ImGui's PlotLines lacks: axes
// with tick labels (so a reader sees the time scale and the values), the
// quantity and its unit on each axis, several series in their colours, and
// an optional legend. Drawn with ImGui's draw list inside the current window.
#include <optional>
#include <string>
#include <vector>

#include "imgui.h"

namespace crater::gui {

struct PlotSeries {
  std::string label;  // for the legend ("" : none)
  std::vector<double> x, y;
  ImU32 colour = IM_COL32(31, 119, 180, 255);
  // A sweep's runs are points, not a history: markers (filled, or hollow for
  // a run that is not at rest), without a line unless `line` too, and
  // vertical bars ±y_error (one per point) when given.
  bool markers = false, hollow = false, line = true;
  std::vector<double> y_error;
  // The line's dash, as gnuplot's dashtype: 1 solid, 2 dashed, 3 dotted,
  // 4 dash-dot, 5 dash-dot-dot; so guides in one colour stay told apart.
  int dash = 1;
};

struct PlotAxes {
  std::string x_label;  // "t since release [(d_g/g)^1/2]"
  std::string y_label;  // "depth s [d_g]"
  std::optional<double> y_min, y_max;  // unset: the data's range
  std::optional<double> x_min, x_max;
  float height = 90.0f;
  bool legend = false;  // the series' labels under the plot, in their colours
  bool bars = false;    // a histogram: one bar per point, centred on x
  // A white plot area, as the committed charts have: their colours (black
  // among them) then read as they do there.
  bool paper = false;
};

// The plot, as wide as the window's content region.
void axis_plot(const char* id, const std::vector<PlotSeries>& series, const PlotAxes& axes);

// "#0072b2" -> the colour ImGui draws with (opaque).
ImU32 colour_from_hex(const std::string& hex);

// Ticks at 1, 2 or 5 times a power of ten covering [lo, hi], about `wanted` of them.
std::vector<double> nice_ticks(double lo, double hi, int wanted);

}  // namespace crater::gui
