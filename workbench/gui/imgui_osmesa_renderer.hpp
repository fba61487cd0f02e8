#pragma once
// Draws Dear ImGui's draw lists into the current OSMesa context (the one
// render::OffscreenContext made), so the headless workbench paints its scene
// and its panels into ONE offscreen GL 3.3 core context.
//
// Why not imgui_impl_opengl3: Debian's build loads its GL entry points with
// dlopen("libGL.so.1") + glXGetProcAddressARB, which (glvnd) hands back
// dispatch stubs bound to no context when only OSMesa is current, so its
// Init fails ("Failed to initialize OpenGL loader!"). This renderer calls
// the GL functions crater_render links (libOSMesa's) directly. The window
// mode keeps the stock backend, on its own GLX context.
#include <cstdint>

struct ImDrawData;

namespace crater::gui {

class OsmesaImguiRenderer {
 public:
  // Needs the ImGui context (fonts) and a current OSMesa context.
  OsmesaImguiRenderer();
  ~OsmesaImguiRenderer();
  OsmesaImguiRenderer(const OsmesaImguiRenderer&) = delete;
  OsmesaImguiRenderer& operator=(const OsmesaImguiRenderer&) = delete;

  // Clears the width×height frame to the background and draws the lists.
  void render(const ImDrawData* data, int width, int height);

 private:
  unsigned program_ = 0, vao_ = 0, vbo_ = 0, ebo_ = 0, font_texture_ = 0;
  int u_projection_ = -1, u_texture_ = -1;
};

}  // namespace crater::gui
