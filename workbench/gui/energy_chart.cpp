#include "workbench/gui/energy_chart.hpp"

#include "workbench/figures/energy_partition.hpp"

namespace crater::gui {

LiveLedger live_ledger(const LiveStatus& st) {
  LiveLedger out;
  if (st.impact && !st.impact->interrupted) {
    out.run = *st.impact;
    out.final = true;
    return out;
  }
  if (st.impact_samples.empty()) return out;
  const double m = st.ball_mass, g = st.gravity;
  const double s_now = st.impact_samples.back().depth;
  out.run.E0 = sim::released_energy(m, g, s_now, st.v0);
  out.run.energy.reserve(st.impact_samples.size());
  for (const ImpactSample& s : st.impact_samples) {
    sim::EnergySample e = s.energy;
    e.ball_potential = m * g * (s_now - s.depth);  // U_b(t) - U_b(now), as the run fills it in at its end
    out.run.energy.push_back(e);
  }
  return out;
}

render::LineChart live_fig2(const LiveLedger& ledger) {
  return figures::energy_partition_lines(
      [&](const char* name) { return figures::energy_column(ledger.run, name); }, "");
}

std::vector<std::pair<std::string, double>> last_shares(const LiveLedger& ledger) {
  std::vector<std::pair<std::string, double>> out;
  if (ledger.run.energy.empty()) return out;
  for (const std::string& c : figures::energy_channels()) {
    const std::string name = c + "_over_E0";
    out.emplace_back(name, figures::energy_column(ledger.run, name).back());
  }
  return out;
}

}  // namespace crater::gui
