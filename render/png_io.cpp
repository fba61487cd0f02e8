#include "render/png_io.hpp"

#include "render/output_file.hpp"
#include "render/render_error.hpp"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <string>

namespace crater::render {

namespace {

// libpng writes through this callback into memory; the bytes then go to disk
// in one atomic write (render/output_file.hpp).
void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

void no_flush(png_structp) {}

}  // namespace

void write_png(const std::string& path, const Image& image, const PngOptions& options) {
  std::string bytes;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw RenderError("cannot write " + path + ": libpng could not start");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw RenderError("cannot write " + path + ": libpng failed to encode the image");
  }
  png_set_write_fn(png, &bytes, append_bytes, no_flush);
  png_set_compression_level(png, options.compression_level);
  png_set_filter(png, 0, options.filter_rows ? PNG_ALL_FILTERS : PNG_FILTER_NONE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, &image.rgba[static_cast<std::size_t>(y) * image.width * 4]);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  write_output_file(path, bytes);
}

Image read_png(const std::string& path) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str()))
    throw RenderError("cannot read " + path + ": " + img.message);
  img.format = PNG_FORMAT_RGBA;
  Image out(static_cast<int>(img.width), static_cast<int>(img.height));
  if (!png_image_finish_read(&img, nullptr, out.rgba.data(), 0, nullptr)) {
    png_image_free(&img);
    throw RenderError("cannot decode " + path + ": " + img.message);
  }
  return out;
}

}  // namespace crater::render
