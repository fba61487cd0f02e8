#include "render/chart.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "render/output_file.hpp"
#include "render/process.hpp"
#include "render/render_error.hpp"
#include "sim/io/atomic_file.hpp"

namespace fs = std::filesystem;

namespace crater::render {

namespace {

// A gnuplot double-quoted string literal.
std::string gp_string(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c == '\n' ? std::string("\\n") : std::string(1, c);
  }
  return q + "\"";
}

std::string num(double v) {
  if (!std::isfinite(v)) return "NaN";  // gnuplot skips the point
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string range(const std::optional<double>& lo, const std::optional<double>& hi) {
  return "[" + (lo ? num(*lo) : "*") + ":" + (hi ? num(*hi) : "*") + "]";
}

// Every series of the figure, panel after panel: series k is `index k`.
std::vector<const Series*> all_series(const Figure& f) {
  std::vector<const Series*> out;
  for (const ChartPanel& p : f.panels)
    for (const Series& s : p.chart.series) out.push_back(&s);
  return out;
}

// A label as one quoted field of a .dat line (its quotes and line breaks dropped).
std::string data_label(const std::string& text) {
  std::string q = "\"";
  for (char c : text)
    if (c != '"' && c != '\n' && c != '\r') q += c;
  return q + "\"";
}

std::string data_text(const std::string& title, const std::vector<const Series*>& series) {
  std::string d = "# " + title + "\n# One block per series, separated by two blank lines (gnuplot `index`).\n";
  for (std::size_t i = 0; i < series.size(); ++i) {
    const Series& s = *series[i];
    const bool errors = !s.y_error.empty(), labels = !s.point_labels.empty();
    d += (i ? "\n\n" : "") + std::string("# index ") + std::to_string(i) + ": " + s.label + "\n# x y" +
         (errors ? " y_error" : "") + (labels ? " label" : "") + "\n";
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      d += num(s.x[k]);
      d += ' ';
      d += num(s.y[k]);
      if (errors) d.append(" ").append(num(s.y_error[k]));
      if (labels) d.append(" ").append(data_label(s.point_labels[k]));
      d += '\n';
    }
  }
  return d;
}

std::string plot_clause(const Series& s, std::size_t index, const std::string& dat) {
  const bool errors = !s.y_error.empty();
  const std::string lw = " lw " + num(s.line_width);
  const std::string pt = " pt " + std::to_string(s.point_type) + " ps " + num(s.point_size);
  std::string with;
  if (s.style == "lines" && !errors) with = "lines" + lw + (s.dash != 1 ? " dt " + std::to_string(s.dash) : "");
  else if (s.style == "points") with = errors ? "yerrorbars" + lw + pt : "points" + pt;
  else if (s.style == "linespoints") with = (errors ? "yerrorlines" : "linespoints") + lw + pt;
  else if (s.style == "lines") throw RenderError("series '" + s.label + "': error bars need points or linespoints");
  else throw RenderError("series '" + s.label + "': unknown style '" + s.style + "' (lines, points, linespoints)");
  if (!s.colour.empty()) with += " lc rgb " + gp_string(s.colour);
  std::string clause = gp_string(dat) + " index " + std::to_string(index) + " using " +
                       (errors ? "1:2:3" : "1:2") + (s.right_axis ? " axes x1y2" : "") + " with " + with +
                       (s.label.empty() ? std::string(" notitle") : " title " + gp_string(s.label));
  if (!s.point_labels.empty())  // the texts from the last column, up and right of each point
    clause += ", \\\n  " + gp_string(dat) + " index " + std::to_string(index) + " using 1:2:" +
              (errors ? "4" : "3") + " with labels left offset char 0.8," + (s.labels_below ? "-0.7" : "0.7") +
              " noenhanced" +
              (s.colour.empty() ? std::string() : " textcolor rgb " + gp_string(s.colour)) + " notitle";
  return clause;
}

std::string terminal_options(int width, int height, bool enhanced, int font_size) {
  return "size " + std::to_string(width) + "," + std::to_string(height) + (enhanced ? " enhanced" : " noenhanced") +
         " font \"DejaVu Sans," + std::to_string(font_size) + "\" linewidth 1.5";
}

std::string script_header(const std::string& title, const std::string& base) {
  std::string g;
  g += "# " + title + "\n";
  g += "# Written by crater (render/chart.cpp). Re-run from this folder with:  gnuplot " + base + ".gp\n";
  g += "# Reads " + base + ".dat (one block per series, chosen with `index`) and writes\n";
  g += "# " + base + ".png and " + base + ".svg. Labels use gnuplot enhanced text: _{sub} ^{sup}.\n\n";
  g += "# crater passes temporary names here and renames the files when gnuplot succeeds.\n";
  g += "if (!exists(\"png_out\")) png_out = " + gp_string(base + ".png") + "\n";
  g += "if (!exists(\"svg_out\")) svg_out = " + gp_string(base + ".svg") + "\n\n";
  g += "set encoding utf8\n";
  return g;
}

std::string linetypes_text() {
  std::string g;
  // Series i uses linetype i+1, repeating after eight (palette_colour).
  for (std::size_t i = 0; i < 8; ++i)
    g += "set linetype " + std::to_string(i + 1) + " lc rgb \"" + palette_colour(i) + "\" lw 2 pt 7\n";
  g += "set linetype cycle 8\n";
  g += "set samples 500         # smooth fit lines\n";
  return g;
}

// Title, labels, legend, grid and axes of one chart. `font` > 0 sets the
// size of all its text (panels of a figure); `reset` undoes what an earlier
// panel may have set (a log axis, its decade format).
// Bands are objects and labels numbered from kFirstBand, so they never
// collide with an inset's opaque object 1; band_reset_text clears them.
constexpr int kFirstBand = 100;
std::string bands_text(const LineChart& c) {
  std::string g;
  for (std::size_t k = 0; k < c.bands.size(); ++k) {
    const Band& b = c.bands[k];
    const std::string tag = std::to_string(kFirstBand + static_cast<int>(k));
    g += "set object " + tag + " rectangle from " + num(b.x0) + ", graph 0 to " + num(b.x1) +
         ", graph 1 behind fillcolor rgb " + gp_string(b.colour) + " fillstyle solid 1.0 noborder\n";
    if (!b.label.empty())
      g += "set label " + tag + " " + gp_string(b.label) + " at " + num(0.5 * (b.x0 + b.x1)) +
           ", graph 1 offset 0," + num(-0.8 - 0.9 * b.label_row) + " center front noenhanced font \"," +
           std::to_string(kBandLabelFont) + "\"\n";
  }
  return g;
}
std::string band_reset_text(const LineChart& c) {
  std::string g;
  for (std::size_t k = 0; k < c.bands.size(); ++k) {
    const std::string tag = std::to_string(kFirstBand + static_cast<int>(k));
    g += "unset object " + tag + "\nunset label " + tag + "\n";
  }
  return g;
}

std::string axes_text(const LineChart& c, bool enhanced, int font, bool reset) {
  const std::string f = font > 0 ? " font \"," + std::to_string(font) + "\"" : "";
  const int title_size = (font > 0 ? font : c.font_size) + 4;
  std::string g;
  g += "set title " + gp_string(c.title) + " font \"," + std::to_string(title_size) + "\"\n";
  g += "set xlabel " + gp_string(c.xlabel) + f + "\nset ylabel " + gp_string(c.ylabel) + f + "\n";
  if (reset) g += "set key default\n";  // `set key` keeps what it is not told, such as `outside`
  // No labelled series or fit: no legend (an empty key would still draw its box).
  const bool labelled = std::any_of(c.series.begin(), c.series.end(), [](const Series& s) { return !s.label.empty(); }) ||
                        std::any_of(c.fits.begin(), c.fits.end(), [](const FitLine& l) { return !l.label.empty(); });
  if (labelled)
    g += "set key " + c.legend_position + " opaque box spacing 1.2 samplen 3 width 1" + f + "\n";
  else
    g += "unset key\n";
  if (font > 0) g += "set tics" + f + "\n";
  g += "set grid lc rgb \"#dddddd\" lw 1\nset border lw 1.5\n";
  // Decade labels as 10^n: gnuplot's default mixes "100000" with "1x10^6".
  const std::string decades = enhanced ? " \"10^{%L}\"" : " \"1e%L\"";
  for (const auto& [log, axis] : {std::pair{c.log_x, "x"}, std::pair{c.log_y, "y"}}) {
    if (log) g += std::string("set logscale ") + axis + " 10\nset format " + axis + decades + "\nset m" + axis + "tics 10\n";
    else if (reset) g += std::string("unset logscale ") + axis + "\nset format " + axis + " \"% h\"\nset m" + axis + "tics\n";
    else g += std::string("set m") + axis + "tics\n";
  }
  for (const auto& [tics, axis] : {std::pair{&c.xtics, "x"}, std::pair{&c.ytics, "y"}}) {
    if (!tics->empty()) {
      std::string list;
      for (double v : *tics) list += (list.empty() ? "" : ", ") + gp_string(num(v)) + " " + num(v);
      g += std::string("set ") + axis + "tics (" + list + ")\n";
    } else if (reset) {
      g += std::string("set ") + axis + "tics autofreq\n";
    }
  }
  g += "set xrange " + range(c.xmin, c.xmax) + "\nset yrange " + range(c.ymin, c.ymax) + "\n";
  if (c.plot_right) g += "set rmargin at screen " + num(*c.plot_right) + "\n";
  else if (reset) g += "set rmargin -1\n";
  if (c.plot_left) g += "set lmargin at screen " + num(*c.plot_left) + "\n";
  else if (reset) g += "set lmargin -1\n";
  if (std::any_of(c.series.begin(), c.series.end(), [](const Series& s) { return s.right_axis; }))
    g += "set ytics nomirror\nset y2tics" + f + "\nset my2tics\nset y2range [*:*]\nset y2label " +
         gp_string(c.y2label) + f + "\n";
  else if (reset)
    g += "set ytics mirror\nunset y2tics\nunset my2tics\nset y2label \"\"\n";
  g += bands_text(c);
  return g;
}

// `plot` with the chart's series (data blocks from `first_index` on) and fit lines.
std::string plot_text(const LineChart& c, const std::string& dat, std::size_t first_index) {
  std::string g = "plot \\\n";
  std::size_t n = 0;
  const std::size_t total = c.series.size() + c.fits.size();
  for (std::size_t i = 0; i < c.series.size(); ++i, ++n)
    g += "  " + plot_clause(c.series[i], first_index + i, dat) + (n + 1 < total ? ", \\\n" : "\n");
  for (std::size_t i = 0; i < c.fits.size(); ++i, ++n) {
    const FitLine& f = c.fits[i];
    g += "  " + num(f.prefactor) + "*x**(" + num(f.exponent) + ") with lines lw " + num(f.line_width) + " dt " +
         std::to_string(f.dash > 0 ? f.dash : 2 + static_cast<int>(i % 4)) + " lc rgb " + gp_string(f.colour) +
         (f.label.empty() ? std::string(" notitle") : " title " + gp_string(f.label)) +
         (n + 1 < total ? ", \\\n" : "\n");
  }
  return g;
}

std::string script_text(const LineChart& c, const std::string& base) {
  const std::string term_opts = terminal_options(c.width, c.height, c.enhanced_text, c.font_size);
  std::string g = script_header(c.title, base);
  g += axes_text(c, c.enhanced_text, 0, false);
  g += linetypes_text();
  g += "\nset terminal pngcairo " + term_opts + "\nset output png_out\n";
  g += plot_text(c, base + ".dat", 0);
  g += "\nset terminal svg " + term_opts + " background rgb \"white\"\nset output svg_out\nreplot\nunset output\n";
  return g;
}

// Multiplot cannot `replot`, so the panels are written out once per terminal.
std::string figure_panels_text(const Figure& f, const std::string& dat) {
  std::string g = "set multiplot" +
                  (f.title.empty() ? std::string()
                                   : " title " + gp_string(f.title) + " font \"," + std::to_string(f.font_size + 4) + "\"") +
                  "\n";
  std::size_t first = 0;
  for (std::size_t k = 0; k < f.panels.size(); ++k) {
    const ChartPanel& p = f.panels[k];
    g += "\n# panel " + std::to_string(k + 1) + ": " + p.chart.title + "\n";
    g += "set origin " + num(p.left) + "," + num(p.bottom) + "\nset size " + num(p.width) + "," + num(p.height) + "\n";
    if (p.opaque)
      g += "set object 1 rectangle from screen " + num(p.left) + "," + num(p.bottom) + " to screen " +
           num(p.left + p.width) + "," + num(p.bottom + p.height) +
           " behind fillcolor rgb \"white\" fillstyle solid 1.0 border lc rgb \"#999999\" lw 1\n";
    g += axes_text(p.chart, f.enhanced_text, p.chart.font_size, true);
    g += plot_text(p.chart, dat, first);
    if (p.opaque) g += "unset object 1\n";
    g += band_reset_text(p.chart);
    first += p.chart.series.size();
  }
  return g + "unset multiplot\n";
}

std::string figure_script_text(const Figure& f, const std::string& base) {
  const std::string term_opts = terminal_options(f.width, f.height, f.enhanced_text, f.font_size);
  std::string g = script_header(f.title.empty() && !f.panels.empty() ? f.panels.front().chart.title : f.title, base);
  g += "# " + std::to_string(f.panels.size()) + " panels (gnuplot multiplot); `set origin`/`set size` place each.\n";
  g += linetypes_text();
  g += "\nset terminal pngcairo " + term_opts + "\nset output png_out\n" + figure_panels_text(f, base + ".dat");
  g += "\nset terminal svg " + term_opts + " background rgb \"white\"\nset output svg_out\n" +
       figure_panels_text(f, base + ".dat") + "unset output\n";
  return g;
}

void check_series(const LineChart& c, const std::string& stem) {
  for (const Series& s : c.series) {
    if (s.x.size() != s.y.size())
      throw RenderError("chart " + stem + ": series '" + s.label + "' has " + std::to_string(s.x.size()) + " x but " +
                        std::to_string(s.y.size()) + " y values");
    if (!s.y_error.empty() && s.y_error.size() != s.y.size())
      throw RenderError("chart " + stem + ": series '" + s.label + "' has " + std::to_string(s.y.size()) + " y but " +
                        std::to_string(s.y_error.size()) + " error values");
    if (!s.point_labels.empty() && s.point_labels.size() != s.x.size())
      throw RenderError("chart " + stem + ": series '" + s.label + "' has " + std::to_string(s.x.size()) +
                        " points but " + std::to_string(s.point_labels.size()) + " labels");
    if (s.x.empty()) throw RenderError("chart " + stem + ": series '" + s.label + "' has no points");
  }
}

// Writes the data and script, runs gnuplot in the stem's folder and renames
// its output into place.
ChartFiles run_gnuplot(const std::string& stem, const std::string& data,
                       const std::function<std::string(const std::string& base)>& script_for) {
  const fs::path stem_path(stem);
  const std::string base = stem_path.filename().string();
  const fs::path folder = stem_path.has_parent_path() ? stem_path.parent_path() : fs::path(".");
  if (base.empty()) throw RenderError("chart stem names a folder, not a file: " + stem);
  if (!fs::is_directory(folder)) throw RenderError("chart output folder does not exist: " + folder.string());
  const std::string gnuplot = find_program("gnuplot");
  if (gnuplot.empty()) throw RenderError("gnuplot not found: apt-get install gnuplot-nox");

  ChartFiles files{stem + ".dat", stem + ".gp", stem + ".png", stem + ".svg", ""};
  // The script is built first so a bad style throws before any file is touched.
  const std::string script = script_for(base);
  write_output_file(files.data, data);
  write_output_file(files.script, script);

  // Run inside the folder so the script's relative names are the ones a
  // user gets; gnuplot writes temporaries that are published on success.
  const fs::path png_part = sim::temporary_for(files.png), svg_part = sim::temporary_for(files.svg);
  const std::string vars = "png_out='" + png_part.filename().string() + "'; svg_out='" +
                           svg_part.filename().string() + "'";
  const auto run = run_captured("cd " + shell_quote(folder.string()) + " && " + shell_quote(gnuplot) + " -e " +
                                shell_quote(vars) + " " + shell_quote(base + ".gp"));
  if (run.exit_code != 0 || !fs::exists(png_part) || !fs::exists(svg_part)) {
    std::error_code ec;
    fs::remove(png_part, ec);
    fs::remove(svg_part, ec);
    throw RenderError("gnuplot failed on " + files.script + " (exit " + std::to_string(run.exit_code) +
                      "): " + run.output);
  }
  publish_output(png_part, files.png);
  publish_output(svg_part, files.svg);
  files.gnuplot_messages = run.output;
  return files;
}

}  // namespace

std::string palette_colour(std::size_t i) {
  // Okabe-Ito minus its yellow, which is too pale on white.
  static const char* const palette[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                        "#e69f00", "#56b4e9", "#000000", "#7f7f7f"};
  return palette[i % 8];
}

ChartFiles render_chart(const LineChart& c, const std::string& stem) {
  if (c.series.empty() && c.fits.empty()) throw RenderError("chart " + stem + ": nothing to plot");
  check_series(c, stem);
  std::vector<const Series*> series;
  for (const Series& s : c.series) series.push_back(&s);
  return run_gnuplot(stem, data_text(c.title, series), [&](const std::string& base) { return script_text(c, base); });
}

Figure side_by_side(LineChart left, LineChart right, int width, int height) {
  Figure f;
  f.width = width;
  f.height = height;
  f.panels.push_back({std::move(left), 0.0, 0.0, 0.5, 1.0, false});
  f.panels.push_back({std::move(right), 0.5, 0.0, 0.5, 1.0, false});
  return f;
}

ChartFiles render_figure(const Figure& f, const std::string& stem) {
  if (f.panels.empty()) throw RenderError("figure " + stem + ": no panels");
  for (const ChartPanel& p : f.panels) {
    if (p.chart.series.empty() && p.chart.fits.empty())
      throw RenderError("figure " + stem + ": panel '" + p.chart.title + "' has nothing to plot");
    check_series(p.chart, stem);
  }
  const std::string title = f.title.empty() ? f.panels.front().chart.title : f.title;
  return run_gnuplot(stem, data_text(title, all_series(f)),
                     [&](const std::string& base) { return figure_script_text(f, base); });
}

}  // namespace crater::render
