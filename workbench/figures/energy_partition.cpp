#include "workbench/figures/energy_partition.hpp"

#include <fmt/format.h>

#include <array>
#include <initializer_list>
#include <vector>

#include "render/render_error.hpp"
#include "workbench/figures/chart_table.hpp"
#include "workbench/files/csv_table.hpp"

namespace crater::figures {

namespace {

// The paper's Fig. 2 channels, in the order energy.csv writes them.
struct Channel {
  const char* name;
  double (*get)(const sim::EnergySample&);
};
constexpr std::array<Channel, 13> kChannels{{
    {"U_b", [](const sim::EnergySample& e) { return e.ball_potential; }},
    {"K_b", [](const sim::EnergySample& e) { return e.ball_kinetic; }},
    {"K_g_trans", [](const sim::EnergySample& e) { return e.grain_kinetic_trans; }},
    {"K_g_rot", [](const sim::EnergySample& e) { return e.grain_kinetic_rot; }},
    {"D_gg_n", [](const sim::EnergySample& e) { return e.gg_normal; }},
    {"D_gg_t", [](const sim::EnergySample& e) { return e.gg_tangential; }},
    {"dU_g", [](const sim::EnergySample& e) { return e.grain_potential; }},
    {"D_bg_n", [](const sim::EnergySample& e) { return e.bg_normal; }},
    {"D_bg_t", [](const sim::EnergySample& e) { return e.bg_tangential; }},
    {"D_floor", [](const sim::EnergySample& e) { return e.floor_dissipation; }},
    {"dE_elastic", [](const sim::EnergySample& e) { return e.elastic_change; }},
    {"K_frozen", [](const sim::EnergySample& e) { return e.frozen_kinetic; }},
    {"residual", [](const sim::EnergySample& e) { return e.residual; }},
}};

}  // namespace

std::string energy_csv(const sim::ImpactResult& r) {
  std::string s = "t";
  for (const Channel& c : kChannels) s += fmt::format(",{}", c.name);
  for (const Channel& c : kChannels) s += fmt::format(",{}_over_E0", c.name);
  s += "\n";
  for (const auto& e : r.energy) {
    s += fmt::format("{}", e.t);
    for (const Channel& c : kChannels) s += fmt::format(",{}", c.get(e));
    for (const Channel& c : kChannels) s += fmt::format(",{}", c.get(e) / r.E0);
    s += "\n";
  }
  return s;
}

files::JsonObject energy_shares_json(const sim::EnergySample& e, double E0) {
  files::JsonObject o;
  double sum = 0.0;
  for (const Channel& c : kChannels) {
    if (std::string(c.name) == "residual") continue;
    o.add(c.name, c.get(e) / E0);
    sum += c.get(e) / E0;
  }
  o.add("sum", sum);
  return o;
}

std::vector<std::string> energy_channels() {
  std::vector<std::string> names;
  for (const Channel& c : kChannels) names.emplace_back(c.name);
  return names;
}

std::vector<double> energy_column(const sim::ImpactResult& r, std::string_view name) {
  std::vector<double> out;
  if (name == "t") {
    for (const auto& e : r.energy) out.push_back(e.t);
    return out;
  }
  for (const Channel& c : kChannels) {
    const std::string raw = c.name, share = raw + "_over_E0";
    if (name != raw && name != share) continue;
    const bool over = name == share;
    for (const auto& e : r.energy) out.push_back(over ? c.get(e) / r.E0 : c.get(e));
    return out;
  }
  return out;
}

render::LineChart energy_partition_lines(const EnergyColumns& column, const std::string& title) {
  // Sums of columns, so K_g = trans + rot and D_bg = normal + tangential.
  const auto col = [&](std::initializer_list<const char*> names) {
    std::vector<double> out;
    for (const char* n : names) {
      const std::vector<double> c = column(n);
      if (out.empty()) out.assign(c.size(), 0.0);
      for (std::size_t i = 0; i < out.size() && i < c.size(); ++i) out[i] += c[i];
    }
    return out;
  };
  render::LineChart chart;
  chart.title = title;
  chart.xlabel = "time t  [(d_g/g)^{1/2}]";
  chart.ylabel = "energy / E_0";
  chart.ymin = -0.05;
  chart.ymax = 1.0;
  chart.legend_position = "right center";  // top right would hide D_gg^t, which climbs to ~0.7
  const std::vector<double> t = col({"t"});
  const auto add = [&](const char* label, std::vector<double> y) {
    render::Series s;
    s.label = label;
    s.x = t;
    s.y = std::move(y);
    chart.series.push_back(std::move(s));
  };
  add("ΔU_b  ball potential", col({"U_b_over_E0"}));
  add("K_b  ball kinetic", col({"K_b_over_E0"}));
  add("K_g  grain kinetic", col({"K_g_trans_over_E0", "K_g_rot_over_E0"}));
  add("D_{gg}^n  grain–grain normal damping", col({"D_gg_n_over_E0"}));
  add("D_{gg}^{tμ}  grain–grain friction", col({"D_gg_t_over_E0"}));
  add("ΔU_g  grain potential", col({"dU_g_over_E0"}));
  add("D_{bg}  ball–grain dissipation", col({"D_bg_n_over_E0", "D_bg_t_over_E0"}));
  return chart;
}

render::ChartFiles energy_partition_chart(const std::string& energy_csv, const std::string& stem,
                                          const std::string& title) {
  const files::CsvTable table = read_chart_table(energy_csv);
  return render::render_chart(
      energy_partition_lines([&](const char* name) { return chart_column(table, name); }, title), stem);
}

}  // namespace crater::figures
