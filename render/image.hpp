#pragma once
// An 8-bit RGBA image, rows top to bottom: what the renderer reads back and
// what PNG files, montages and charts hold.
#include <cstdint>
#include <vector>

namespace crater::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba&) const = default;
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, row-major, top row first

  Image() = default;
  Image(int w, int h, Rgba fill = {255, 255, 255, 255});
  Rgba at(int x, int y) const;
  void set(int x, int y, Rgba c);
  // Copies `src` with its top-left corner at (x, y), clipped.
  void blit(const Image& src, int x, int y);
  // The w×h part with its top-left corner at (x, y), clipped to the image.
  Image crop(int x, int y, int w, int h) const;
};

}  // namespace crater::render
