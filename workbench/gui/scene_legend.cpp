#include "workbench/gui/scene_legend.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace crater::gui {

namespace {
ImU32 im_colour(const render::Rgba& c) { return IM_COL32(c.r, c.g, c.b, 255); }
}  // namespace

void draw_scene_legend(ImDrawList* dl, const LegendPlace& place, render::ColourMode mode,
                       const render::FrameInfo& frame, const sim::Box& box, double band_width) {
  const bool bands = mode == render::ColourMode::InitialX;
  double lo = frame.range.min, hi = frame.range.max;
  // InitialX has no range of its own: the bands span the box's width, one ramp step a band.
  int steps = 64;
  if (bands) {
    lo = box.x_min;
    hi = box.x_min + box.width;
    steps = band_width > 0.0 ? std::clamp(static_cast<int>(std::lround(box.width / band_width)), 1, 256) : 1;
  }
  const std::vector<render::Rgba> ramp = render::colour_bar(mode, steps);
  std::string label = render::mode_label(mode);
  if (bands) {
    char text[96];
    std::snprintf(text, sizeof text, "  [d_g], bands %.3g wide", band_width);
    label += text;
  } else if (mode == render::ColourMode::Force) {
    label += ", top: 99th pct of the grains' contacts; ball's in orange";
  }
  const float pad = 6.0f, bar_h = 12.0f;
  const float w = std::clamp(place.width * 0.38f, 180.0f, 420.0f);
  const float text_w = ImGui::CalcTextSize(label.c_str()).x;
  const float box_w = std::max(w, text_w) + 2.0f * pad;
  const float line = ImGui::GetTextLineHeight();
  const ImVec2 a(place.corner.x + 4.0f, place.corner.y + 4.0f);
  const ImVec2 b(a.x + box_w, a.y + pad + line + 2.0f + bar_h + 2.0f + line + pad);
  dl->AddRectFilled(a, b, IM_COL32(255, 255, 255, 220), 3.0f);
  dl->AddText(ImVec2(a.x + pad, a.y + pad), IM_COL32(0, 0, 0, 255), label.c_str());
  const float x0 = a.x + pad, y0 = a.y + pad + line + 2.0f, step = w / static_cast<float>(ramp.size());
  for (std::size_t k = 0; k < ramp.size(); ++k)
    dl->AddRectFilled(ImVec2(x0 + step * static_cast<float>(k), y0), ImVec2(x0 + step * static_cast<float>(k + 1), y0 + bar_h),
                      im_colour(ramp[k]));
  dl->AddRect(ImVec2(x0, y0), ImVec2(x0 + w, y0 + bar_h), IM_COL32(60, 60, 60, 255));
  char low[32], high[32];
  std::snprintf(low, sizeof low, "%.3g", lo);
  std::snprintf(high, sizeof high, "%.3g", hi);
  const float ty = y0 + bar_h + 2.0f;
  dl->AddText(ImVec2(x0, ty), IM_COL32(0, 0, 0, 255), low);
  dl->AddText(ImVec2(x0 + w - ImGui::CalcTextSize(high).x, ty), IM_COL32(0, 0, 0, 255), high);
}

}  // namespace crater::gui
