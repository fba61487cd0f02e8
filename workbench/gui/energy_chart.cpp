#include "workbench/gui/energy_chart.hpp"

#include <algorithm>
#include <cmath>

#include "workbench/figures/energy_partition.hpp"

namespace crater::gui {

LiveLedger live_ledger(const LiveStatus& st) {
  LiveLedger out;
  for (const ImpactSample& s : st.impact_samples) out.hand_work.push_back(s.hand_work);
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
  render::LineChart chart = figures::energy_partition_lines(
      [&](const char* name) { return figures::energy_column(ledger.run, name); }, "");
  // A hand's work is energy brought in besides E0: drawn as its own line
  // (only when there is one), so the channels it feeds are read against it.
  double most = 0.0;
  for (double w : ledger.hand_work) most = std::max(most, std::fabs(w));
  if (most > 0.0 && ledger.run.E0 > 0.0 && !chart.series.empty()) {
    render::Series hand;
    hand.label = "W_hand  work of the hand (pull)";
    hand.x = chart.series.front().x;
    hand.y.resize(hand.x.size(), 0.0);
    for (std::size_t i = 0; i < hand.y.size() && i < ledger.hand_work.size(); ++i)
      hand.y[i] = ledger.hand_work[i] / ledger.run.E0;
    chart.series.push_back(std::move(hand));
  }
  return chart;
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
