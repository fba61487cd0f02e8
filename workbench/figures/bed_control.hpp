#pragma once
// The ball-free control's table and chart: what the strike's bed does alone
// under the strike's law. This file is the one place that knows control.csv's
// columns: it writes them from a control's samples and reads them back by name.
#include <string>

#include "render/chart.hpp"
#include "sim/protocols/bed_control.hpp"

namespace crater::figures {

// control.csv: t, dU_g, K_g, dissipated, dE_elastic, residual, max_speed
// (energies in m_g g d_g; the ledger's columns "nan" when it was off).
std::string control_csv(const sim::ControlResult& c);

// Two panels from a control.csv: ΔU_g, the dissipated energy and K_g over
// time with ±creep_limit drawn, and the fastest grain (log scale) with the
// rest speed. Throws render::RenderError naming the file and column.
render::ChartFiles bed_control_chart(const std::string& control_csv, const std::string& stem,
                                     const std::string& title, double creep_limit, double rest_speed);

}  // namespace crater::figures
