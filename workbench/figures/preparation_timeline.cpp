#include "workbench/figures/preparation_timeline.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/render_error.hpp"
#include "sim/protocols/bed_preparation.hpp"
#include "sim/protocols/bed_structure.hpp"
#include "workbench/figures/chart_table.hpp"
#include "workbench/files/csv_table.hpp"

namespace crater::figures {

namespace {
constexpr const char* kColumns =
    "t,phase,packing_bulk,coordination,kinetic_per_grain,max_overlap,wall_height,wall_force,crystalline_fraction";

// Shades of the phase groups: pour, compaction (press, shear, taps
// alternating so each tap shows), wall removal and relaxation.
std::string phase_colour(const std::string& phase, int tap) {
  if (phase == "pour") return "#dbe9f6";
  if (phase == "press") return "#fde2c8";
  if (phase == "shear") return "#fbd0a6";
  if (phase.rfind("tap", 0) == 0) return tap % 2 == 0 ? "#e3f1dc" : "#cfe7c4";
  if (phase == "relax (drag)") return "#ece3f3";
  return "#f3f3f3";  // relax, and anything else
}
// The label a band carries: a tap as its number, so twenty taps fit.
std::string phase_label(const std::string& phase) {
  if (phase.rfind("tap ", 0) == 0) return phase.substr(4, phase.find('/') - 4);
  if (phase == "relax (drag)") return "drag";
  return phase;
}

// Characters as drawn (UTF-8 continuation bytes take no room).
std::size_t drawn_length(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

// The panels' plot areas as fractions of the canvas: one left and right
// edge per column, so the axes of a column line up.
constexpr int kFigureWidth = 1500;
constexpr double kColumnLeft[2] = {0.075, 0.605}, kColumnRight[2] = {0.42, 0.95};  // room for the wall panel's right axis
}  // namespace

std::vector<LabelBox> place_band_labels(const std::vector<render::Band>& bands, double x_lo, double x_hi,
                                        double plot_px) {
  // A DejaVu Sans character is at most about 0.7 of its size wide (pngcairo
  // draws a point as a pixel); a gap of 6 px keeps neighbours apart.
  constexpr double kCharPx = 0.7 * render::kBandLabelFont, kGapPx = 6.0;
  std::vector<LabelBox> placed(bands.size());
  for (std::size_t k = 0; k < bands.size(); ++k) {
    const render::Band& b = bands[k];
    const double centre = (0.5 * (b.x0 + b.x1) - x_lo) / (x_hi - x_lo) * plot_px;
    const double half = 0.5 * kCharPx * static_cast<double>(drawn_length(b.label));
    LabelBox box{centre - half, centre + half, 0};
    if (b.label.empty()) {
      placed[k] = {centre, centre, -1};
      continue;
    }
    const auto clashes = [&](int row) {
      for (std::size_t j = 0; j < k; ++j)
        if (placed[j].row == row && box.left < placed[j].right + kGapPx && placed[j].left < box.right + kGapPx)
          return true;
      return false;
    };
    while (clashes(box.row)) ++box.row;
    placed[k] = box;
  }
  return placed;
}

WallReading rough_wall_reading(const sim::Particles& p) {
  double height = 0.0, force = 0.0;
  int wall = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != sim::Kind::Wall) continue;
    height += p.y[i];
    force += p.fy[i];  // contact forces only: an immobile grain feels no gravity
    ++wall;
  }
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  return wall > 0 ? WallReading{height / wall, force} : WallReading{kNone, kNone};
}

TimelineRow timeline_row(const std::string& phase, const sim::World& world) {
  const sim::BedDiagnostics d = sim::measure_bed(world);
  const sim::Particles& p = world.particles();
  TimelineRow r;
  r.t = world.time();
  r.phase = phase;
  r.packing = d.packing_bulk;
  r.coordination = d.coordination;
  r.kinetic = d.kinetic_per_grain;
  r.max_overlap = d.max_overlap;
  const WallReading wall = rough_wall_reading(p);
  r.wall_height = wall.height;
  r.wall_force = wall.force;
  const sim::GrainStructure g = sim::grain_structure(p, world.config().box);
  int grains = 0, crystalline = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sim::Kind::Grain) ++grains, crystalline += g.crystalline[i];
  r.crystalline = grains > 0 ? static_cast<double>(crystalline) / grains : 0.0;
  return r;
}

std::string timeline_csv(const std::vector<TimelineRow>& rows) {
  std::string s = std::string(kColumns) + "\n";
  for (const TimelineRow& r : rows)
    s += fmt::format("{},{},{},{},{},{},{},{},{}\n", r.t, r.phase, r.packing, r.coordination, r.kinetic,
                     r.max_overlap, r.wall_height, r.wall_force, r.crystalline);
  return s;
}

render::ChartFiles preparation_chart(const std::string& csv, const std::string& stem, const std::string& title) {
  const files::CsvTable table = read_chart_table(csv);
  const std::vector<double> t = chart_column(table, "t");
  const auto col = [&](const char* name) { return chart_column(table, name); };
  // One band per phase, from the end of the one before (its last row is its
  // end, a row of its own) to its own end; the instants (insertion, wall
  // removal) have no width and are left out.
  std::vector<render::Band> bands;
  int tap = 0;
  double phase_start = t.front();
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const std::string& phase = table.text(i, "phase");
    const bool last_row = i + 1 == table.rows.size() || table.text(i + 1, "phase") != phase;
    if (!last_row) continue;
    if (phase.rfind("tap", 0) == 0) ++tap;
    if (t[i] > phase_start) bands.push_back({phase_start, t[i], phase_colour(phase, tap), phase_label(phase)});
    phase_start = t[i];
  }
  // The time axis ends with the preparation, so the bands' pixels are known.
  const double t_end = t.back() > t.front() ? t.back() : t.front() + 1.0;
  const double plot_px = (kColumnRight[0] - kColumnLeft[0]) * kFigureWidth;
  const std::vector<LabelBox> boxes = place_band_labels(bands, t.front(), t_end, plot_px);
  for (std::size_t k = 0; k < bands.size(); ++k) bands[k].label_row = std::max(boxes[k].row, 0);
  std::size_t drawn = 0;
  const auto panel = [&](const char* ylabel, std::vector<std::pair<const char*, std::vector<double>>> series,
                         bool log_y) {
    render::LineChart c;
    c.xlabel = "preparation time  [(d_g/g)^{1/2}]";
    c.ylabel = ylabel;
    c.bands = bands;
    c.log_y = log_y;
    c.xmin = t.front();
    c.xmax = t_end;
    c.plot_left = kColumnLeft[drawn % 2];
    c.plot_right = kColumnRight[drawn % 2];
    ++drawn;
    c.font_size = 12;
    c.legend_position = "bottom right";
    // gnuplot refuses a series with no finite point (the wall's, without compaction).
    std::erase_if(series, [](const auto& s) {
      return std::none_of(s.second.begin(), s.second.end(), [](double v) { return std::isfinite(v); });
    });
    const bool none = series.empty();
    if (none) series.push_back({"none in this preparation", std::vector<double>(t.size(), 0.0)});
    for (std::size_t k = 0; k < series.size(); ++k) {
      render::Series s;
      s.label = series.size() > 1 || none ? series[k].first : "";
      s.x = t;
      s.y = std::move(series[k].second);
      s.line_width = 1.5;
      s.colour = render::palette_colour(k);
      c.series.push_back(std::move(s));
    }
    return c;
  };
  std::vector<render::LineChart> charts;
  charts.push_back(panel("bulk packing fraction", {{"", col("packing_bulk")}}, false));
  charts.push_back(panel("mean coordination", {{"", col("coordination")}}, false));
  std::vector<double> kinetic = col("kinetic_per_grain");
  for (double& k : kinetic) k = k > 0.0 ? k : std::numeric_limits<double>::quiet_NaN();  // log axis
  charts.push_back(panel("kinetic energy per grain  [m_g g d_g]", {{"", kinetic}}, true));
  charts.push_back(panel("largest overlap  [d_g]", {{"", col("max_overlap")}}, false));
  // The wall's force (thousands of m_g g) on its own axis, so neither it nor
  // the height (a few d_g of travel) is flattened by the other's scale.
  render::LineChart wall = panel("rough wall's height  [d_g]",
                                 {{"height (left axis)", col("wall_height")}, {"force (right axis)", col("wall_force")}},
                                 false);
  if (wall.series.size() == 2) {
    wall.series[1].right_axis = true;
    wall.y2label = "force of the bed on the wall  [m_g g]";
    wall.legend_position = "left center";
  }
  charts.push_back(std::move(wall));
  charts.push_back(panel("crystalline fraction", {{"", col("crystalline_fraction")}}, false));
  render::Figure fig;
  fig.title = title;
  std::replace(fig.title.begin(), fig.title.end(), '_', ' ');  // enhanced text would make a subscript of it
  fig.width = kFigureWidth;
  fig.height = 1200;
  fig.font_size = 14;
  for (std::size_t k = 0; k < charts.size(); ++k) {
    render::ChartPanel p;
    p.chart = std::move(charts[k]);
    p.left = static_cast<double>(k % 2) * 0.5;
    p.bottom = 0.62 - static_cast<double>(k / 2) * 0.31;
    p.width = 0.5;
    p.height = 0.31;
    fig.panels.push_back(std::move(p));
  }
  return render::render_figure(fig, stem);
}

}  // namespace crater::figures
