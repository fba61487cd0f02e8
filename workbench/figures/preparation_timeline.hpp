#pragma once
// The timeline of a bed preparation: what the bed did, phase by
// phase, sampled every output.timeline_every of preparation time, and the
// multi-panel chart of it with the phases shaded. This file is the one place
// that knows preparation.csv's columns: it measures a row from the world,
// writes the rows and reads them back by name to draw the chart.
#include <string>
#include <vector>

#include "render/chart.hpp"
#include "sim/core/world.hpp"

namespace crater::figures {

struct TimelineRow {
  double t = 0.0;
  std::string phase;
  double packing = 0.0;       // bulk packing fraction (sim::measure_bed's slab)
  double coordination = 0.0;  // mean contacts per free grain
  double kinetic = 0.0;       // per grain [m_g g d_g]
  double max_overlap = 0.0;   // [d_g]
  double wall_height = 0.0;   // mean centre height of the rough wall's grains; NaN without a wall [d_g]
  double wall_force = 0.0;    // vertical contact force of the bed on the wall; NaN without a wall [m_g g]
  double crystalline = 0.0;   // fraction of free grains in hexagonal patches (sim::GrainStructure)
};

// The rough wall of a preparation: the mean centre height of its grains and
// the vertical contact force of the bed on them (an immobile grain feels no
// gravity); both NaN when there is no wall.
struct WallReading {
  double height = 0.0, force = 0.0;
};
WallReading rough_wall_reading(const sim::Particles& p);

// Measures the world between steps (its neighbour lists valid).
TimelineRow timeline_row(const std::string& phase, const sim::World& world);

std::string timeline_csv(const std::vector<TimelineRow>& rows);

// Where a band's label sits: its box in pixels across the plot and its line
// counted from the top (render::Band::label_row).
struct LabelBox {
  double left = 0.0, right = 0.0;
  int row = 0;
};
// Each band's label on the first line, from the top, where its box (its
// text's width at render::kBandLabelFont, centred on the band) overlaps no
// label placed before it; the plot spans [x_lo, x_hi] over plot_px pixels.
// One box per band, in order (a band without a label gets an empty box).
std::vector<LabelBox> place_band_labels(const std::vector<render::Band>& bands, double x_lo, double x_hi,
                                        double plot_px);

// preparation.png (and .svg, .gp, .dat) from a preparation.csv: six panels
// over time — packing, coordination, kinetic energy per grain (log), largest
// overlap, wall height (left axis) and force (right axis), crystalline
// fraction — each with the phases shaded and named (labels placed by
// place_band_labels), the plot areas of each column aligned. Throws render::RenderError naming the file and
// column if the CSV lacks one, or as render::render_figure.
render::ChartFiles preparation_chart(const std::string& csv, const std::string& stem, const std::string& title);

}  // namespace crater::figures
