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
  // > 0: the image's world scale, pixels per world unit (d_g). Every panel
  // that gives one is drawn at one scale (the smallest among them, after
  // panel_width), so the same length is the same number of pixels in each,
  // and carries a scale bar; 0: drawn as it is, without a bar.
  double pixels_per_unit = 0.0;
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
  std::string scale_unit = "d_g";  // the scale bar's unit, printed after its length
};

// The length of a panel's scale bar in world units: 1, 2 or 5 times a power
// of ten, the longest no wider than a fifth of the panel.
double scale_bar_length(double pixels_per_unit, int panel_width);

// The one scale the montage draws scaled panels at (pixels per world unit):
// the smallest of theirs, after each is shrunk to options.panel_width; 0 when
// no panel gives a scale.
double montage_scale(const std::vector<Panel>& panels, const MontageOptions& options = {});

// Cells are as wide as the widest panel or caption and as tall as the tallest
// panel plus one caption line; each panel and caption is centred in its cell.
// Panels with a scale are first shrunk to montage_scale and given a scale
// bar in their lower left corner.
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
