#include "workbench/gui/axis_plot.hpp"

#include <algorithm>
#include <cmath>
#include <vector>
#include <cstdio>
#include <cstdlib>

namespace crater::gui {

namespace {
// On and off lengths [px] of each dashtype, repeated along the line.
std::vector<float> dash_pattern(int dash) {
  switch (dash) {
    case 2: return {8, 5};
    case 3: return {2, 4};
    case 4: return {8, 4, 2, 4};
    case 5: return {8, 4, 2, 4, 2, 4};
    default: return {};
  }
}

void draw_polyline(ImDrawList* dl, const std::vector<ImVec2>& pts, ImU32 colour, float width, int dash) {
  if (pts.size() < 2) return;
  const std::vector<float> pattern = dash_pattern(dash);
  if (pattern.empty()) {
    dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), colour, 0, width);
    return;
  }
  std::size_t k = 0;        // the pattern's piece
  float left = pattern[0];  // of it, still to draw or skip [px]
  for (std::size_t i = 1; i < pts.size(); ++i) {
    ImVec2 a = pts[i - 1];
    const ImVec2 b = pts[i];
    float seg = std::hypot(b.x - a.x, b.y - a.y);
    while (seg > 0.0f) {
      const float step = std::min(seg, left);
      const ImVec2 c(a.x + (b.x - a.x) * step / seg, a.y + (b.y - a.y) * step / seg);
      if (k % 2 == 0) dl->AddLine(a, c, colour, width);
      a = c;
      seg -= step;
      left -= step;
      if (left <= 0.0f) {
        k = (k + 1) % pattern.size();
        left = pattern[k];
      }
    }
  }
}
}  // namespace

namespace {

constexpr float kLeftMargin = 52.0f;   // room for the y tick labels
constexpr float kBottomMargin = 30.0f; // x tick labels and the x axis's name
constexpr float kTopMargin = 22.0f;    // the y axis's name
constexpr float kRightMargin = 8.0f;

struct Range {
  double lo = 0.0, hi = 1.0;
};

Range data_range(const std::vector<PlotSeries>& series, bool x) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const PlotSeries& s : series)
    for (double v : x ? s.x : s.y)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (lo > hi) return {0.0, 1.0};
  if (hi - lo < 1e-12 * std::max(1.0, std::fabs(hi))) {
    // A flat line: a band around it, so it sits in the middle.
    const double pad = std::max(std::fabs(hi) * 0.05, 1e-9);
    return {lo - pad, hi + pad};
  }
  return {lo, hi};
}

std::string tick_text(double v, double step) {
  char b[32];
  if (std::fabs(v) < 1e-12 * step) v = 0.0;
  const double a = std::max(std::fabs(v), step);
  if (a >= 1e5 || a < 1e-3)
    std::snprintf(b, sizeof b, "%.1e", v);
  else
    std::snprintf(b, sizeof b, "%.*f", std::max(0, static_cast<int>(-std::floor(std::log10(step)))), v);
  return b;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int wanted) {
  std::vector<double> t;
  if (!(hi > lo) || wanted < 1) return t;
  const double raw = (hi - lo) / wanted;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  const double step = (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) t.push_back(v);
  return t;
}

ImU32 colour_from_hex(const std::string& hex) {
  if (hex.size() != 7 || hex[0] != '#') return IM_COL32(80, 80, 80, 255);
  const unsigned long v = std::strtoul(hex.c_str() + 1, nullptr, 16);
  return IM_COL32((v >> 16) & 0xff, (v >> 8) & 0xff, v & 0xff, 255);
}

void axis_plot(const char* id, const std::vector<PlotSeries>& series, const PlotAxes& axes) {
  ImGui::PushID(id);
  const float width = std::max(120.0f, ImGui::GetContentRegionAvail().x);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(width, axes.height));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p0(origin.x + kLeftMargin, origin.y + kTopMargin);
  const ImVec2 p1(origin.x + width - kRightMargin, origin.y + axes.height - kBottomMargin);
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text), grid = IM_COL32(128, 128, 128, 60);
  dl->AddRectFilled(p0, p1, axes.paper ? IM_COL32(255, 255, 255, 255) : IM_COL32(255, 255, 255, 18));
  dl->AddText(ImVec2(origin.x + 2, origin.y), text, axes.y_label.c_str());

  Range xr = data_range(series, true), yr = data_range(series, false);
  if (axes.bars && !series.empty() && series[0].x.size() > 1) {
    // Half a bar's spacing beyond the first and last bars.
    const double half = 0.5 * (xr.hi - xr.lo) / static_cast<double>(series[0].x.size() - 1);
    xr = {xr.lo - half, xr.hi + half};
  }
  if (axes.x_min) xr.lo = *axes.x_min;
  if (axes.x_max) xr.hi = *axes.x_max;
  if (axes.y_min) yr.lo = *axes.y_min;
  if (axes.y_max) yr.hi = *axes.y_max;
  if (axes.bars && !axes.y_min) yr.lo = std::min(0.0, yr.lo);
  if (!(xr.hi > xr.lo)) xr.hi = xr.lo + 1.0;
  if (!(yr.hi > yr.lo)) yr.hi = yr.lo + 1.0;
  const auto sx = [&](double x) { return p0.x + static_cast<float>((x - xr.lo) / (xr.hi - xr.lo)) * (p1.x - p0.x); };
  const auto sy = [&](double y) { return p1.y - static_cast<float>((y - yr.lo) / (yr.hi - yr.lo)) * (p1.y - p0.y); };

  // Ticks, grid lines and their labels.
  const int x_wanted = std::max(2, static_cast<int>((p1.x - p0.x) / 70.0f));
  // A tall plot (a sweep's figure) still gets a readable handful.
  const int y_wanted = std::clamp(static_cast<int>((p1.y - p0.y) / 20.0f), 2, 10);
  std::vector<double> xt = nice_ticks(xr.lo, xr.hi, x_wanted), yt = nice_ticks(yr.lo, yr.hi, y_wanted);
  // A short plot keeps every other y tick until its labels no longer touch.
  while (yt.size() > 2 && (p1.y - p0.y) * static_cast<float>((yt[1] - yt[0]) / (yr.hi - yr.lo)) < 14.0f) {
    std::vector<double> kept;
    for (std::size_t i = 0; i < yt.size(); i += 2) kept.push_back(yt[i]);
    yt = std::move(kept);
  }
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double v : xt) {
    const float x = sx(v);
    dl->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), grid);
    const std::string s = tick_text(v, xstep);
    const float w = ImGui::CalcTextSize(s.c_str()).x;
    // Kept inside the plot's width: the last label would be cut at the window's edge.
    const float left = std::clamp(x - 0.5f * w, origin.x, origin.x + width - w);
    dl->AddText(ImVec2(left, p1.y + 1), text, s.c_str());
  }
  for (double v : yt) {
    const float y = sy(v);
    dl->AddLine(ImVec2(p0.x, y), ImVec2(p1.x, y), grid);
    const std::string s = tick_text(v, ystep);
    const float w = ImGui::CalcTextSize(s.c_str()).x;
    dl->AddText(ImVec2(p0.x - w - 3, y - 7), text, s.c_str());
  }
  dl->AddRect(p0, p1, IM_COL32(160, 160, 160, 255));
  const float xw = ImGui::CalcTextSize(axes.x_label.c_str()).x;
  dl->AddText(ImVec2(0.5f * (p0.x + p1.x) - 0.5f * xw, p1.y + 14), text, axes.x_label.c_str());

  // The data, clipped to the plot area.
  dl->PushClipRect(p0, p1, true);
  for (const PlotSeries& s : series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.markers) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        const ImVec2 c(sx(s.x[i]), sy(s.y[i]));
        if (i < s.y_error.size() && s.y_error[i] > 0.0)
          dl->AddLine(ImVec2(c.x, sy(s.y[i] - s.y_error[i])), ImVec2(c.x, sy(s.y[i] + s.y_error[i])), s.colour, 1.5f);
        if (s.hollow)
          dl->AddCircle(c, 4.0f, s.colour, 0, 1.5f);
        else
          dl->AddCircleFilled(c, 4.0f, s.colour);
      }
      if (!s.line) continue;
    }
    if (axes.bars) {
      const float half = n > 1 ? 0.4f * (sx(s.x[1]) - sx(s.x[0])) : 4.0f;
      for (std::size_t i = 0; i < n; ++i)
        if (std::isfinite(s.y[i])) dl->AddRectFilled(ImVec2(sx(s.x[i]) - half, sy(s.y[i])), ImVec2(sx(s.x[i]) + half, sy(std::max(0.0, yr.lo))), s.colour);
      continue;
    }
    // Long histories are thinned to about two points a pixel.
    const std::size_t stride = std::max<std::size_t>(1, n / static_cast<std::size_t>(2.0f * (p1.x - p0.x)));
    std::vector<ImVec2> line;
    for (std::size_t i = 0; i < n; i += stride) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        draw_polyline(dl, line, s.colour, 1.5f, s.dash);
        line.clear();
        continue;
      }
      line.emplace_back(sx(s.x[i]), sy(s.y[i]));
    }
    if (n > 0 && (n - 1) % stride != 0 && std::isfinite(s.x[n - 1]) && std::isfinite(s.y[n - 1]))
      line.emplace_back(sx(s.x[n - 1]), sy(s.y[n - 1]));
    draw_polyline(dl, line, s.colour, 1.5f, s.dash);
  }
  dl->PopClipRect();

  if (axes.legend)
    for (const PlotSeries& s : series)
      if (!s.label.empty()) {
        // A swatch in the series' colour on white (black must show too), then its label.
        const ImVec2 at = ImGui::GetCursorScreenPos();
        dl->AddRectFilled(at, ImVec2(at.x + 30, at.y + 13), IM_COL32(255, 255, 255, 255));
        draw_polyline(dl, {ImVec2(at.x + 3, at.y + 6.5f), ImVec2(at.x + 27, at.y + 6.5f)}, s.colour, 2.5f, s.dash);
        ImGui::Dummy(ImVec2(32, 13));
        ImGui::SameLine();
        ImGui::TextUnformatted(s.label.c_str());
      }
  ImGui::PopID();
}

}  // namespace crater::gui
