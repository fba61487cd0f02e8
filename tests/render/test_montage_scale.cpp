// Montages of world images: every panel that knows its scale is drawn at one
// world-to-pixel scale, with a scale bar of a round length in d_g.
#include <gtest/gtest.h>

#include "render/montage.hpp"

using namespace crater::render;

namespace {

// The width of the run of `colour` pixels along row y.
int run_of(const Image& im, int y, Rgba colour) {
  int n = 0;
  for (int x = 0; x < im.width; ++x) n += im.at(x, y) == colour;
  return n;
}

}  // namespace

TEST(Montage, PanelsShareOneWorldToPixelScale) {
  // Both show a bed 100 d_g wide: one rendered at 4 px per d_g, one at 2.
  const Rgba red{200, 30, 30, 255}, blue{30, 30, 200, 255};
  const std::vector<Panel> panels{{Image(400, 200, red), "fine", 4.0}, {Image(200, 100, blue), "coarse", 2.0}};
  MontageOptions o;
  o.panel_letters = false;
  EXPECT_DOUBLE_EQ(montage_scale(panels, o), 2.0);
  const Image sheet = montage(panels, 2, o);
  // Above the scale bars (lower left corners), each bed is 100 d_g × 2 px wide.
  const int y = o.margin + 10;
  EXPECT_EQ(run_of(sheet, y, red), 200);
  EXPECT_EQ(run_of(sheet, y, blue), 200);

  // panel_width shrinks the scale for all, not for one.
  o.panel_width = 100;
  EXPECT_DOUBLE_EQ(montage_scale(panels, o), 1.0);
  const Image small = montage(panels, 2, o);
  EXPECT_EQ(run_of(small, o.margin + 5, red), 100);
  EXPECT_EQ(run_of(small, o.margin + 5, blue), 100);
}

TEST(Montage, PanelsWithoutAScaleAreDrawnAsTheyAre) {
  const Rgba red{200, 30, 30, 255}, green{30, 200, 30, 255};
  const std::vector<Panel> panels{{Image(300, 100, red), "world", 3.0}, {Image(50, 40, green), "colour bar"}};
  MontageOptions o;
  EXPECT_DOUBLE_EQ(montage_scale(panels, o), 3.0);
  const Image sheet = montage(panels, 2, o);
  EXPECT_EQ(run_of(sheet, o.margin + 45, green), 50);
}

TEST(Montage, ScaleBarIsARoundLengthAFifthOfThePanelAtMost) {
  EXPECT_DOUBLE_EQ(scale_bar_length(4.0, 400), 20.0);   // at most 20 d_g
  EXPECT_DOUBLE_EQ(scale_bar_length(4.0, 300), 10.0);   // at most 15: 10
  EXPECT_DOUBLE_EQ(scale_bar_length(20.0, 960), 5.0);   // at most 9.6: 5
  EXPECT_DOUBLE_EQ(scale_bar_length(0.0, 400), 0.0);    // no scale: no bar
  // The bar is drawn: black pixels in the lower left corner of the panel.
  const std::vector<Panel> panels{{Image(400, 200, Rgba{200, 30, 30, 255}), "", 4.0}};
  MontageOptions o;
  o.panel_letters = false;
  const Image sheet = montage(panels, 1, o);
  int black = 0;
  for (int yy = o.margin + 150; yy < o.margin + 200; ++yy)
    for (int xx = o.margin; xx < o.margin + 120; ++xx) black += sheet.at(xx, yy) == Rgba{0, 0, 0, 255};
  EXPECT_GT(black, 80) << "a bar of 20 d_g = 80 px, a few pixels thick";
}
