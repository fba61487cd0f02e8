#pragma once
// Text for captions, panel letters and colour-bar ticks, rasterised with
// FreeType straight into an Image, so montages need no external tool.
#include <map>
#include <memory>
#include <string>

#include "render/image.hpp"

namespace crater::render {

// DejaVuSans.ttf from the usual Debian/Arch/Fedora places, or $CRATER_FONT.
// Throws RenderError naming the package (fonts-dejavu-core) when absent.
std::string default_font_path();

class Font {
 public:
  // Throws RenderError naming the path if FreeType cannot open it.
  explicit Font(const std::string& ttf_path, int pixel_size);
  ~Font();
  Font(Font&&) noexcept;
  Font& operator=(Font&&) noexcept;
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // Blends glyph coverage (times colour.a) over the image; clipped at edges.
  // Not thread-safe: the glyph cache and the FreeType face are shared.
  void draw(Image& image, int x, int baseline_y, const std::string& utf8, Rgba colour) const;
  // Horizontal extent of the ink and advances from x, so a box of this width
  // holds every drawn pixel (used for centring and layout).
  int text_width(const std::string& utf8) const;
  int line_height() const;  // baseline-to-baseline distance
  int ascender() const;     // pixels above the baseline
  int descender() const;    // pixels below the baseline (positive)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace crater::render
