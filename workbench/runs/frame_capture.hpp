#pragma once
// Frame capture: a probe attached to an impact only when its recipe asks for
// frames. It renders offscreen (OSMesa) every `frames.every` into frames/,
// keeps the two snapshot frames for the Fig. 1 montage, and at the end turns
// the frames into movie.mp4.
#include <filesystem>
#include <memory>
#include <string>

#include "render/disk_renderer.hpp"
#include "render/image.hpp"
#include "sim/core/world.hpp"
#include "sim/io/byte_stream.hpp"
#include "workbench/runs/frame_painter.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

class FrameCapture {
 public:
  FrameCapture(const recipe::Recipe& r, const std::filesystem::path& run_dir);
  // Called after every sample of the run.
  void on_sample(const sim::World& world, double t);
  // Movie and montage; returns a line for the log.
  std::string finish(double depth);
  // Where it is (the next frame due, the frames written, the two snapshots),
  // for a checkpoint; restore() gives a capture of the same recipe and folder
  // that state, so a resumed run films on as if never stopped. restore()
  // throws sim::ByteStreamError on a state it cannot read.
  void save(sim::ByteWriter& out) const;
  void restore(sim::ByteReader& in);

 private:
  render::Camera camera(const sim::World& world) const;
  recipe::Recipe recipe_;
  std::filesystem::path dir_;
  FramePainter painter_;
  double next_frame_ = 0.0;
  int frames_ = 0;
  render::Image early_, late_;
  double early_t_ = -1.0, late_t_ = -1.0;
  // Pixels per d_g of the last painted view (the montage's scale bar); not
  // checkpointed: the crater view's scale is fixed by the recipe, and a
  // resumed run paints again before it finishes.
  double pixels_per_unit_ = 0.0;
  double surface_y_ = 0.0;  // for the crater view
  bool have_surface_ = false;
};

}  // namespace crater::runs
