#include "workbench/gui/chart_view.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <utility>
#include <vector>

#include "workbench/gui/axis_plot.hpp"

namespace crater::gui {

namespace {
// A value on the panel's axis: its log10 on a log axis (NaN when not positive, so not drawn).
double on_axis(double v, bool log) { return !log ? v : v > 0.0 ? std::log10(v) : std::nan(""); }

std::string axis_label(const std::string& label, bool log) {
  return log ? "log10 of " + plain_label(label) : plain_label(label);
}
}  // namespace

std::string plain_label(const std::string& s) {
  static const std::pair<std::string_view, std::string_view> kWords[] = {
      {"Δ", "d"}, {"μ", "mu"}, {"–", "-"}, {"ρ", "rho"}, {"ξ", "xi"}, {"±", "+-"}, {"≤", "<="}, {"∝", "~"},
      {"²", "^2"}, {"³", "^3"}, {"γ", "gamma"}, {"·", "."}, {"√", "sqrt"}, {"×", "x"}, {"β", "beta"}};
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::string_view rest(s.data() + i, s.size() - i);
    bool replaced = false;
    for (const auto& [from, to] : kWords)
      if (rest.starts_with(from)) {
        out += to;
        i += from.size() - 1;
        replaced = true;
        break;
      }
    if (replaced) continue;
    if (s[i] == '{' || s[i] == '}') continue;
    // Anything else beyond ASCII would print as '?': left out.
    if (static_cast<unsigned char>(s[i]) >= 0x80) continue;
    out += s[i];
  }
  return out;
}

float legend_height(const render::LineChart& c) {
  std::size_t entries = 0;
  for (const render::Series& s : c.series) entries += !s.label.empty();
  for (const render::FitLine& f : c.fits) entries += !f.label.empty();
  return static_cast<float>(entries) * ImGui::GetTextLineHeightWithSpacing() + 4.0f;
}

void draw_line_chart(const char* id, const render::LineChart& c, float height) {
  std::vector<PlotSeries> series;
  double x_lo = HUGE_VAL, x_hi = -HUGE_VAL, y_lo = HUGE_VAL, y_hi = -HUGE_VAL;
  for (std::size_t i = 0; i < c.series.size(); ++i) {
    const render::Series& s = c.series[i];
    PlotSeries p;
    p.label = plain_label(s.label);
    p.colour = colour_from_hex(s.colour.empty() ? render::palette_colour(i) : s.colour);
    p.markers = s.style != "lines";
    p.line = s.style != "points";
    p.dash = s.dash;
    // gnuplot's even point types are the hollow ones (6: circle, 4: square, ...).
    p.hollow = p.markers && s.point_type % 2 == 0;
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      const double x = on_axis(s.x[k], c.log_x), y = on_axis(s.y[k], c.log_y);
      p.x.push_back(x);
      p.y.push_back(y);
      if (std::isfinite(x)) x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
      if (std::isfinite(y)) y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
      if (k < s.y_error.size()) {
        // On a log axis the bar's half-length in log10, from its upper end.
        const double top = on_axis(s.y[k] + s.y_error[k], c.log_y);
        p.y_error.push_back(c.log_y ? top - y : s.y_error[k]);
      }
    }
    series.push_back(std::move(p));
  }
  // y = a x^b: a line in log-log, a curve otherwise; over the data's x range.
  if (x_hi >= x_lo)
    for (const render::FitLine& f : c.fits) {
      PlotSeries p;
      p.label = plain_label(f.label);
      p.colour = colour_from_hex(f.colour);
      // As the gnuplot chart draws it: dt 0 is dashed by the fit's place.
      p.dash = f.dash != 0 ? f.dash : 2 + static_cast<int>(&f - c.fits.data()) % 4;
      const double pad = x_hi > x_lo ? 0.05 * (x_hi - x_lo) : 0.1;
      constexpr int kSamples = 24;
      for (int k = 0; k <= kSamples; ++k) {
        const double xa = x_lo - pad + (x_hi - x_lo + 2.0 * pad) * k / kSamples;
        const double x = c.log_x ? std::pow(10.0, xa) : xa;
        p.x.push_back(xa);
        p.y.push_back(on_axis(f.prefactor * std::pow(x, f.exponent), c.log_y));
      }
      series.push_back(std::move(p));
    }
  PlotAxes axes;
  axes.x_label = axis_label(c.xlabel, c.log_x);
  axes.y_label = axis_label(c.ylabel, c.log_y);
  if (c.xmin) axes.x_min = on_axis(*c.xmin, c.log_x);
  if (c.xmax) axes.x_max = on_axis(*c.xmax, c.log_x);
  // The data's y range, not the fits': a guide line would otherwise stretch
  // the axis far beyond the runs it is drawn against.
  if (y_hi > y_lo) {
    const double pad = 0.06 * (y_hi - y_lo);
    axes.y_min = y_lo - pad;
    axes.y_max = y_hi + pad;
  }
  if (c.ymin) axes.y_min = on_axis(*c.ymin, c.log_y);
  if (c.ymax) axes.y_max = on_axis(*c.ymax, c.log_y);
  axes.height = height;
  axes.legend = true;
  axes.paper = true;
  axis_plot(id, series, axes);
}

}  // namespace crater::gui
