#include "render/image.hpp"

#include <algorithm>
#include <cstring>

namespace crater::render {

Image::Image(int w, int h, Rgba fill) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4) {
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i] = fill.r;
    rgba[i + 1] = fill.g;
    rgba[i + 2] = fill.b;
    rgba[i + 3] = fill.a;
  }
}

Rgba Image::at(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

void Image::set(int x, int y, Rgba c) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
  rgba[i] = c.r;
  rgba[i + 1] = c.g;
  rgba[i + 2] = c.b;
  rgba[i + 3] = c.a;
}

void Image::blit(const Image& src, int x, int y) {
  const int x0 = std::max(0, x), x1 = std::min(width, x + src.width);
  if (x1 <= x0) return;
  for (int row = std::max(0, y); row < std::min(height, y + src.height); ++row) {
    const std::size_t from = (static_cast<std::size_t>(row - y) * src.width + (x0 - x)) * 4;
    const std::size_t to = (static_cast<std::size_t>(row) * width + x0) * 4;
    std::memcpy(&rgba[to], &src.rgba[from], static_cast<std::size_t>(x1 - x0) * 4);
  }
}

Image Image::crop(int x, int y, int w, int h) const {
  const int x0 = std::clamp(x, 0, width), y0 = std::clamp(y, 0, height);
  const int x1 = std::clamp(x + w, x0, width), y1 = std::clamp(y + h, y0, height);
  Image out(x1 - x0, y1 - y0);
  for (int row = y0; row < y1; ++row)
    std::memcpy(&out.rgba[static_cast<std::size_t>(row - y0) * out.width * 4],
                &rgba[(static_cast<std::size_t>(row) * width + x0) * 4], static_cast<std::size_t>(x1 - x0) * 4);
  return out;
}

}  // namespace crater::render
