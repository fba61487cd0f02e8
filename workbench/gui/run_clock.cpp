#include "workbench/gui/run_clock.hpp"

#include <fmt/format.h>

#include <cmath>

namespace crater::gui {

RunClock run_clock(const LiveStatus& s) {
  RunClock c;
  c.t = s.sim_time;
  c.stage = s.stage;
  c.released = std::isfinite(s.release_time);
  if (c.released) c.since_release = s.sim_time - s.release_time;
  return c;
}

std::string clock_text(const RunClock& c) {
  if (c.released) return fmt::format("t = {:.4f} ({}, {:.4f} since release)", c.t, c.stage, c.since_release);
  return fmt::format("t = {:.4f} ({})", c.t, c.stage);
}

}  // namespace crater::gui
