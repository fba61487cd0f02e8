#pragma once
// PNG files through libpng. Frame capture favours speed (low zlib level, no
// row filter); figures for the README favour size. Writes are atomic
// (render/output_file.hpp).
#include <string>

#include "render/image.hpp"
#include "render/render_error.hpp"

namespace crater::render {

struct PngOptions {
  int compression_level = 6;  // zlib 0 (none) .. 9 (smallest)
  bool filter_rows = true;    // adaptive row filters: smaller files, slower
  static PngOptions fast() { return {1, false}; }
};

// Throws RenderError naming the path and the reason (missing folder, not writable, ...).
void write_png(const std::string& path, const Image& image, const PngOptions& options = {});
Image read_png(const std::string& path);

}  // namespace crater::render
