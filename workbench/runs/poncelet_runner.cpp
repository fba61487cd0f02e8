#include "workbench/runs/poncelet_runner.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstdio>

#include "render/chart.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/model/poncelet.hpp"
#include "workbench/files/run_folder.hpp"
#include "workbench/runs/bed_runner.hpp"
#include "workbench/files/output_schema.hpp"
#include "workbench/figures/poncelet_guides.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

namespace {
// v0 = 0 and `points` speeds log-spaced from v0_max/1000 to v0_max.
std::vector<double> release_speeds(const recipe::PonceletRecipe& m) {
  std::vector<double> v{0.0};
  for (int k = 0; k < m.points; ++k)
    v.push_back(m.v0_max * std::pow(10.0, -3.0 + 3.0 * k / (m.points - 1)));
  return v;
}
// One curve of the figure (a shape and a density ratio) as summary.json
// gives it: the stop of its drop at rest and of its fastest release.
struct Curve {
  std::string shape;
  double ratio = 0.0;
  int stopped = 0, not_stopped = 0;
  sim::PonceletStop at_rest, fastest;  // v0 = 0 and v0 = v0_max
  bool has_rest = false;
  void add(double v0, const sim::PonceletStop& stop) {
    ++stopped;
    if (v0 == 0.0) at_rest = stop, has_rest = true;
    fastest = stop;  // the speeds rise, so the last stop is the fastest's
  }
};

// The curves as parallel arrays, one entry a curve in the CSV's order.
struct Curves {
  std::vector<std::string> shape;
  std::vector<long long> stopped, not_stopped;
  std::vector<double> ratio, depth_v0_zero, time_v0_zero, depth_v0_max, time_v0_max;
  void add(const Curve& c) {
    shape.push_back(c.shape);
    ratio.push_back(c.ratio);
    stopped.push_back(c.stopped);
    not_stopped.push_back(c.not_stopped);
    depth_v0_zero.push_back(c.has_rest ? c.at_rest.depth : NAN);
    time_v0_zero.push_back(c.has_rest ? c.at_rest.time : NAN);
    depth_v0_max.push_back(c.stopped > 0 ? c.fastest.depth : NAN);
    time_v0_max.push_back(c.stopped > 0 ? c.fastest.time : NAN);
  }
  files::JsonObject json() const {
    files::JsonObject o;
    o.add("shape", shape)
        .add("rho_g_over_rho_b", ratio)
        .add("stopped", stopped)
        .add("not_stopped", not_stopped)
        .add("depth_v0_zero", depth_v0_zero)
        .add("stopping_time_v0_zero", time_v0_zero)
        .add("depth_v0_max", depth_v0_max)
        .add("stopping_time_v0_max", time_v0_max);
    return o;
  }
};
}  // namespace

PonceletFigure poncelet_figure(const recipe::PonceletRecipe& m) {
  std::vector<std::pair<std::string, sim::ResistanceShape>> shapes;
  if (m.shape != "2d") shapes.push_back({"3d", sim::ResistanceShape::ThreeD});
  if (m.shape != "3d") shapes.push_back({"2d", sim::ResistanceShape::TwoD});
  PonceletFigure fig;
  // v0 in sqrt(g D_b); H and d in D_b; t_stop in sqrt(D_b/g)
  std::string& csv = fig.csv;
  csv = "shape,rho_g_over_rho_b,v0,H,d,t_stop\n";
  Curves curves;
  for (const auto& [name, shape] : shapes) {
    render::LineChart chart;
    chart.title = fmt::format("Generalized Poncelet model, {} shape: A = {:g}, B = {:g}", name == "3d" ? "3D" : "2D",
                              m.A, m.B);
    chart.xlabel = "H / D_b";
    chart.ylabel = "d / D_b";
    chart.log_x = chart.log_y = true;
    chart.legend_position = "below";  // under the axes: inside, it would cover a curve or a guide
    for (double ratio : recipe::parse_number_list(m.rho_g_over_rho_b)) {
      sim::PonceletParams p;
      p.A = m.A;
      p.B = m.B;
      p.shape = shape;
      p.density_ratio = 1.0 / ratio;
      render::Series s;
      s.label = fmt::format("ρ_g/ρ_b = {:g}", ratio);
      s.style = "linespoints";
      Curve curve;
      curve.shape = name;
      curve.ratio = ratio;
      for (double v0 : release_speeds(m)) {
        const sim::PonceletStop stop = sim::integrate_poncelet(p, v0);
        if (!stop.stopped) {
          ++curve.not_stopped;
          continue;
        }
        const double H = stop.depth + 0.5 * v0 * v0;
        csv += fmt::format("{},{},{},{},{},{}\n", name, ratio, v0, H, stop.depth, stop.time);
        s.x.push_back(H);
        s.y.push_back(stop.depth);
        curve.add(v0, stop);
      }
      curves.add(curve);
      chart.series.push_back(std::move(s));
    }
    // Guides: d ∝ H and the shallow slope of this chart's shape.
    chart.fits = figures::poncelet_guides(shape);
    fig.charts.push_back({name, std::move(chart)});
  }
  fig.curves = curves.json();
  return fig;
}

void run_poncelet_recipe(const recipe::Recipe& r, const fs::path& run_dir) {
  open_run_folder(run_dir, r);
  const recipe::PonceletRecipe& m = r.model;
  PonceletFigure fig = poncelet_figure(m);
  for (const auto& [name, chart] : fig.charts) {
    const render::ChartFiles files = render::render_chart(chart, (run_dir / ("poncelet_" + name)).string());
    std::fprintf(stderr, "chart: %s\n", fs::path(files.png).filename().c_str());
  }
  const std::string& csv = fig.csv;
  files::write_csv_file(run_dir / "poncelet_curves.csv", csv);
  // Written last, as every kind's: its presence marks a finished run.
  files::JsonObject summary = files::versioned_json();
  summary.add("recipe", r.name).add("kind", to_string(r.kind)).add("status", "completed");
  summary.add("model", "generalized Poncelet, Eq. (10)")
      .add("shape", m.shape)
      .add("A", m.A)
      .add("B", m.B)
      .add("rho_g_over_rho_b", recipe::parse_number_list(m.rho_g_over_rho_b))
      .add("v0_max", m.v0_max)
      .add("points", m.points)
      .add("curves", fig.curves);
  sim::write_file_atomic(files::run_folder::summary(run_dir), summary.str() + "\n");
}

}  // namespace crater::runs
