#include "workbench/runs/frame_capture.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "render/montage.hpp"
#include "render/movie.hpp"
#include "render/png_io.hpp"
#include "workbench/files/output_folder.hpp"
#include "workbench/files/run_folder.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

namespace {
std::size_t ball_index(const sim::World& w) {
  const auto& kind = w.particles().kind;
  return static_cast<std::size_t>(std::find(kind.begin(), kind.end(), sim::Kind::Projectile) - kind.begin());
}
}  // namespace

FrameCapture::FrameCapture(const recipe::Recipe& r, const fs::path& run_dir)
    : recipe_(r), dir_(files::run_folder::frames_dir(run_dir)), painter_(r.frames) {
  files::ensure_writable_dir(dir_);
}

render::Camera FrameCapture::camera(const sim::World& world) const {
  if (recipe_.frames.view == "crater") {
    const std::size_t b = ball_index(world);
    const double D = recipe_.impact.diameter;
    const double cx = b < world.particles().size() ? world.particles().x[b] : 0.5 * world.config().box.width;
    // Framed on the initial surface, wide enough for the rims, with the ball
    // in view from release (top at +D) to a depth of about one diameter.
    return render::frame_region(cx, surface_y_ - 0.25 * D, 4.0 * D, recipe_.frames.width, recipe_.frames.height);
  }
  // The whole bed, with room above the surface for the ball and its splash.
  render::Camera cam = render::frame_world(world, recipe_.frames.width, recipe_.frames.height, 2.0);
  cam.y1 = std::max(cam.y1, surface_y_ + 1.5 * recipe_.impact.diameter);
  return cam;
}

void FrameCapture::on_sample(const sim::World& world, double t) {
  if (!have_surface_) {
    const std::size_t b = ball_index(world);
    surface_y_ = b < world.particles().size() ? world.particles().y[b] - world.particles().radius[b] : 0.0;
    have_surface_ = true;
  }
  const bool frame_due = recipe_.frames.every > 0.0 && t + 1e-9 >= next_frame_;
  const bool early_due = early_t_ < 0.0 && recipe_.frames.snapshot_early >= 0.0 && t + 1e-9 >= recipe_.frames.snapshot_early;
  const bool late_due = late_t_ < 0.0 && recipe_.frames.snapshot_late >= 0.0 && t + 1e-9 >= recipe_.frames.snapshot_late;
  if (!frame_due && !early_due && !late_due) return;
  const render::Camera cam = camera(world);
  const render::Image image = painter_.paint(world, cam);
  pixels_per_unit_ = image.width / (cam.x1 - cam.x0);
  if (frame_due) {
    render::write_png((dir_ / fmt::format("frame_{:05d}.png", frames_)).string(), image,
                      render::PngOptions::fast());
    ++frames_;
    next_frame_ += recipe_.frames.every;
  }
  if (early_due) early_ = image, early_t_ = t;
  if (late_due) late_ = image, late_t_ = t;
}

std::string FrameCapture::finish(double depth) {
  // Named inside the run folder: the folder is published under its own name when the run ends.
  std::string log = fmt::format("frames: {} in frames/", frames_);
  if (recipe_.frames.movie && frames_ > 1) {
    const render::MovieResult movie = render::make_movie(dir_.string(), "frame_%05d.png", recipe_.frames.fps,
                                                         (files::run_folder::movie(dir_.parent_path())).string());
    log += movie.made ? "; movie.mp4" : "; no movie: " + movie.message;
  }
  if (early_t_ >= 0.0 && late_t_ >= 0.0) {
    const auto caption = [&](double t) {
      return fmt::format("t = {:.2f}   D_b = {:g},  ρ_b/ρ_g = {:g},  v₀ = {:g},  μ = {:g}", t,
                         recipe_.impact.diameter, recipe_.impact.density_ratio, recipe_.impact.v0,
                         recipe_.material.grain.mu);
    };
    render::MontageOptions opt;
    opt.panel_width = std::min(recipe_.frames.width, 960);
    opt.title = fmt::format("{} (final depth d = {:.2f})", recipe_.name, depth);
    // Both at one scale, each with a scale bar in d_g.
    const render::Image m = render::montage(
        {{early_, caption(early_t_), pixels_per_unit_}, {late_, caption(late_t_), pixels_per_unit_}}, 2, opt);
    render::write_png((files::run_folder::montage(dir_.parent_path())).string(), m);
    log += "; montage.png";
  }
  return log;
}

namespace {
void save_image(sim::ByteWriter& out, const render::Image& image) {
  out.put(image.width);
  out.put(image.height);
  out.put_vector(image.rgba);
}
render::Image restore_image(sim::ByteReader& in) {
  render::Image image;
  image.width = in.get<int>("snapshot width");
  image.height = in.get<int>("snapshot height");
  image.rgba = in.get_vector<std::uint8_t>("snapshot pixels");
  if (image.width < 0 || image.height < 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
    throw sim::ByteStreamError("a snapshot's pixels do not fill its size");
  return image;
}
}  // namespace

void FrameCapture::save(sim::ByteWriter& out) const {
  out.put(next_frame_);
  out.put(frames_);
  out.put(early_t_);
  out.put(late_t_);
  out.put(surface_y_);
  out.put(static_cast<std::uint8_t>(have_surface_));
  save_image(out, early_);
  save_image(out, late_);
}

void FrameCapture::restore(sim::ByteReader& in) {
  next_frame_ = in.get<double>("next frame time");
  frames_ = in.get<int>("frames written");
  early_t_ = in.get<double>("early snapshot time");
  late_t_ = in.get<double>("late snapshot time");
  surface_y_ = in.get<double>("surface height");
  have_surface_ = in.get<std::uint8_t>("surface known") != 0;
  early_ = restore_image(in);
  late_ = restore_image(in);
}

}  // namespace crater::runs
