#pragma once
// Line charts through gnuplot. Each chart leaves its data (.dat) and a
// readable script (.gp) beside the PNG and SVG, so a user can restyle a
// figure by editing the script and running `gnuplot stem.gp` in that folder.
#include <optional>
#include <string>
#include <vector>

namespace crater::render {

struct Series {
  std::string label;  // gnuplot enhanced text: D_{gg}^n; empty: left out of the legend
  std::vector<double> x, y;
  std::string style = "lines";  // or "points", "linespoints"
  int point_type = 7;           // gnuplot pt (7: filled circle, 6: the same hollow)
  std::string colour;           // e.g. "#0072b2"; empty: the script's linetype for this series
  double line_width = 2.0, point_size = 1.2;
  int dash = 1;                 // gnuplot dashtype of lines: 1 solid, 2 dashed, 4 dash-dot
  // Non-empty (one per y): vertical error bars ±y_error on each point, so
  // "points" draws yerrorbars and "linespoints" yerrorlines.
  std::vector<double> y_error;
  // Non-empty (one per point): a text printed beside each point, literally
  // (gnuplot `with labels`, no enhanced markup); "" leaves a point bare.
  std::vector<std::string> point_labels;
  bool labels_below = false;  // the texts right of and below the points (default: above)
  // Drawn against the right-hand axis (LineChart::y2label), for a quantity
  // whose scale would flatten the left axis's curves.
  bool right_axis = false;
};

// y = prefactor * x^exponent (power-law guides and fits on log-log charts).
struct FitLine {
  std::string label;
  double prefactor = 1.0, exponent = 1.0;
  int dash = 0;                    // gnuplot dt; 0: dashed, 2 + (its index % 4); 1: solid
  std::string colour = "#333333";
  double line_width = 2.0;
};

// The size of a band's label in points (its lines are 0.9 of the canvas's
// character height apart): callers placing labels measure them with it.
inline constexpr int kBandLabelFont = 9;

// A shaded interval of x behind the data (a phase of a protocol), with its
// label printed at the top of the plot.
struct Band {
  double x0 = 0.0, x1 = 0.0;
  std::string colour = "#e8e8e8";
  std::string label;  // literal text (no enhanced markup); empty: none
  // The label's line counted down from the top of the plot: labels of narrow
  // neighbouring bands go on different lines so they never overlap.
  int label_row = 0;
};

struct LineChart {
  std::string title, xlabel, ylabel;
  std::string y2label;  // the right-hand axis, drawn when a series has right_axis
  std::vector<Band> bands;  // drawn behind the grid and the series
  std::vector<Series> series;
  std::vector<FitLine> fits;
  bool log_x = false, log_y = false;
  std::optional<double> xmin, xmax, ymin, ymax;  // unset: gnuplot autoscale
  // Non-empty: the major tics, each labelled with its value (%g), in place of
  // gnuplot's own (on a log axis those are decades only: a single label
  // across a factor of ten).
  std::vector<double> xtics, ytics;
  std::string legend_position = "top right";     // any gnuplot `set key` position
  // Where the plot area ends, as a fraction of the canvas width (gnuplot
  // `set rmargin at screen`); unset: gnuplot leaves room for the legend.
  // Fixing it keeps an outside legend and a panel beside the plot apart.
  std::optional<double> plot_right;
  // Where the plot area begins (gnuplot `set lmargin at screen`); panels of
  // one column given the same value line their axes up whatever their tic
  // labels' widths.
  std::optional<double> plot_left;
  int width = 1200, height = 800;
  int font_size = 16;
  bool enhanced_text = true;  // false: labels print literally (underscores stay)
};

// The colour series i gets when Series::colour is empty: Okabe-Ito
// (colour-blind safe) without its yellow, repeating after eight. Callers that
// draw two things in one series' colour (markers and a model curve) ask here.
std::string palette_colour(std::size_t i);

// Several charts on one canvas (gnuplot multiplot): an inset inside a main
// chart, or panels side by side. Positions are fractions of the canvas,
// measured from its lower left corner. Each panel's chart supplies its own
// title, labels, axes, legend and font_size; its width, height and
// enhanced_text are ignored (the canvas's count).
struct ChartPanel {
  LineChart chart;
  double left = 0.0, bottom = 0.0, width = 1.0, height = 1.0;
  bool opaque = false;  // paint the panel's area white first (an inset hides what is under it)
};

struct Figure {
  std::string title;  // above all panels; empty: none
  std::vector<ChartPanel> panels;  // drawn in order, so an inset comes after its main chart
  int width = 1200, height = 800;
  int font_size = 16;
  bool enhanced_text = true;
};

struct ChartFiles {
  std::string data, script, png, svg;
  std::string gnuplot_messages;  // warnings gnuplot printed on success, if any
};

// Writes stem.dat, stem.gp, stem.png (pngcairo) and stem.svg, each atomically
// (gnuplot writes temporaries that are published on success). Throws
// RenderError naming the path for a missing/unwritable folder, with gnuplot's
// own message when it fails, or "gnuplot not found: apt-get install gnuplot-nox".
ChartFiles render_chart(const LineChart& chart, const std::string& stem);

// The same files for a multi-panel figure; one .dat holds every panel's
// series (indices count on across panels). Throws RenderError as render_chart.
ChartFiles render_figure(const Figure& figure, const std::string& stem);

// Two charts side by side, each half the width.
Figure side_by_side(LineChart left, LineChart right, int width, int height);

}  // namespace crater::render
