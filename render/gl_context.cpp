#include "render/gl_context.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>

#include <cstring>
#include <string>
#include <vector>

namespace crater::render {

struct OffscreenContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;  // width * height * 4, top row first (OSMESA_Y_UP = 0)
};

namespace {
std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }
}  // namespace

OffscreenContext::OffscreenContext(int width, int height)
    : impl_(new Impl), width_(width), height_(height) {
  try {
    if (width <= 0 || height <= 0)
      throw RenderError("offscreen context: size " + size_text(width, height) + " is not positive");
    GLint max_w = 0, max_h = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
    if ((max_w > 0 && width > max_w) || (max_h > 0 && height > max_h))
      throw RenderError("offscreen context: size " + size_text(width, height) +
                        " exceeds OSMesa's limit " + size_text(max_w, max_h));
    const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,   0,
                           OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS,   0,
                           OSMESA_PROFILE,      OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3,
                           0};
    impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!impl_->context)
      throw RenderError("offscreen context: OSMesa could not create an OpenGL 3.3 core context "
                        "(is libOSMesa built with gallium/llvmpipe?)");
    impl_->buffer.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
    make_current();
    GLint dims[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
    if ((dims[0] > 0 && width > dims[0]) || (dims[1] > 0 && height > dims[1]))
      throw RenderError("offscreen context: size " + size_text(width, height) +
                        " exceeds GL_MAX_VIEWPORT_DIMS " + size_text(dims[0], dims[1]));
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    description_ = std::string(version ? version : "?") + " / " + (renderer ? renderer : "?");
  } catch (...) {
    if (impl_->context) OSMesaDestroyContext(impl_->context);
    delete impl_;
    throw;
  }
}

OffscreenContext::~OffscreenContext() {
  if (impl_->context) OSMesaDestroyContext(impl_->context);
  delete impl_;
}

void OffscreenContext::make_current() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw RenderError("offscreen context: OSMesaMakeCurrent failed for " + size_text(width_, height_));
  // Row 0 of the buffer is the top of the frame (GL's row height-1).
  OSMesaPixelStore(OSMESA_Y_UP, 0);
}

void OffscreenContext::finish() {
  glFinish();  // OSMesa copies the frame into the buffer on finish
}

Image OffscreenContext::read_back() { return read_back(width_, height_); }

Image OffscreenContext::read_back(int width, int height) {
  Image out;
  read_back(out, width, height);
  return out;
}

void OffscreenContext::read_back(Image& out, int width, int height) {
  if (width <= 0 || height <= 0 || width > width_ || height > height_)
    throw RenderError("read_back: " + size_text(width, height) + " does not fit the " +
                      size_text(width_, height_) + " context");
  finish();
  out.width = width;
  out.height = height;
  out.rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  const std::size_t src_row = static_cast<std::size_t>(width_) * 4;
  const std::size_t dst_row = static_cast<std::size_t>(width) * 4;
  // A frame drawn with glViewport(0, 0, width, height) sits at the bottom of
  // the GL framebuffer, i.e. in the last `height` rows of the buffer.
  const std::uint8_t* src = impl_->buffer.data() + static_cast<std::size_t>(height_ - height) * src_row;
  if (width == width_) {
    std::memcpy(out.rgba.data(), src, dst_row * static_cast<std::size_t>(height));
  } else {
    for (int y = 0; y < height; ++y)
      std::memcpy(out.rgba.data() + static_cast<std::size_t>(y) * dst_row,
                  src + static_cast<std::size_t>(y) * src_row, dst_row);
  }
}

}  // namespace crater::render
