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
}  // namespace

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
  const auto panel = [&](const char* ylabel, std::vector<std::pair<const char*, std::vector<double>>> series,
                         bool log_y) {
    render::LineChart c;
    c.xlabel = "preparation time  [(d_g/g)^{1/2}]";
    c.ylabel = ylabel;
    c.bands = bands;
    c.log_y = log_y;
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
  std::vector<double> force = col("wall_force");
  for (double& f : force) f /= 100.0;  // on the wall's scale: hundreds of m_g g
  charts.push_back(panel("rough wall", {{"height [d_g]", col("wall_height")}, {"force / 100 [m_g g]", force}}, false));
  charts.push_back(panel("crystalline fraction", {{"", col("crystalline_fraction")}}, false));
  render::Figure fig;
  fig.title = title;
  std::replace(fig.title.begin(), fig.title.end(), '_', ' ');  // enhanced text would make a subscript of it
  fig.width = 1500;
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
