#pragma once
// The paper's Fig. 2: how the impact energy E0 is shared among the
// dissipation channels over time — the ball's potential still to be released
// and its kinetic energy, the grains' kinetic and potential energy, normal
// damping and friction between grains, and the ball–grain dissipation — each
// divided by E0 (E0 = ½ m_b v0² + m_b g d). This file is the one place that
// knows energy.csv's columns: it writes them from an impact's energy samples
// and reads them back by name to draw the chart.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "render/chart.hpp"
#include "sim/protocols/impact.hpp"
#include "workbench/files/json_writer.hpp"

namespace crater::figures {

// energy.csv: t, every channel raw, then every channel over E0.
std::string energy_csv(const sim::ImpactResult& r);

// The channels of one sample over E0 (the residual left out) and their sum,
// for summary.json's final_shares.
files::JsonObject energy_shares_json(const sim::EnergySample& e, double E0);

// energy.csv's channel names, in its order ("U_b", "K_b", ..., "residual").
std::vector<std::string> energy_channels();

// One column of energy.csv for `r` without writing it: "t", a channel's raw
// name ("K_b") or its share ("K_b_over_E0"); empty for an unknown name. The
// workbench's live chart reads a run in progress through it.
std::vector<double> energy_column(const sim::ImpactResult& r, std::string_view name);

// The Fig. 2 chart (its channels, labels, colours by series order, axes)
// drawn from columns of energy.csv by name, so the committed figure and the
// workbench's live chart are one chart.
using EnergyColumns = std::function<std::vector<double>(const char* name)>;
render::LineChart energy_partition_lines(const EnergyColumns& column, const std::string& title);

// Fig. 2 from an energy.csv (the *_over_E0 columns) as stem.{png,svg,gp,dat}.
// Throws render::RenderError naming the file and column if the CSV lacks
// one, or as render::render_chart.
render::ChartFiles energy_partition_chart(const std::string& energy_csv, const std::string& stem,
                                          const std::string& title);

}  // namespace crater::figures
