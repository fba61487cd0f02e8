#pragma once
// The paper's Fig. 2: how the impact energy E0 is shared among the
// dissipation channels over time — the ball's potential still to be released
// and its kinetic energy, the grains' kinetic and potential energy, normal
// damping and friction between grains, and the ball–grain dissipation — each
// divided by E0 (E0 = ½ m_b v0² + m_b g d). This file is the one place that
// knows energy.csv's columns: it writes them from an impact's energy samples
// and reads them back by name to draw the chart.
#include <string>

#include "render/chart.hpp"
#include "sim/protocols/impact.hpp"
#include "workbench/files/json_writer.hpp"

namespace crater::figures {

// energy.csv: t, every channel raw, then every channel over E0.
std::string energy_csv(const sim::ImpactResult& r);

// The channels of one sample over E0 (the residual left out) and their sum,
// for summary.json's final_shares.
files::JsonObject energy_shares_json(const sim::EnergySample& e, double E0);

// Fig. 2 from an energy.csv (the *_over_E0 columns) as stem.{png,svg,gp,dat}.
// Throws render::RenderError naming the file and column if the CSV lacks
// one, or as render::render_chart.
render::ChartFiles energy_partition_chart(const std::string& energy_csv, const std::string& stem,
                                          const std::string& title);

}  // namespace crater::figures
