#pragma once
// Figure sheets: panels in a grid with captions (paper-style "a  t = 0.50, ..."),
// and a labelled colour bar to sit beside them.
#include <string>
#include <vector>

#include "render/image.hpp"

namespace crater::render {

struct Panel {
  Image image;
  std::string caption;
};

struct MontageOptions {
  int columns_gap = 16;       // between cells, pixels
  int rows_gap = 16;
  int margin = 16;            // around the whole sheet
  int caption_gap = 6;        // panel bottom to caption top
  int font_size = 18;         // captions and letters, pixels
  bool panel_letters = true;  // prefix "a  ", "b  ", ... to the captions
  int panel_width = 0;        // > 0: shrink each wider panel to this width (area average)
  std::string title;          // optional line above the grid
  int title_size = 24;
  Rgba background{255, 255, 255, 255};
  Rgba text_colour{0, 0, 0, 255};
  std::string font_path;      // empty: default_font_path()
};

// Cells are as wide as the widest panel or caption and as tall as the tallest
// panel plus one caption line; each panel and caption is centred in its cell.
// Throws RenderError for no panels or columns < 1.
Image montage(const std::vector<Panel>& panels, int columns, const MontageOptions& options = {});

// Area-averaging shrink to `width` (height keeps the aspect ratio); box
// weights are fractional so non-integer factors stay crisp, not aliased.
// Returns the input unchanged if it is already no wider than `width`.
Image downscale(const Image& src, int width);

// A horizontal bar of `ramp` (interpolated, lo on the left) with tick marks,
// "nice" tick numbers (1/2/5 x 10^k) and `label` centred underneath.
// Throws RenderError if the size cannot hold the bar and two text lines.
Image colour_bar(const std::vector<Rgba>& ramp, double lo, double hi, const std::string& label, int width,
                 int height, int font_size = 0 /* 0: chosen from height */);

}  // namespace crater::render
