#include "workbench/runs/poncelet_runner.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstdio>

#include "render/chart.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/model/poncelet.hpp"
#include "workbench/runs/bed_runner.hpp"
#include "workbench/files/output_schema.hpp"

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
}  // namespace

void run_poncelet_recipe(const recipe::Recipe& r, const fs::path& run_dir) {
  open_run_folder(run_dir, r);
  const recipe::PonceletRecipe& m = r.model;
  std::vector<std::pair<std::string, sim::ResistanceShape>> shapes;
  if (m.shape != "2d") shapes.push_back({"3d", sim::ResistanceShape::ThreeD});
  if (m.shape != "3d") shapes.push_back({"2d", sim::ResistanceShape::TwoD});
  std::string csv = "shape,rho_g_over_rho_b,v0,H,d\n";  // v0 in sqrt(g D_b); H and d in D_b
  for (const auto& [name, shape] : shapes) {
    render::LineChart chart;
    chart.title = fmt::format("Generalized Poncelet model, {} shape: A = {:g}, B = {:g}", name == "3d" ? "3D" : "2D",
                              m.A, m.B);
    chart.xlabel = "H / D_b";
    chart.ylabel = "d / D_b";
    chart.log_x = chart.log_y = true;
    chart.legend_position = "top left";
    for (double ratio : recipe::parse_number_list(m.rho_g_over_rho_b)) {
      sim::PonceletParams p;
      p.A = m.A;
      p.B = m.B;
      p.shape = shape;
      p.density_ratio = 1.0 / ratio;
      render::Series s;
      s.label = fmt::format("ρ_g/ρ_b = {:g}", ratio);
      s.style = "linespoints";
      for (double v0 : release_speeds(m)) {
        const sim::PonceletStop stop = sim::integrate_poncelet(p, v0);
        if (!stop.stopped) continue;
        const double H = stop.depth + 0.5 * v0 * v0;
        csv += fmt::format("{},{},{},{},{}\n", name, ratio, v0, H, stop.depth);
        s.x.push_back(H);
        s.y.push_back(stop.depth);
      }
      chart.series.push_back(std::move(s));
    }
    // Guides: d ∝ H and d ∝ H^{1/3} (Eq. 8), through the middle of the data.
    chart.fits.push_back({"d ∝ H", 0.05, 1.0});
    chart.fits.push_back({"d ∝ H^{1/3}", 0.3, 1.0 / 3.0});
    const render::ChartFiles files = render::render_chart(chart, (run_dir / ("poncelet_" + name)).string());
    std::fprintf(stderr, "chart: %s\n", fs::path(files.png).filename().c_str());
  }
  files::write_csv_file(run_dir / "poncelet_curves.csv", csv);
}

}  // namespace crater::runs
