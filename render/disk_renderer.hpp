#pragma once
// Draws a World as antialiased disks (one instanced draw call for all of
// them) on an OffscreenContext, optionally with the contact force network on
// top (a second instanced call), and reads the frame back.
//
//   OffscreenContext gl(1920, 1080);            // once per run
//   DiskRenderer renderer(gl);                  // keeps its GL buffers across frames
//   RenderOptions opt;                          // 1920×1080, Fig. 1 bands
//   Image frame = renderer.render(world, frame_world(world, 1920, 1080, 2.0), opt);
//
// Periodic x: every periodic image of a disk (or force line) that the view
// shows is drawn, so a disk crossing the seam appears on both sides. With
// RenderOptions::one_period (the default) the drawing is limited to one
// period centred on the view: a whole-bed view is cut cleanly at the box
// edges instead of repeating the bed into its margins; a view narrower than
// the box is not affected.
#include <cstddef>
#include <vector>

#include "render/colouring.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "sim/core/world.hpp"

namespace crater::render {

// The world rectangle to show (x0 < x1, y0 < y1). The renderer fits it inside
// the image keeping the aspect ratio (disks stay round), centred: a rectangle
// of another aspect than the image shows a little more than asked.
struct Camera {
  double x0 = 0.0, y0 = 0.0, x1 = 1.0, y1 = 1.0;
};

// The whole bed: the box width across (periodic box; the particles' extent
// otherwise) and every grain, floor and wall grain up and down, plus `margin`
// world units [d_g] on every side, widened or heightened to the image's
// aspect ratio around the bed's centre. The projectile is not included (a
// ball far above would shrink the bed); frame_region follows it.
Camera frame_world(const sim::World& world, int width, int height, double margin);
// A view `w` world units wide centred on (cx, cy), of the image's aspect ratio.
Camera frame_region(double cx, double cy, double w, int width, int height);

// How a camera maps onto an image of width×height pixels: world x at pixel
// column u is origin_x + u/scale; world y at the bottom edge is origin_y.
struct Viewport {
  double origin_x = 0.0, origin_y = 0.0;  // world coordinates of the bottom-left corner
  double scale = 1.0;                     // pixels per world unit
  int width = 0, height = 0;
  // Pixel coordinates (column, row from the TOP, continuous: pixel (c, r)
  // covers [c, c+1) × [r, r+1)) of a world point, for annotating frames.
  double column(double x) const { return (x - origin_x) * scale; }
  double row(double y) const { return height - (y - origin_y) * scale; }
};
// Throws RenderError for an empty camera rectangle or image.
Viewport fit(const Camera& camera, int width, int height);

struct RenderOptions {
  int width = 1920, height = 1080;  // at most the context's size
  ColourMode mode = ColourMode::InitialX;
  double band_width = 10.0;  // InitialX bands [d_g], measured from box.x_min
  Rgba background{255, 255, 255, 255};
  bool outlines = false;  // a dark ring at the edge of every disk
  float outline_px = 1.0f;
  Rgba outline_colour{50, 50, 50, 255};
  bool force_chains = false;  // the force network on top (always on in mode Force)
  double speed_max = 0;       // Speed: top of the colour map; 0: auto_speed_max
  double overlap_max = 0;     // Overlap: top of the colour map [d_g]; 0: the largest in the frame
  double force_max = 0;       // force lines: darkest and widest; 0: auto_force_max
  // Strongest force line, as a fraction of the smaller radius of the pair (the
  // weakest is 15% of that, lines under 1 px fade instead of thinning).
  double chain_width = 0.6;
  bool one_period = true;  // see the header comment
};

// What the last frame drew.
struct FrameInfo {
  Viewport viewport;
  ColourRange range;       // of the mode's map (colour_range; [0, force_max] for Force; [0, 0] for InitialX)
  double force_max = 0.0;  // scale of the force lines, when drawn
  std::size_t disks = 0;   // instances drawn, periodic images included
  std::size_t lines = 0;
};

class DiskRenderer {
 public:
  // The context must outlive the renderer.
  explicit DiskRenderer(OffscreenContext& context);
  ~DiskRenderer();
  DiskRenderer(const DiskRenderer&) = delete;
  DiskRenderer& operator=(const DiskRenderer&) = delete;

  // draw() then read back the width×height frame.
  Image render(const sim::World& world, const Camera& camera, const RenderOptions& options);
  // Issues the GL commands of a frame without waiting for them (the caller
  // finishes and reads back through the context). Throws RenderError if the
  // size does not fit the context or GL reports an error.
  void draw(const sim::World& world, const Camera& camera, const RenderOptions& options);

  const FrameInfo& last_frame() const { return info_; }

 private:
  struct Gl;
  OffscreenContext& context_;
  Gl* gl_;
  FrameInfo info_;
};

}  // namespace crater::render
