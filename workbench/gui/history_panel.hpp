#pragma once
// The Run panel's hands: the scene tool (look, pull a grain, aim the ball)
// and the history of the impact (a slider through its states, with their
// memory stated; Branch from the state on screen; Live to return).
#include <string>

#include "workbench/gui/workbench_model.hpp"

namespace crater::gui {

void draw_tools(Workbench& wb);
void draw_history(Workbench& wb);
// "state 12 (of 0 to 39): t = 1.25 after release; Branch continues from here, Live returns"
std::string scrub_note(const Workbench& wb);

}  // namespace crater::gui
