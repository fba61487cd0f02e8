#include "workbench/runs/frame_painter.hpp"

#include <algorithm>

#include "render/colouring.hpp"
#include "render/montage.hpp"

namespace crater::runs {

FramePainter::FramePainter(const recipe::FrameSettings& frames) {
  options_.width = frames.width;
  options_.height = frames.height;
  options_.mode = render::parse_mode(frames.colour).value_or(render::ColourMode::InitialX);
  options_.band_width = frames.band_width;
  context_ = std::make_unique<render::OffscreenContext>(options_.width, options_.height);
  renderer_ = std::make_unique<render::DiskRenderer>(*context_);
}

render::Image FramePainter::plain(const sim::World& world, const render::Camera& camera) {
  return renderer_->render(world, camera, options_);
}

std::optional<render::Image> FramePainter::legend(int width, int height) const {
  if (options_.mode == render::ColourMode::InitialX) return std::nullopt;
  const render::ColourRange range = renderer_->last_frame().range;
  return render::colour_bar(render::colour_bar(options_.mode, 64), range.min, range.max,
                            render::mode_label(options_.mode), width, height);
}

render::Image FramePainter::paint(const sim::World& world, const render::Camera& camera) {
  render::Image image = plain(world, camera);
  bar_w_ = bar_h_ = 0;
  // Wide enough for the longest label ("contacts (magenta: rattler)") at its font, within the frame.
  const int w = std::min(options_.width - 24, std::max(260, options_.width / 4)), h = std::max(48, options_.height / 14);
  if (const std::optional<render::Image> bar = legend(w, h)) {
    bar_w_ = w;
    bar_h_ = h;
    image.blit(*bar, options_.width - bar_w_ - 12, 12);
  }
  return image;
}

void FramePainter::add_caption(render::Image& image, const std::string& caption) {
  if (caption.empty()) return;
  if (!font_) font_ = std::make_unique<render::Font>(render::default_font_path(), std::max(11, options_.height / 40));
  const int pad = std::max(3, options_.height / 150);
  const int w = font_->text_width(caption) + 2 * pad, h = font_->line_height() + 2 * pad;
  // Beside the colour bar if both fit across, else under it.
  const bool beside = bar_w_ == 0 || 12 + w + 12 + bar_w_ + 12 <= image.width;
  const int y = beside ? 12 : 12 + bar_h_ + 6;
  render::Image box(std::min(w, image.width - 12), std::min(h, image.height), render::Rgba{255, 255, 255, 255});
  font_->draw(box, pad, pad + font_->ascender(), caption, render::Rgba{0, 0, 0, 255});
  image.blit(box, 12, y);
}

}  // namespace crater::runs
