#include "workbench/gui/scene_hands.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <utility>

#include "sim/protocols/ball_placement.hpp"

namespace crater::gui {

namespace {
constexpr double kPi = 3.14159265358979323846;
const ImU32 kHandColour = IM_COL32(255, 0, 200, 255);

ImVec2 to_screen(const SceneView& v, double x, double y) {
  return {v.origin.x + static_cast<float>(v.viewport.column(x)), v.origin.y + static_cast<float>(v.viewport.row(y))};
}

void look(Workbench& wb, UiState& ui, const sim::World& world, const SceneView& view) {
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    wb.pan_x -= static_cast<double>(io.MouseDelta.x) / view.viewport.scale;
    wb.pan_y += static_cast<double>(io.MouseDelta.y) / view.viewport.scale;
  }
  if (ImGui::IsItemDeactivated() && io.MouseDragMaxDistanceSqr[0] < io.MouseDragThreshold * io.MouseDragThreshold) {
    const auto [x, y] = scene_to_world(view, io.MousePos);
    wb.selected_id = pick(world, x, y);
    if (wb.selected_id >= 0) {
      ui.panel = "Inspect";
      ui.select_panel = true;
    }
  }
}

void pull(Workbench& wb, UiState& ui, const sim::World& world, const SceneView& view) {
  const ImGuiIO& io = ImGui::GetIO();
  LiveRun* run = wb.run();
  if (!run) return;
  const auto [x, y] = scene_to_world(view, io.MousePos);
  if (ImGui::IsItemActivated()) {
    const long id = pick(world, x, y);
    const bool grain = id >= 0 && world.particles().kind[world.index_of(static_cast<std::uint32_t>(id))] == sim::Kind::Grain;
    if (!wb.released())
      wb.note("pull: Play first: a grain is held during an impact");
    else if (!grain)
      wb.note("pull: press on a free grain to hold it");
    else {
      ui.hand = {true, static_cast<std::uint32_t>(id), x, y};
      run->pull(sim::World::Pull{ui.hand.id, x, y});
      wb.note(fmt::format("pull: holding grain {} by a spring to the cursor", id));
    }
  }
  if (!ui.hand.active) return;
  if (ImGui::IsItemActive() && (x != ui.hand.x || y != ui.hand.y)) {
    ui.hand.x = x;
    ui.hand.y = y;
    run->pull(sim::World::Pull{ui.hand.id, x, y});
  }
  if (ImGui::IsItemDeactivated()) {
    run->pull(std::nullopt);
    ui.hand.active = false;
    wb.note(fmt::format("pull: let go of grain {}", ui.hand.id));
    return;
  }
  // The spring, from the grain to where the hand holds it.
  const sim::Particles& p = world.particles();
  const std::uint32_t i = world.index_of(ui.hand.id);
  if (i >= p.size()) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 g = to_screen(view, p.x[i], p.y[i]), h = to_screen(view, ui.hand.x, ui.hand.y);
  dl->AddLine(g, h, kHandColour, 2.5f);
  dl->AddCircle(g, static_cast<float>(p.radius[i] * view.viewport.scale) + 2.0f, kHandColour, 0, 2.5f);
  dl->AddCircleFilled(h, 4.0f, kHandColour);
}

void aim(Workbench& wb, UiState& ui, const sim::World& world, const SceneView& view) {
  const ImGuiIO& io = ImGui::GetIO();
  if (wb.released() || !wb.has_recipe() || wb.recipe().kind != recipe::RecipeKind::Impact) {
    if (ImGui::IsItemActivated()) wb.note("aim: the ball is aimed before its release (Reset first)");
    return;
  }
  const auto [x, y] = scene_to_world(view, io.MousePos);
  if (ImGui::IsItemActivated()) ui.aim = {true, x, y};
  if (!ui.aim.active) return;
  const Launch l = launch_of(ui.aim.x, ui.aim.y, x, y);
  if (ImGui::IsItemDeactivated()) {
    ui.aim.active = false;
    if (!l.downward) {
      wb.note("aim: drag the launch downward, toward the bed");
      return;
    }
    const sim::Box& box = world.config().box;
    const double fraction = (box.wrap_x(ui.aim.x) - box.x_min) / box.width;
    const std::array<std::pair<const char*, std::string>, 3> launch = {
        {{"impact.x_fraction", fmt::format("{:.4g}", fraction)},
         {"impact.v0", fmt::format("{:.4g}", l.v0)},
         {"impact.angle", fmt::format("{:.4g}", l.angle)}}};
    // All three are checked before any is applied: an aim too flat for the
    // angle's range leaves the ball as it was, not half re-aimed.
    for (const auto& [key, value] : launch) {
      EditEffect effect;
      if (const std::string refused = wb.preview(key, value, effect); !refused.empty()) {
        wb.note("aim: " + refused);
        return;
      }
    }
    for (const auto& [key, value] : launch)
      if (!wb.set(key, value).empty()) return;  // the status line says why
    ui.edit_text.clear();
    wb.play();
    wb.note(fmt::format("aim: launched at x_fraction {:.4g}, v0 = {:.4g}, angle {:.3g} deg", fraction, l.v0,
                        l.angle));
    return;
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  // The ball where this aim releases it (touching the surface at the pressed
  // x, as place_ball puts it), and the launch velocity drawn from its centre.
  const sim::Particles& p = world.particles();
  double radius = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sim::Kind::Projectile) radius = p.radius[i];
  if (radius <= 0.0) radius = 0.5 * wb.recipe().impact.diameter;
  const double landing_x = world.config().box.wrap_x(ui.aim.x);
  const ImVec2 ghost = to_screen(view, landing_x, sim::touching_height(world, landing_x, radius));
  dl->AddCircle(ghost, static_cast<float>(radius * view.viewport.scale), kHandColour, 0, 2.0f);
  const ImVec2 a = ghost;
  const ImVec2 b(ghost.x + (io.MousePos.x - to_screen(view, ui.aim.x, ui.aim.y).x),
                 ghost.y + (io.MousePos.y - to_screen(view, ui.aim.x, ui.aim.y).y));
  const ImU32 colour = l.downward ? kHandColour : IM_COL32(160, 160, 160, 255);
  dl->AddLine(a, b, colour, 3.0f);
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  if (len > 1.0) {
    const float ux = static_cast<float>((b.x - a.x) / len), uy = static_cast<float>((b.y - a.y) / len);
    dl->AddTriangleFilled(b, ImVec2(b.x - 12 * ux - 6 * uy, b.y - 12 * uy + 6 * ux),
                          ImVec2(b.x - 12 * ux + 6 * uy, b.y - 12 * uy - 6 * ux), colour);
  }
  const std::string text = l.downward ? fmt::format("v0 = {:.3g}, angle {:.3g} deg", l.v0, l.angle)
                                      : std::string("aim downward");
  const ImVec2 at(b.x + 10, b.y - 8);
  dl->AddRectFilled(ImVec2(at.x - 3, at.y - 2), ImVec2(at.x + ImGui::CalcTextSize(text.c_str()).x + 3, at.y + 16),
                    IM_COL32(0, 0, 0, 170));
  dl->AddText(at, IM_COL32(255, 255, 255, 255), text.c_str());
}
}  // namespace

std::pair<double, double> scene_to_world(const SceneView& v, ImVec2 s) {
  return {v.viewport.origin_x + (s.x - v.origin.x) / v.viewport.scale,
          v.viewport.origin_y + (static_cast<double>(v.height) - (s.y - v.origin.y)) / v.viewport.scale};
}

Launch launch_of(double x0, double y0, double x1, double y1) {
  const double dx = x1 - x0, dy = y1 - y0;
  Launch l;
  l.v0 = kAimSpeedPerLength * std::hypot(dx, dy);
  l.downward = dy < 0.0;
  l.angle = std::atan2(dx, -dy) * 180.0 / kPi;
  return l;
}

long pick(const sim::World& world, double x, double y) {
  const sim::Particles& p = world.particles();
  const sim::Box& box = world.config().box;
  long best = -1;
  double best_d = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = box.periodic_x ? box.wrap_dx(p.x[i] - x) : p.x[i] - x, dy = p.y[i] - y;
    const double d2 = dx * dx + dy * dy;
    if (d2 <= p.radius[i] * p.radius[i] && d2 < best_d) {
      best_d = d2;
      best = static_cast<long>(p.id[i]);
    }
  }
  return best;
}

void scene_hands(Workbench& wb, UiState& ui, const sim::World& world, const SceneView& view) {
  switch (wb.tool) {
    case Workbench::Tool::Look:
      look(wb, ui, world, view);
      break;
    case Workbench::Tool::Pull:
      pull(wb, ui, world, view);
      break;
    case Workbench::Tool::Aim:
      aim(wb, ui, world, view);
      break;
  }
}

}  // namespace crater::gui
