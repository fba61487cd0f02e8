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

// preparation.png (and .svg, .gp, .dat) from a preparation.csv: six panels
// over time — packing, coordination, kinetic energy per grain (log), largest
// overlap, wall height and force, crystalline fraction — each with the
// phases shaded and named. Throws render::RenderError naming the file and
// column if the CSV lacks one, or as render::render_figure.
render::ChartFiles preparation_chart(const std::string& csv, const std::string& stem, const std::string& title);

}  // namespace crater::figures
