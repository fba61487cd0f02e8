#pragma once
// Where the scene view's picture comes from: the renderer's image of the
// live world, as a texture ImGui can show. The headless mode paints into the
// one OSMesa context ImGui also draws into; the window mode paints on a GL
// thread of its own and uploads the image into the window's context
// (OSMesa and GLX cannot be current on one thread in turn: Mesa crashes).
#include "imgui.h"
#include "render/disk_renderer.hpp"
#include "render/image.hpp"
#include "sim/core/world.hpp"

namespace crater::gui {

class SceneCanvas {
 public:
  virtual ~SceneCanvas() = default;
  // Renders `world` and returns the texture holding the image.
  virtual ImTextureID paint(const sim::World& world, const render::Camera& camera,
                            const render::RenderOptions& options) = 0;
  // The last image (for "snapshot scene") and how it maps the world.
  virtual const render::Image& image() const = 0;
  virtual const render::FrameInfo& frame() const = 0;
};

}  // namespace crater::gui
