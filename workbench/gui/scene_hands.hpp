#pragma once
// What the mouse does on the scene, by the Run panel's tool:
//   look  drag pans the view, a click selects the grain under it;
//   pull  pressing on a grain holds it by a spring to the cursor
//         (sim::World::set_pull, its work booked by the ledger as an
//         external channel) until the button is let go; impacts only;
//   aim   before release: press above where the ball is to land, drag the
//         launch velocity (its direction and, 0.5 sqrt(g d_g) per d_g
//         dragged, its speed; drawn from the ball outlined where it will be
//         released), let go to launch: impact.x_fraction, impact.v0 and
//         impact.angle are checked, set as typed, then Play.
// The scene's picture maps the world through `view`; the overlays (the
// held grain's spring, the aimed arrow) are drawn over it.
#include <cstdint>
#include <utility>

#include "imgui.h"
#include "render/disk_renderer.hpp"
#include "workbench/gui/panels.hpp"

namespace crater::gui {

// Pixels of launch arrow per unit of speed is the inverse of this [sqrt(g d_g) per d_g].
inline constexpr double kAimSpeedPerLength = 0.5;

struct SceneView {
  ImVec2 origin;  // the picture's top-left corner on screen
  float height = 0;
  render::Viewport viewport;
};

// The world point under screen point `s` of the scene's picture.
std::pair<double, double> scene_to_world(const SceneView& view, ImVec2 s);

// The particle (id) under world point (x, y), or -1.
long pick(const sim::World& world, double x, double y);

// Call right after the scene's invisible button; `world` is what it shows.
void scene_hands(Workbench& wb, UiState& ui, const sim::World& world, const SceneView& view);

// The launch an aim from (x0, y0) to (x1, y1) gives: v0 >= 0 and the angle
// from straight down in degrees, positive toward +x.
struct Launch {
  double v0 = 0.0, angle = 0.0;
  bool downward = false;  // the arrow points below the horizontal
};
Launch launch_of(double x0, double y0, double x1, double y1);

}  // namespace crater::gui
