#include "workbench/figures/bed_control.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "workbench/figures/chart_table.hpp"

namespace crater::figures {

std::string control_csv(const sim::ControlResult& c) {
  std::string s = "t,dU_g,K_g,dissipated,dE_elastic,residual,max_speed\n";
  for (const sim::ControlSample& k : c.samples)
    s += fmt::format("{},{},{},{},{},{},{}\n", k.t, k.delta_potential, k.grain_kinetic, k.dissipated,
                     k.elastic_change, k.residual, k.max_speed);
  return s;
}

render::ChartFiles bed_control_chart(const std::string& control_csv, const std::string& stem,
                                     const std::string& title, double creep_limit, double rest_speed) {
  const files::CsvTable table = read_chart_table(control_csv);
  const auto col = [&](const char* name) { return chart_column(table, name); };
  const std::vector<double> t = col("t");
  const auto series = [&](std::string label, std::vector<double> y, std::string colour, int dash = 1) {
    render::Series s;
    s.label = std::move(label);
    s.x = t;
    s.y = std::move(y);
    s.colour = std::move(colour);
    s.dash = dash;
    return s;
  };
  const auto flat = [&](double v) { return std::vector<double>(t.size(), v); };
  render::LineChart energy;
  energy.title = "";  // the figure's title says what both panels show
  energy.xlabel = "time t  [(d_g/g)^{1/2}]";
  energy.ylabel = "energy  [m_g g d_g]";
  energy.legend_position = "top left";
  energy.series.push_back(series("ΔU_g  grain potential", col("dU_g"), "#0072b2"));
  const std::vector<double> dissipated = col("dissipated");
  if (std::none_of(dissipated.begin(), dissipated.end(), [](double v) { return std::isnan(v); }))
    energy.series.push_back(series("dissipated (every channel)", dissipated, "#d55e00"));
  energy.series.push_back(series("K_g  grain kinetic", col("K_g"), "#009e73"));
  energy.series.push_back(series(fmt::format("±creep limit {:.3g}", creep_limit), flat(creep_limit), "#555555", 2));
  energy.series.push_back(series("", flat(-creep_limit), "#555555", 2));
  render::LineChart speed;
  speed.title = "";
  speed.xlabel = energy.xlabel;
  speed.ylabel = "|v| + |ω| r  [(g d_g)^{1/2}]";
  speed.log_y = true;
  speed.legend_position = "top right";
  // Released at rest, the first sample has no speed: the axis starts at
  // 10⁻⁶, far below any rest speed worth setting, and a slower grain sits on it.
  constexpr double kSlowest = 1e-6;
  speed.ymin = kSlowest;
  std::vector<double> v = col("max_speed");
  for (double& x : v) x = std::max(x, kSlowest);
  speed.series.push_back(series("fastest free grain", std::move(v), "#0072b2"));
  speed.series.push_back(series(fmt::format("rest speed {:g}", rest_speed), flat(rest_speed), "#555555", 2));
  render::Figure figure = render::side_by_side(std::move(energy), std::move(speed), 1600, 700);
  figure.title = title;
  for (render::ChartPanel& panel : figure.panels) panel.height = 0.92;  // the title's line above them
  return render::render_figure(figure, stem);
}

}  // namespace crater::figures
