#include "render/montage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "render/render_error.hpp"
#include "render/text.hpp"

namespace crater::render {

namespace {

// One pass of the area average along rows (or columns, by transposed
// indexing): output sample i covers source [i*s, (i+1)*s) with partial
// weights at both ends.
std::vector<float> shrink_axis(const std::vector<float>& in, int n_in, int n_out, int lines, bool along_x,
                               int other) {
  std::vector<float> out(static_cast<std::size_t>(n_out) * static_cast<std::size_t>(lines) * 4, 0.0f);
  const double s = static_cast<double>(n_in) / n_out;
  for (int o = 0; o < n_out; ++o) {
    const double a = o * s, b = (o + 1) * s;
    for (int i = static_cast<int>(std::floor(a)); i < std::min(n_in, static_cast<int>(std::ceil(b))); ++i) {
      const auto w = static_cast<float>((std::min<double>(i + 1, b) - std::max<double>(i, a)) / s);
      for (int l = 0; l < lines; ++l) {
        const std::size_t src = along_x ? (static_cast<std::size_t>(l) * n_in + i) * 4
                                        : (static_cast<std::size_t>(i) * other + l) * 4;
        const std::size_t dst = along_x ? (static_cast<std::size_t>(l) * n_out + o) * 4
                                        : (static_cast<std::size_t>(o) * other + l) * 4;
        for (int k = 0; k < 4; ++k) out[dst + k] += w * in[src + k];
      }
    }
  }
  return out;
}

// Tick step of 1, 2 or 5 times a power of ten giving about `target` ticks.
double nice_step(double span, int target) {
  const double raw = span / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

std::string tick_text(double v, double step) {
  char buf[32];
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  if (std::abs(v) < step * 1e-6) v = 0.0;  // avoid "-0.0"
  if (decimals > 6 || std::abs(v) >= 1e6) std::snprintf(buf, sizeof buf, "%g", v);
  else std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string font_or_default(const std::string& path) { return path.empty() ? default_font_path() : path; }

// A bar of `length` world units on a white plate in the lower left corner,
// its length printed beside it: legible over grains of any colour.
void draw_scale_bar(Image& image, double pixels_per_unit, const Font& font, const std::string& unit) {
  const double length = scale_bar_length(pixels_per_unit, image.width);
  if (!(length > 0.0)) return;
  const int bar = std::max(1, static_cast<int>(std::lround(length * pixels_per_unit)));
  const std::string text = tick_text(length, length) + " " + unit;
  const int pad = 6, thick = std::max(3, font.line_height() / 5);
  const int plate_w = bar + 3 * pad + font.text_width(text), plate_h = std::max(font.line_height(), thick) + 2 * pad;
  const int x0 = pad, y0 = image.height - pad - plate_h;
  if (x0 < 0 || y0 < 0 || plate_w + x0 > image.width) return;
  const Rgba white{255, 255, 255, 255}, black{0, 0, 0, 255};
  for (int y = y0; y < y0 + plate_h; ++y)
    for (int x = x0; x < x0 + plate_w; ++x) image.set(x, y, white);
  const int bar_y = y0 + plate_h / 2 - thick / 2;
  for (int y = bar_y; y < bar_y + thick; ++y)
    for (int x = x0 + pad; x < x0 + pad + bar; ++x) image.set(x, y, black);
  for (int y = bar_y - thick; y < bar_y + 2 * thick; ++y)  // end ticks
    for (const int x : {x0 + pad, x0 + pad + bar - 1}) image.set(x, y, black);
  font.draw(image, x0 + 2 * pad + bar, y0 + pad + font.ascender(), text, black);
}

}  // namespace

double scale_bar_length(double pixels_per_unit, int panel_width) {
  if (!(pixels_per_unit > 0.0) || panel_width <= 0) return 0.0;
  const double most = 0.2 * panel_width / pixels_per_unit;
  const double p = std::pow(10.0, std::floor(std::log10(most)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= most * (1.0 + 1e-9)) return m * p;
  return p;
}

double montage_scale(const std::vector<Panel>& panels, const MontageOptions& o) {
  double scale = 0.0;
  for (const Panel& p : panels) {
    if (!(p.pixels_per_unit > 0.0) || p.image.width <= 0) continue;
    const double shrink = o.panel_width > 0 && p.image.width > o.panel_width
                              ? static_cast<double>(o.panel_width) / p.image.width
                              : 1.0;
    const double s = p.pixels_per_unit * shrink;
    scale = scale > 0.0 ? std::min(scale, s) : s;
  }
  return scale;
}

Image downscale(const Image& src, int width) {
  if (width <= 0 || src.width <= width) return src;
  const int height = std::max(1, static_cast<int>(std::lround(static_cast<double>(src.height) * width / src.width)));
  std::vector<float> px(src.rgba.begin(), src.rgba.end());
  px = shrink_axis(px, src.width, width, src.height, true, 0);
  px = shrink_axis(px, src.height, height, width, false, width);
  Image out(width, height);
  for (std::size_t i = 0; i < out.rgba.size(); ++i)
    out.rgba[i] = static_cast<std::uint8_t>(std::clamp(std::lround(px[i]), 0L, 255L));
  return out;
}

Image montage(const std::vector<Panel>& panels, int columns, const MontageOptions& o) {
  if (panels.empty()) throw RenderError("montage: no panels");
  if (columns < 1) throw RenderError("montage: columns must be >= 1, got " + std::to_string(columns));
  const std::string font_path = font_or_default(o.font_path);
  const Font font(font_path, o.font_size);

  std::vector<Image> images;
  std::vector<std::string> captions;
  int cell_w = 0, panel_h = 0;
  bool any_caption = false;
  const double scale = montage_scale(panels, o);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Panel& p = panels[i];
    if (p.pixels_per_unit > 0.0) {
      // To the common scale: a world unit is `scale` pixels in every panel.
      const int w = std::max(1, static_cast<int>(std::lround(p.image.width * scale / p.pixels_per_unit)));
      images.push_back(downscale(p.image, w));
      draw_scale_bar(images.back(), scale, font, o.scale_unit);
    } else {
      images.push_back(downscale(p.image, o.panel_width));
    }
    std::string c;
    if (o.panel_letters) {
      c.push_back(static_cast<char>('a' + i % 26));
      if (!panels[i].caption.empty()) c.append("  ");
    }
    c.append(panels[i].caption);
    any_caption = any_caption || !c.empty();
    cell_w = std::max({cell_w, images.back().width, font.text_width(c)});
    panel_h = std::max(panel_h, images.back().height);
    captions.push_back(std::move(c));
  }
  const int caption_h = any_caption ? o.caption_gap + font.line_height() : 0;
  const int cell_h = panel_h + caption_h;
  const int n = static_cast<int>(panels.size());
  const int cols = std::min(columns, n), rows = (n + columns - 1) / columns;

  const std::optional<Font> title_font =
      o.title.empty() ? std::nullopt : std::optional<Font>(std::in_place, font_path, o.title_size);
  const int title_h = title_font ? title_font->line_height() + o.rows_gap : 0;
  const int grid_w = cols * cell_w + (cols - 1) * o.columns_gap;
  const int width = 2 * o.margin + std::max(grid_w, title_font ? title_font->text_width(o.title) : 0);
  const int height = 2 * o.margin + title_h + rows * cell_h + (rows - 1) * o.rows_gap;
  Image sheet(width, height, o.background);

  if (title_font)
    title_font->draw(sheet, (width - title_font->text_width(o.title)) / 2, o.margin + title_font->ascender(), o.title,
                     o.text_colour);
  const int grid_x = (width - grid_w) / 2;
  for (int i = 0; i < n; ++i) {
    const int cx = grid_x + (i % columns) * (cell_w + o.columns_gap);
    const int cy = o.margin + title_h + (i / columns) * (cell_h + o.rows_gap);
    const Image& im = images[static_cast<std::size_t>(i)];
    sheet.blit(im, cx + (cell_w - im.width) / 2, cy + (panel_h - im.height) / 2);
    const std::string& c = captions[static_cast<std::size_t>(i)];
    if (!c.empty())
      font.draw(sheet, cx + (cell_w - font.text_width(c)) / 2, cy + panel_h + o.caption_gap + font.ascender(), c,
                o.text_colour);
  }
  return sheet;
}

Image colour_bar(const std::vector<Rgba>& ramp, double lo, double hi, const std::string& label, int width, int height,
                 int font_size) {
  if (ramp.empty()) throw RenderError("colour_bar: empty colour ramp");
  if (!(hi > lo)) throw RenderError("colour_bar: need hi > lo");
  const Font font(default_font_path(), font_size > 0 ? font_size : std::clamp(height / 5, 9, 24));
  const int pad = 4, tick_len = 5, line = font.line_height();
  const int bar_h = height - 2 * pad - tick_len - line - (label.empty() ? 0 : line);
  const double step = nice_step(hi - lo, 5);
  const double first = std::ceil(lo / step - 1e-9) * step;
  // Side room so the end tick numbers are not clipped.
  const int side = pad + std::max(font.text_width(tick_text(lo, step)), font.text_width(tick_text(hi, step))) / 2;
  const int bar_w = width - 2 * side;
  if (bar_h < 4 || bar_w < 8)
    throw RenderError("colour_bar: " + std::to_string(width) + "x" + std::to_string(height) + " is too small");

  Image bar(width, height);
  const Rgba black{0, 0, 0, 255};
  for (int x = 0; x < bar_w; ++x) {
    const double t = bar_w > 1 ? static_cast<double>(x) / (bar_w - 1) * static_cast<double>(ramp.size() - 1) : 0.0;
    const auto i = std::min(static_cast<std::size_t>(t), ramp.size() - 1);
    const Rgba a = ramp[i], b = ramp[std::min(i + 1, ramp.size() - 1)];
    const double f = t - static_cast<double>(i);
    const auto lerp = [f](std::uint8_t u, std::uint8_t v) { return static_cast<std::uint8_t>(std::lround(u + f * (v - u))); };
    const Rgba c{lerp(a.r, b.r), lerp(a.g, b.g), lerp(a.b, b.b), 255};
    for (int y = 0; y < bar_h; ++y) bar.set(side + x, pad + y, c);
  }
  for (int x = side - 1; x <= side + bar_w; ++x) bar.set(x, pad - 1, black), bar.set(x, pad + bar_h, black);
  for (int y = pad - 1; y <= pad + bar_h; ++y) bar.set(side - 1, y, black), bar.set(side + bar_w, y, black);
  for (int k = 0;; ++k) {  // integer count: repeated += step would drift
    const double v = first + k * step;
    if (v > hi + step * 1e-9) break;
    const int x = side + static_cast<int>(std::lround((v - lo) / (hi - lo) * (bar_w - 1)));
    for (int y = 0; y < tick_len; ++y) bar.set(x, pad + bar_h + 1 + y, black);
    const std::string s = tick_text(v, step);
    font.draw(bar, x - font.text_width(s) / 2, pad + bar_h + 1 + tick_len + font.ascender(), s, black);
  }
  if (!label.empty())
    font.draw(bar, (width - font.text_width(label)) / 2, pad + bar_h + 1 + tick_len + line + font.ascender(), label,
              black);
  return bar;
}

}  // namespace crater::render
