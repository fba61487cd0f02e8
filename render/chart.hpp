#pragma once
// Line charts through gnuplot. Each chart leaves its data (.dat) and a
// readable script (.gp) beside the PNG and SVG, so a user can restyle a
// figure by editing the script and running `gnuplot stem.gp` in that folder.
#include <optional>
#include <string>
#include <vector>

namespace crater::render {

struct Series {
  std::string label;  // gnuplot enhanced text: D_{gg}^n
  std::vector<double> x, y;
  std::string style = "lines";  // or "points", "linespoints"
  int point_type = 7;           // gnuplot pt (7: filled circle)
  std::string colour;           // e.g. "#0072b2"; empty: the script's linetype for this series
};

// y = prefactor * x^exponent, drawn dashed (power-law guides on log-log charts).
struct FitLine {
  std::string label;
  double prefactor = 1.0, exponent = 1.0;
};

struct LineChart {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  std::vector<FitLine> fits;
  bool log_x = false, log_y = false;
  std::optional<double> xmin, xmax, ymin, ymax;  // unset: gnuplot autoscale
  std::string legend_position = "top right";     // any gnuplot `set key` position
  int width = 1200, height = 800;
  int font_size = 16;
  bool enhanced_text = true;  // false: labels print literally (underscores stay)
};

struct ChartFiles {
  std::string data, script, png, svg;
  std::string gnuplot_messages;  // warnings gnuplot printed on success, if any
};

// Writes stem.dat, stem.gp, stem.png (pngcairo) and stem.svg, each atomically
// (gnuplot writes *.part names that are renamed on success). Throws
// RenderError naming the path for a missing/unwritable folder, with gnuplot's
// own message when it fails, or "gnuplot not found: apt-get install gnuplot-nox".
ChartFiles render_chart(const LineChart& chart, const std::string& stem);

// The paper's Fig. 2: energy channels of an impact normalised by E0 over
// time, read from crater's energy.csv (the *_over_E0 columns). Throws
// RenderError naming the file and column if the CSV lacks one.
ChartFiles energy_partition_chart(const std::string& energy_csv, const std::string& stem, const std::string& title);

// Process helpers shared with movie.cpp.
namespace detail {
std::string shell_quote(const std::string& s);       // POSIX single quotes
std::string find_program(const std::string& name);   // full path on $PATH, or "" if absent
struct CommandOutput {
  int exit_code = -1;
  std::string output;  // stdout and stderr interleaved
};
CommandOutput run_captured(const std::string& shell_command);
// Writes path + ".part" and renames it over path; throws RenderError naming path.
void write_file_atomic(const std::string& path, const std::string& contents);
}  // namespace detail

}  // namespace crater::render
