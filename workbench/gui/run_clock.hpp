#pragma once
// One clock for the whole run, as every panel shows it: the world's time,
// which runs on from the bed's preparation (and settling) into the impact,
// the stage it is in, and, once the ball is released, the impact's own time
// since release (the axis of the energy plots and of energy.csv). The Run
// panel and the Energy tab print the same line from here, so they cannot
// disagree.
#include <string>

#include "workbench/gui/live_run.hpp"

namespace crater::gui {

struct RunClock {
  double t = 0.0;             // the run's clock [(d_g/g)^1/2]
  std::string stage;          // LiveStatus::stage
  bool released = false;      // the impact has started: since_release is a number
  double since_release = 0.0; // t - t_release
};

RunClock run_clock(const LiveStatus& status);
// "t = 12.3400 (impact, 2.3400 since release)", "t = 3.2100 (bed preparation)".
std::string clock_text(const RunClock& clock);

}  // namespace crater::gui
