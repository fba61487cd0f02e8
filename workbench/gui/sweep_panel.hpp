#pragma once
// What the workbench shows of a sweep (live_sweep.hpp): the "Sweep" tab's
// table of points (index, swept values, status, depth when done), a short
// status for the Run window, and the figure filling in as the scene.
#include "workbench/gui/live_sweep.hpp"

namespace crater::gui {

void draw_sweep_status(const LiveSweep& sweep);  // the Run window: stage, points done, folder
void draw_sweep_table(const LiveSweep& sweep);   // the Sweep tab
void draw_sweep_scene(const LiveSweep& sweep);   // the scene: the figure of the finished points

}  // namespace crater::gui
