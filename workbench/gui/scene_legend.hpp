#pragma once
// The scene's colour bar, drawn over the picture: the colour mode's ramp
// from low to high with the values at its ends and the mode's label (units
// included), the same ramp and range the renderer coloured the frame with,
// so a colour in the scene can be read off. InitialX shows its bands across
// the box's width; Force says how its top is chosen and that the ball's
// contacts have a colour of their own.
#include "imgui.h"
#include "render/colouring.hpp"
#include "render/disk_renderer.hpp"

namespace crater::gui {

struct LegendPlace {
  ImVec2 corner;  // the picture's top-left corner on the screen
  float width;    // of the picture
};

// The world's box gives InitialX its range (x_min to x_min + width).
void draw_scene_legend(ImDrawList* dl, const LegendPlace& place, render::ColourMode mode,
                       const render::FrameInfo& frame, const sim::Box& box, double band_width);

}  // namespace crater::gui
