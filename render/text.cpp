#include "render/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "render/render_error.hpp"

namespace crater::render {

namespace {

// Decodes UTF-8 leniently: a malformed byte becomes U+FFFD rather than an
// exception, because a caption typo should not abort a long render.
std::vector<char32_t> decode_utf8(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    const int extra = b < 0x80 ? 0 : (b >> 5) == 0x6 ? 1 : (b >> 4) == 0xE ? 2 : (b >> 3) == 0x1E ? 3 : -1;
    if (extra < 0 || i + static_cast<std::size_t>(extra) >= s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? b : static_cast<char32_t>(b & (0x3F >> extra));
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto c = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      if ((c >> 6) != 0x2) ok = false;
      cp = (cp << 6) | (c & 0x3F);
    }
    out.push_back(ok ? cp : 0xFFFD);
    i += ok ? static_cast<std::size_t>(extra) + 1 : 1;
  }
  return out;
}

struct Glyph {
  int width = 0, rows = 0, left = 0, top = 0, advance = 0;
  std::vector<std::uint8_t> coverage;  // width * rows, 8-bit grey
};

}  // namespace

std::string default_font_path() {
  if (const char* env = std::getenv("CRATER_FONT"); env && *env) {
    if (std::filesystem::exists(env)) return env;
    throw RenderError(std::string("CRATER_FONT points to a missing file: ") + env);
  }
  for (const char* p : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf",
                        "/usr/share/fonts/dejavu/DejaVuSans.ttf", "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf"})
    if (std::filesystem::exists(p)) return p;
  throw RenderError("DejaVuSans.ttf not found (looked in /usr/share/fonts/...): apt-get install fonts-dejavu-core");
}

struct Font::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  std::map<char32_t, Glyph> cache;  // glyph rendering dominates caption cost

  ~Impl() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }

  const Glyph& glyph(char32_t cp) {
    if (auto it = cache.find(cp); it != cache.end()) return it->second;
    Glyph g;
    // A code point the font lacks loads as glyph 0 (the "notdef" box).
    if (FT_Load_Char(face, cp, FT_LOAD_RENDER) == 0) {
      const FT_GlyphSlot slot = face->glyph;
      const FT_Bitmap& bm = slot->bitmap;
      g.width = static_cast<int>(bm.width);
      g.rows = static_cast<int>(bm.rows);
      g.left = slot->bitmap_left;
      g.top = slot->bitmap_top;
      g.advance = static_cast<int>((slot->advance.x + 32) >> 6);
      g.coverage.resize(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.rows));
      for (int r = 0; r < g.rows; ++r)  // pitch may be padded or negative
        for (int c = 0; c < g.width; ++c)
          g.coverage[static_cast<std::size_t>(r * g.width + c)] = bm.buffer[r * bm.pitch + c];
    }
    return cache.emplace(cp, std::move(g)).first->second;
  }
};

Font::Font(const std::string& ttf_path, int pixel_size) : impl_(std::make_unique<Impl>()) {
  if (FT_Init_FreeType(&impl_->library) != 0) throw RenderError("FreeType failed to initialise");
  if (FT_New_Face(impl_->library, ttf_path.c_str(), 0, &impl_->face) != 0)
    throw RenderError("cannot load font " + ttf_path + " (missing or not a TrueType/OpenType file)");
  if (pixel_size < 1 || FT_Set_Pixel_Sizes(impl_->face, 0, static_cast<FT_UInt>(pixel_size)) != 0)
    throw RenderError("cannot set font size " + std::to_string(pixel_size) + " for " + ttf_path);
}

Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

int Font::line_height() const { return static_cast<int>((impl_->face->size->metrics.height + 63) >> 6); }
int Font::ascender() const { return static_cast<int>((impl_->face->size->metrics.ascender + 63) >> 6); }
int Font::descender() const { return static_cast<int>((-impl_->face->size->metrics.descender + 63) >> 6); }

int Font::text_width(const std::string& utf8) const {
  int pen = 0, extent = 0;
  for (char32_t cp : decode_utf8(utf8)) {
    const Glyph& g = impl_->glyph(cp);
    extent = std::max({extent, pen + g.advance, pen + g.left + g.width});
    pen += g.advance;
  }
  return extent;
}

void Font::draw(Image& image, int x, int baseline_y, const std::string& utf8, Rgba colour) const {
  int pen = x;
  for (char32_t cp : decode_utf8(utf8)) {
    const Glyph& g = impl_->glyph(cp);
    for (int r = 0; r < g.rows; ++r) {
      const int py = baseline_y - g.top + r;
      if (py < 0 || py >= image.height) continue;
      for (int c = 0; c < g.width; ++c) {
        const int px = pen + g.left + c;
        if (px < 0 || px >= image.width) continue;
        const int cov = g.coverage[static_cast<std::size_t>(r * g.width + c)] * colour.a / 255;
        if (cov == 0) continue;
        const Rgba bg = image.at(px, py);
        const auto mix = [cov](int fg, int back) { return static_cast<std::uint8_t>((fg * cov + back * (255 - cov) + 127) / 255); };
        image.set(px, py, {mix(colour.r, bg.r), mix(colour.g, bg.g), mix(colour.b, bg.b), mix(255, bg.a)});
      }
    }
    pen += g.advance;
  }
}

}  // namespace crater::render
