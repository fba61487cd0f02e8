#pragma once
// An offscreen OpenGL 3.3+ core context on OSMesa (llvmpipe): no GPU, no
// display. Create one per run for the largest frame size it will draw; it
// owns the RGBA colour buffer OSMesa renders into (rows top to bottom).
//
// GL calls go to whichever context is current; the constructor makes this one
// current, and make_current() does it again (DiskRenderer calls it before
// every frame, so several contexts can coexist in one process).
#include <string>

#include "render/image.hpp"
#include "render/render_error.hpp"

namespace crater::render {

class OffscreenContext {
 public:
  // Throws RenderError if the size is not positive, above OSMesa's limit
  // (OSMESA_MAX_WIDTH/HEIGHT) or GL_MAX_VIEWPORT_DIMS, or if OSMesa cannot
  // create a 3.3 core context.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  void make_current();
  // glFinish: waits for the GL work and lets OSMesa fill the colour buffer.
  void finish();

  // Finishes the GL work (finish(); nearly free when already finished) and
  // copies the top-left width×height corner of the frame, top row first.
  // Without arguments: the whole frame.
  Image read_back();
  Image read_back(int width, int height);
  // The same into an existing image (reuses its storage).
  void read_back(Image& out, int width, int height);

  // "4.5 (Core Profile) Mesa 22.3.6 / llvmpipe (...)".
  const std::string& description() const { return description_; }

 private:
  struct Impl;
  Impl* impl_;
  int width_, height_;
  std::string description_;
};

}  // namespace crater::render
