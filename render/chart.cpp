#include "chart.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "png_io.hpp"  // RenderError

namespace fs = std::filesystem;

namespace crater::render {

namespace detail {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string find_program(const std::string& name) {
  const auto runnable = [](const std::string& p) { return fs::is_regular_file(p) && ::access(p.c_str(), X_OK) == 0; };
  if (name.find('/') != std::string::npos) return runnable(name) ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && runnable(dir + "/" + name)) return dir + "/" + name;
  return "";
}

CommandOutput run_captured(const std::string& shell_command) {
  CommandOutput r;
  FILE* pipe = ::popen((shell_command + " 2>&1").c_str(), "r");
  if (!pipe) throw RenderError("cannot start a shell for: " + shell_command + " (" + std::strerror(errno) + ")");
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) r.output.append(buf, n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

void write_file_atomic(const std::string& path, const std::string& contents) {
  const std::string part = path + ".part";
  {
    std::ofstream out(part, std::ios::binary);
    if (!out) throw RenderError("cannot write " + path + ": " + std::strerror(errno));
    out << contents;
    out.close();
    if (!out) {
      fs::remove(part);
      throw RenderError("cannot write " + path + " (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(part, path, ec);
  if (ec) throw RenderError("cannot rename " + part + " to " + path + ": " + ec.message());
}

}  // namespace detail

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

std::string data_text(const LineChart& c) {
  std::string d = "# " + c.title + "\n# One block per series, separated by two blank lines (gnuplot `index`).\n";
  for (std::size_t i = 0; i < c.series.size(); ++i) {
    const Series& s = c.series[i];
    d += (i ? "\n\n" : "") + std::string("# index ") + std::to_string(i) + ": " + s.label + "\n# x y\n";
    for (std::size_t k = 0; k < s.x.size(); ++k) d += num(s.x[k]) + " " + num(s.y[k]) + "\n";
  }
  return d;
}

std::string plot_clause(const Series& s, std::size_t index, const std::string& dat) {
  std::string with;
  if (s.style == "lines") with = "lines lw 2";
  else if (s.style == "points") with = "points pt " + std::to_string(s.point_type) + " ps 1.2";
  else if (s.style == "linespoints") with = "linespoints lw 2 pt " + std::to_string(s.point_type) + " ps 1.2";
  else throw RenderError("series '" + s.label + "': unknown style '" + s.style + "' (lines, points, linespoints)");
  if (!s.colour.empty()) with += " lc rgb " + gp_string(s.colour);
  return gp_string(dat) + " index " + std::to_string(index) + " using 1:2 with " + with + " title " + gp_string(s.label);
}

std::string script_text(const LineChart& c, const std::string& base) {
  const std::string term_opts = "size " + std::to_string(c.width) + "," + std::to_string(c.height) +
                                (c.enhanced_text ? " enhanced" : " noenhanced") + " font \"DejaVu Sans," +
                                std::to_string(c.font_size) + "\" linewidth 1.5";
  std::string g;
  g += "# " + c.title + "\n";
  g += "# Written by crater (render/chart.cpp). Re-run from this folder with:  gnuplot " + base + ".gp\n";
  g += "# Reads " + base + ".dat (one block per series, chosen with `index`) and writes\n";
  g += "# " + base + ".png and " + base + ".svg. Labels use gnuplot enhanced text: _{sub} ^{sup}.\n\n";
  g += "# crater passes temporary names here and renames the files when gnuplot succeeds.\n";
  g += "if (!exists(\"png_out\")) png_out = " + gp_string(base + ".png") + "\n";
  g += "if (!exists(\"svg_out\")) svg_out = " + gp_string(base + ".svg") + "\n\n";
  g += "set encoding utf8\n";
  g += "set title " + gp_string(c.title) + " font \"," + std::to_string(c.font_size + 4) + "\"\n";
  g += "set xlabel " + gp_string(c.xlabel) + "\nset ylabel " + gp_string(c.ylabel) + "\n";
  g += "set key " + c.legend_position + " opaque box spacing 1.2 samplen 3 width 1\n";
  g += "set grid lc rgb \"#dddddd\" lw 1\nset border lw 1.5\n";
  // Okabe-Ito colours (colour-blind safe) minus its yellow, which is too pale
  // on white; series i uses linetype i+1, repeating after eight.
  const char* palette[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#000000", "#7f7f7f"};
  for (int i = 0; i < 8; ++i)
    g += "set linetype " + std::to_string(i + 1) + " lc rgb \"" + palette[i] + "\" lw 2 pt 7\n";
  g += "set linetype cycle 8\n";
  g += "set samples 500         # smooth fit lines\n";
  // Decade labels as 10^n: gnuplot's default mixes "100000" with "1x10^6".
  const std::string decades = c.enhanced_text ? " \"10^{%L}\"" : " \"1e%L\"";
  for (const auto& [log, axis] : {std::pair{c.log_x, "x"}, std::pair{c.log_y, "y"}})
    g += log ? std::string("set logscale ") + axis + " 10\nset format " + axis + decades + "\nset m" + axis + "tics 10\n"
             : std::string("set m") + axis + "tics\n";
  g += "set xrange " + range(c.xmin, c.xmax) + "\nset yrange " + range(c.ymin, c.ymax) + "\n\n";
  g += "set terminal pngcairo " + term_opts + "\nset output png_out\nplot \\\n";
  const std::string dat = base + ".dat";
  std::size_t n = 0;
  const std::size_t total = c.series.size() + c.fits.size();
  for (std::size_t i = 0; i < c.series.size(); ++i, ++n)
    g += "  " + plot_clause(c.series[i], i, dat) + (n + 1 < total ? ", \\\n" : "\n");
  for (std::size_t i = 0; i < c.fits.size(); ++i, ++n) {
    const FitLine& f = c.fits[i];
    g += "  " + num(f.prefactor) + "*x**(" + num(f.exponent) + ") with lines lw 2 dt " + std::to_string(2 + i % 4) +
         " lc rgb \"#333333\" title " + gp_string(f.label) + (n + 1 < total ? ", \\\n" : "\n");
  }
  g += "\nset terminal svg " + term_opts + " background rgb \"white\"\nset output svg_out\nreplot\nunset output\n";
  return g;
}

}  // namespace

ChartFiles render_chart(const LineChart& c, const std::string& stem) {
  if (c.series.empty() && c.fits.empty()) throw RenderError("chart " + stem + ": nothing to plot");
  for (const Series& s : c.series) {
    if (s.x.size() != s.y.size())
      throw RenderError("chart " + stem + ": series '" + s.label + "' has " + std::to_string(s.x.size()) + " x but " +
                        std::to_string(s.y.size()) + " y values");
    if (s.x.empty()) throw RenderError("chart " + stem + ": series '" + s.label + "' has no points");
  }
  const fs::path stem_path(stem);
  const std::string base = stem_path.filename().string();
  const fs::path folder = stem_path.has_parent_path() ? stem_path.parent_path() : fs::path(".");
  if (base.empty()) throw RenderError("chart stem names a folder, not a file: " + stem);
  if (!fs::is_directory(folder)) throw RenderError("chart output folder does not exist: " + folder.string());
  const std::string gnuplot = detail::find_program("gnuplot");
  if (gnuplot.empty()) throw RenderError("gnuplot not found: apt-get install gnuplot-nox");

  ChartFiles files{stem + ".dat", stem + ".gp", stem + ".png", stem + ".svg", ""};
  // The script is built first so a bad style throws before any file is touched.
  const std::string script = script_text(c, base);
  detail::write_file_atomic(files.data, data_text(c));
  detail::write_file_atomic(files.script, script);

  // Run inside the folder so the script's relative names are the ones a user gets.
  const std::string vars = "png_out='" + base + ".png.part'; svg_out='" + base + ".svg.part'";
  const auto run = detail::run_captured("cd " + detail::shell_quote(folder.string()) + " && " +
                                        detail::shell_quote(gnuplot) + " -e " + detail::shell_quote(vars) + " " +
                                        detail::shell_quote(base + ".gp"));
  const std::string png_part = files.png + ".part", svg_part = files.svg + ".part";
  if (run.exit_code != 0 || !fs::exists(png_part) || !fs::exists(svg_part)) {
    fs::remove(png_part);
    fs::remove(svg_part);
    throw RenderError("gnuplot failed on " + files.script + " (exit " + std::to_string(run.exit_code) +
                      "): " + run.output);
  }
  std::error_code ec;
  fs::rename(png_part, files.png, ec);
  if (!ec) fs::rename(svg_part, files.svg, ec);
  if (ec) throw RenderError("cannot rename gnuplot output for " + stem + ": " + ec.message());
  files.gnuplot_messages = run.output;
  return files;
}

ChartFiles energy_partition_chart(const std::string& energy_csv, const std::string& stem, const std::string& title) {
  std::ifstream in(energy_csv);
  if (!in) throw RenderError("cannot read " + energy_csv + ": " + std::strerror(errno));
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::size_t> column;
  {
    std::stringstream header(line);
    std::size_t i = 0;
    for (std::string name; std::getline(header, name, ',');) column[name] = i++;
  }
  std::vector<std::vector<double>> rows;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (line.empty()) continue;
    std::vector<double> v;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) {
      char* end = nullptr;
      v.push_back(std::strtod(f.c_str(), &end));
      if (end == f.c_str()) throw RenderError(energy_csv + " line " + std::to_string(line_no) + ": not a number: " + f);
    }
    if (v.size() != column.size())
      throw RenderError(energy_csv + " line " + std::to_string(line_no) + ": " + std::to_string(v.size()) +
                        " fields, header has " + std::to_string(column.size()));
    rows.push_back(std::move(v));
  }
  if (rows.empty()) throw RenderError(energy_csv + ": no data rows");

  // Sums of columns, so K_g = trans + rot and D_bg = normal + tangential.
  const auto col = [&](std::initializer_list<const char*> names) {
    std::vector<std::size_t> idx;
    for (const char* n : names) {
      const auto it = column.find(n);
      if (it == column.end()) throw RenderError(energy_csv + ": missing column " + n);
      idx.push_back(it->second);
    }
    std::vector<double> out;
    for (const auto& r : rows) {
      double s = 0.0;
      for (std::size_t i : idx) s += r[i];
      out.push_back(s);
    }
    return out;
  };
  LineChart chart;
  chart.title = title;
  chart.xlabel = "time t  [(d_g/g)^{1/2}]";
  chart.ylabel = "energy / E_0";
  chart.ymin = -0.05;
  chart.ymax = 1.0;
  chart.legend_position = "right center";  // top right would hide D_gg^t, which climbs to ~0.7
  const std::vector<double> t = col({"t"});
  const auto add = [&](const char* label, std::vector<double> y) {
    Series s;
    s.label = label;
    s.x = t;
    s.y = std::move(y);
    chart.series.push_back(std::move(s));
  };
  add("ΔU_b  ball potential", col({"U_b_over_E0"}));
  add("K_b  ball kinetic", col({"K_b_over_E0"}));
  add("K_g  grain kinetic", col({"K_g_trans_over_E0", "K_g_rot_over_E0"}));
  add("D_{gg}^n  grain–grain normal damping", col({"D_gg_n_over_E0"}));
  add("D_{gg}^{tμ}  grain–grain friction", col({"D_gg_t_over_E0"}));
  add("ΔU_g  grain potential", col({"dU_g_over_E0"}));
  add("D_{bg}  ball–grain dissipation", col({"D_bg_n_over_E0", "D_bg_t_over_E0"}));
  return render_chart(chart, stem);
}

}  // namespace crater::render
