// The layout of the committed figures, computed before gnuplot draws them:
// the timeline's phase labels never overlap, the accuracy chart's legend
// fits beside its plot uncut, and the Fig. 3 charts' guide slopes are those
// of the shape each draws.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "render/chart.hpp"
#include "sim/model/poncelet.hpp"
#include "workbench/figures/figure_style.hpp"
#include "workbench/figures/poncelet_guides.hpp"
#include "workbench/figures/preparation_timeline.hpp"

using namespace crater;

namespace {

// The paper's bed: a long pour, then press, drag and relax of 3 units each.
std::vector<render::Band> paper_phases() {
  return {{0.0, 40.0, "#dbe9f6", "pour"},
          {40.0, 43.0, "#fde2c8", "press"},
          {43.0, 45.8, "#ece3f3", "drag"},
          {45.8, 51.0, "#f3f3f3", "relax"}};
}

void expect_no_overlap(const std::vector<figures::LabelBox>& boxes) {
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      if (boxes[i].row < 0 || boxes[i].row != boxes[j].row) continue;
      EXPECT_TRUE(boxes[i].right <= boxes[j].left || boxes[j].right <= boxes[i].left)
          << "labels " << i << " and " << j << " overlap on line " << boxes[i].row;
    }
}

}  // namespace

TEST(FigureLayout, TimelineLabelsOfNarrowPhasesGoOnDifferentLines) {
  const std::vector<render::Band> bands = paper_phases();
  const std::vector<figures::LabelBox> boxes = figures::place_band_labels(bands, 0.0, 51.0, 530.0);
  ASSERT_EQ(boxes.size(), bands.size());
  expect_no_overlap(boxes);
  EXPECT_EQ(boxes[0].row, 0);  // the wide pour keeps the top line
  EXPECT_NE(boxes[1].row, boxes[2].row) << "press and drag, 3 time units apart, would read \"pressdrag\"";
}

TEST(FigureLayout, TimelineLabelsOfTwentyTapsNeverOverlap) {
  std::vector<render::Band> bands{{0.0, 20.0, "#dbe9f6", "pour"}};
  for (int k = 1; k <= 20; ++k)
    bands.push_back({20.0 + 0.5 * (k - 1), 20.0 + 0.5 * k, "#e3f1dc", std::to_string(k)});
  bands.push_back({30.0, 31.0, "#ece3f3", "drag"});
  bands.push_back({31.0, 40.0, "#f3f3f3", "relax"});
  const std::vector<figures::LabelBox> boxes = figures::place_band_labels(bands, 0.0, 40.0, 530.0);
  expect_no_overlap(boxes);
  for (const figures::LabelBox& b : boxes) EXPECT_LT(b.row, 6) << "a handful of lines at most";
}

TEST(FigureLayout, OutsideLegendFitsBesideThePlotWhole) {
  render::LineChart c;
  c.font_size = 13;
  c.width = 1800;
  c.legend_position = "outside right top";
  for (const char* label : {"dt fraction 0.1: -0.58 ± 3.04 %",
                            "freeze at rest, freeze speed 0.003, thaw speed 0.006: +0.29 ± 2.94 %",
                            "kn 2e+04, kt 5714, gamma n 15.8: +2.84 ± 3.20 %"}) {
    render::Series s;
    s.label = label;
    c.series.push_back(s);
  }
  figures::make_room_beside(c, 900.0);
  ASSERT_TRUE(c.plot_right.has_value());
  const double key = figures::legend_width_px(c);
  // The longest entry's 69 characters at 13 px: gnuplot drew a key of 898 px
  // for 75 (its sample and box included).
  EXPECT_GT(key, 820.0);
  EXPECT_LE(*c.plot_right * c.width + key, c.width) << "the key would run into the plot";
  EXPECT_GE(*c.plot_right * c.width - 120.0, 900.0) << "the plot keeps its width";
}

TEST(FigureLayout, PonceletGuideSlopesAreThoseOfTheShapeDrawn) {
  for (const sim::ResistanceShape shape : {sim::ResistanceShape::ThreeD, sim::ResistanceShape::TwoD}) {
    // The model's own shallow slope: d(H) of the B = 0 closed form between
    // two small releases (both stop above the match point).
    sim::PonceletParams p;
    p.A = 100.0;
    p.B = 0.0;
    p.shape = shape;
    const double d1 = sim::static_depth(p, 0.5), d2 = sim::static_depth(p, 1.0);
    ASSERT_LT(d2, p.match_point);
    const double h1 = d1 + 0.125, h2 = d2 + 0.5;
    const double slope = std::log(d2 / d1) / std::log(h2 / h1);
    const std::vector<render::FitLine> guides = figures::poncelet_guides(shape);
    ASSERT_EQ(guides.size(), 2u);
    EXPECT_DOUBLE_EQ(guides[0].exponent, 1.0);
    EXPECT_NEAR(guides[1].exponent, slope, 0.01) << "the shallow guide of this shape";
    const std::string expected = shape == sim::ResistanceShape::TwoD ? "H^{2/5}" : "H^{1/3}";
    EXPECT_NE(guides[1].label.find(expected), std::string::npos) << guides[1].label;
  }
}
