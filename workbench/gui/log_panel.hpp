#pragma once
// The Log tab: every message of the session (message_log.hpp), newest at
// the bottom and followed while it grows, with a filter.
#include "workbench/gui/workbench_model.hpp"

namespace crater::gui {

void draw_log(const Workbench& wb);

}  // namespace crater::gui
