#pragma once
// The impact's energy ledger as the paper's Fig. 2 draws it, live: every
// channel over E0, on the impact's time since release. The chart itself (its
// channels, labels, colours and axes) is figures::energy_partition_lines, the
// code behind media/fig2_energy_partition.png, fed with the samples so far.
//
// E0 = m_b g H needs the ball's final depth. While the ball still moves the
// shares are taken against the energy released so far, E0(t) = ½ m_b v0² +
// m_b g s(t), with the ball's potential still to release counted from its
// present height: the chart the run would give if it ended now. Once the
// run is over they are the run's own E0 and samples (sim::ImpactResult), so
// the last shares are energy.csv's *_over_E0 columns.
#include <string>
#include <vector>

#include "render/chart.hpp"
#include "sim/protocols/impact.hpp"
#include "workbench/gui/live_run.hpp"

namespace crater::gui {

struct LiveLedger {
  sim::ImpactResult run;  // energy samples (ball_potential filled in) and E0
  bool final = false;     // the run is over: E0 is the run's
  std::vector<double> hand_work;  // a hand's work at each sample [m_g g d_g] (zeros without one)
};

// The ledger so far; empty (no samples) before the release.
LiveLedger live_ledger(const LiveStatus& status);

// Fig. 2 from it (figures::energy_partition_lines).
render::LineChart live_fig2(const LiveLedger& ledger);

// The last sample's channels over E0, by energy.csv's column names
// ("K_b_over_E0", ...): what the Energy tab prints beside the chart.
std::vector<std::pair<std::string, double>> last_shares(const LiveLedger& ledger);

}  // namespace crater::gui
