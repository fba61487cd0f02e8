// The figures' shared style (figure_style.hpp): labels, markers, value ±
// error text, legend placement and line-fit JSON.
#include "workbench/figures/figure_style.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace crater::figures {

std::string series_label(double diameter, double density_ratio) {
  return fmt::format("D_b = {:g}, ρ_b/ρ_g = {:g}", diameter, density_ratio);
}

std::string json_array(const std::vector<files::JsonObject>& objects) {
  if (objects.empty()) return "[]";
  std::string s = "[\n";
  for (std::size_t i = 0; i < objects.size(); ++i) s += "  " + objects[i].str(2) + (i + 1 < objects.size() ? ",\n" : "\n");
  return s + "]";
}

// As Fig. 4's triangles, circles and squares.
std::pair<int, int> marker_types(std::size_t i) {
  constexpr std::pair<int, int> kMarkers[] = {{9, 8}, {11, 10}, {7, 6}, {5, 4}, {13, 12}, {15, 14}};
  return kMarkers[i % std::size(kMarkers)];
}

render::Series hollow_marker_key() {
  render::Series key;  // a legend entry only: one point gnuplot skips
  key.label = "hollow: not at rest (left out of fits)";
  key.style = "points";
  key.point_type = 6;
  key.colour = "#555555";
  key.x = key.y = {std::nan("")};
  return key;
}

std::string value_with_error(double v, double err) {
  if (!std::isfinite(err) || err <= 0.0) return fmt::format("{:.3f}", v);
  const int decimals = std::clamp(1 - static_cast<int>(std::floor(std::log10(err))), 2, 6);
  return fmt::format("{:.{}f} ± {:.{}f}", v, decimals, err, decimals);
}

files::JsonObject line_fit_json(const LineFit& f) {
  files::JsonObject o;
  o.add("slope", f.slope).add("intercept", f.intercept).add("r2", f.r2);
  o.add("slope_stderr", f.slope_stderr).add("intercept_stderr", f.intercept_stderr);
  o.add("n", static_cast<unsigned long long>(f.n));
  return o;
}

namespace {

// Characters as drawn: UTF-8 continuation bytes and enhanced-text markup
// take no room.
std::size_t drawn_length(const std::string& s) {
  std::size_t n = 0;
  for (const unsigned char c : s)
    if ((c & 0xC0) != 0x80 && c != '_' && c != '^' && c != '{' && c != '}') ++n;
  return n;
}

}  // namespace

double legend_width_px(const render::LineChart& c) {
  std::size_t longest = 0;
  for (const render::Series& s : c.series)
    if (!s.label.empty()) longest = std::max(longest, drawn_length(s.label));
  for (const render::FitLine& f : c.fits)
    if (!f.label.empty()) longest = std::max(longest, drawn_length(f.label));
  if (longest == 0) return 0.0;
  // gnuplot sizes a key by characters of its estimated width, about 0.82 of
  // the font size each here, plus the sample (samplen 3) and the gaps.
  return (0.82 * static_cast<double>(longest) + 8.0) * c.font_size;
}

void make_room_beside(render::LineChart& c, double min_plot_px) {
  const double key = legend_width_px(c);
  constexpr double kLeftMarginPx = 120.0, kGapPx = 30.0;  // tic labels and the y label; key to canvas edge
  c.width = std::max(c.width, static_cast<int>(std::ceil(kLeftMarginPx + min_plot_px + key + 2.0 * kGapPx)));
  c.plot_right = (c.width - key - 2.0 * kGapPx) / c.width;
}

void raise_above_legend(render::LineChart& c, bool left, double panel_w, double panel_h) {
  // gnuplot's margins, measured on its pngcairo output: tic labels and the
  // axis label below and to the left, the title (font + 4) above.
  const double font = c.font_size;
  const double plot_w = panel_w - (100.0 + 3.5 * font);
  const double plot_h = panel_h - (70.0 + 2.5 * font) - (c.title.empty() ? 2.0 * font : 25.0 + 3.0 * (font + 4.0));
  if (!c.xmin || !c.xmax || !c.ymin || !c.ymax || !(plot_w > 0.0) || !(plot_h > 0.0)) return;
  if (c.log_x && !(*c.xmin > 0.0)) return;
  if (c.log_y && !(*c.ymin > 0.0)) return;
  std::size_t entries = 0, longest = 0;
  for (const render::Series& s : c.series)
    if (!s.label.empty()) ++entries, longest = std::max(longest, drawn_length(s.label));
  for (const render::FitLine& f : c.fits)
    if (!f.label.empty()) ++entries, longest = std::max(longest, drawn_length(f.label));
  if (entries == 0) return;
  // One line of the key is about 1.85 font sizes of pixels (spacing 1.2,
  // enhanced text); a character about 0.62, the sample and gaps about five.
  const double key_h = 1.85 * font * static_cast<double>(entries) + 16.0;
  const double key_w = (0.62 * static_cast<double>(longest) + 5.0) * font;
  const double hf = std::min(key_h / plot_h, 0.7), wf = std::min(key_w / plot_w, 1.0);
  const auto tx = [&](double x) { return c.log_x ? std::log(x) : x; };
  const auto ty = [&](double y) { return c.log_y ? std::log(y) : y; };
  const double x0 = tx(*c.xmin), x1 = tx(*c.xmax);
  const double lo = left ? x0 : x1 - wf * (x1 - x0), hi = left ? x0 + wf * (x1 - x0) : x1;
  double top = -std::numeric_limits<double>::infinity();  // the highest thing under the key (axis units)
  const auto consider = [&](double X, double Y) {
    if (std::isfinite(X) && std::isfinite(Y) && X >= lo && X <= hi) top = std::max(top, Y);
  };
  constexpr int kSamples = 64;
  for (const render::Series& s : c.series) {
    const auto valid = [&](std::size_t i) {
      return std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && (!c.log_x || s.x[i] > 0.0) &&
             (!c.log_y || s.y[i] > 0.0);
    };
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (valid(i)) consider(tx(s.x[i]), ty(s.y[i]));
    if (s.style == "points") continue;
    // Segments are straight on the screen, so in axis units.
    for (std::size_t i = 1; i < s.x.size() && i < s.y.size(); ++i) {
      if (!valid(i - 1) || !valid(i)) continue;
      const double ax = tx(s.x[i - 1]), ay = ty(s.y[i - 1]), bx = tx(s.x[i]), by = ty(s.y[i]);
      for (int k = 1; k < kSamples; ++k) {
        const double u = k / static_cast<double>(kSamples);
        consider(ax + u * (bx - ax), ay + u * (by - ay));
      }
    }
  }
  for (const render::FitLine& f : c.fits)
    for (int k = 0; k <= kSamples; ++k) {
      const double X = lo + (hi - lo) * k / static_cast<double>(kSamples);
      const double x = c.log_x ? std::exp(X) : X;
      const double y = f.prefactor * std::pow(x, f.exponent);
      if (!c.log_y || y > 0.0) consider(X, ty(y));
    }
  if (!std::isfinite(top)) return;
  // The key's lower edge sits hf of the height below the top, less a margin.
  const double y0 = ty(*c.ymin), need = y0 + (top - y0) / (1.0 - hf - 0.03);
  if (need > ty(*c.ymax)) c.ymax = c.log_y ? std::exp(need) : need;
}

}  // namespace crater::figures
