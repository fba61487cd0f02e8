#pragma once
// One frame as a run's films show it: the renderer's image of the world in
// the recipe's colour mode, with the mode's labelled colour bar in the top
// right corner (every mode but the initial-x bands); a caption can be added
// in the top left (under the bar when the frame is too narrow for both).
// Shared by the impact's frames and the bed preparation's.
#include <memory>
#include <optional>
#include <string>

#include "render/disk_renderer.hpp"
#include "render/image.hpp"
#include "render/text.hpp"
#include "sim/core/world.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

class FramePainter {
 public:
  // Creates the offscreen context (a missing OSMesa is reported here, before the run).
  explicit FramePainter(const recipe::FrameSettings& frames);
  render::Image paint(const sim::World& world, const render::Camera& camera);
  // The image alone, no colour bar; viewport() maps it.
  render::Image plain(const sim::World& world, const render::Camera& camera);
  // The labelled colour bar of the last image (none for the initial-x bands).
  std::optional<render::Image> legend(int width, int height) const;
  const render::Viewport& viewport() const { return renderer_->last_frame().viewport; }
  void add_caption(render::Image& image, const std::string& caption);
  const render::RenderOptions& options() const { return options_; }

 private:
  render::RenderOptions options_;
  std::unique_ptr<render::OffscreenContext> context_;
  std::unique_ptr<render::DiskRenderer> renderer_;
  std::unique_ptr<render::Font> font_;
  int bar_w_ = 0, bar_h_ = 0;  // the colour bar's box (0 without one)
};

}  // namespace crater::runs
