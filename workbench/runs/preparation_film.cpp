#include "workbench/runs/preparation_film.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "render/movie.hpp"
#include "render/png_io.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/protocols/bed_preparation.hpp"
#include "workbench/files/output_folder.hpp"
#include "workbench/files/run_folder.hpp"
#include "workbench/files/output_schema.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

namespace {
constexpr int kPanelHeight = 560;  // the tallest montage panel [px]: a dozen phases fit a page
}

PreparationFilm::PreparationFilm(const recipe::Recipe& r, const fs::path& run_dir)
    : recipe_(r), run_dir_(run_dir), dir_(files::run_folder::frames_dir(run_dir)), painter_(r.frames) {
  files::ensure_writable_dir(dir_);
}

void PreparationFilm::capture(const std::string& phase, const sim::World& world, bool write_frame,
                              bool keep_for_montage) {
  if (!have_camera_) {
    // Framed once, on the inserted grains (the tallest the bed ever is), so
    // the film does not jump as the bed settles.
    camera_ = render::frame_world(world, recipe_.frames.width, recipe_.frames.height, 2.0);
    have_camera_ = true;
  }
  const double packing = sim::measure_bed(world).packing_bulk;
  const std::string caption = fmt::format("{}   t = {:.2f}   packing {:.4f}", phase, world.time(), packing);
  // The montage's panels: each phase's state framed on itself and cropped to
  // the container, all as tall, the caption underneath.
  if (keep_for_montage) {
    const render::Camera tight = render::frame_world(world, recipe_.frames.width, recipe_.frames.height, 2.0);
    const render::Image full = painter_.plain(world, tight);
    const render::Viewport& v = painter_.viewport();
    const sim::Box& box = world.config().box;
    const auto [lo, hi] = std::minmax_element(world.particles().y.begin(), world.particles().y.end());
    const int c0 = static_cast<int>(v.column(box.x_min - 2.0)), c1 = static_cast<int>(v.column(box.x_min + box.width + 2.0));
    const int r0 = static_cast<int>(v.row(*hi + 3.0)), r1 = static_cast<int>(v.row(*lo - 2.0));
    // Kept at the render's resolution with its scale; finish() brings every
    // panel to one scale, so a loose pour is drawn taller than the bed it becomes.
    panels_.push_back({full.crop(c0, r0, c1 - c0, r1 - r0),
                       fmt::format("{}, t = {:.1f}, packing {:.3f}", phase, world.time(), packing),
                       full.width / (tight.x1 - tight.x0)});
    if (!legend_) legend_ = painter_.legend(kPanelHeight / 2, 60);
  }
  if (write_frame) {
    render::Image image = painter_.paint(world, camera_);
    painter_.add_caption(image, caption);
    const std::string file = fmt::format("frame_{:05d}.png", frames_);
    render::write_png((dir_ / file).string(), image, render::PngOptions::fast());
    csv_ += fmt::format("frames/{},{},{}\n", file, world.time(), phase);
    ++frames_;
    last_framed_phase_ = phase;
    while (next_frame_ <= world.time() + 1e-9) next_frame_ += recipe_.frames.every;  // the schedule goes on from here
  }
}

void PreparationFilm::on_step(const std::string& phase, bool phase_end, const sim::World& world) {
  const bool filming = recipe_.frames.every > 0.0;
  if (phase_end) {
    // The state the phase leaves: a montage panel, and a frame if the phase has none yet.
    capture(phase, world, filming && last_framed_phase_ != phase, true);
    return;
  }
  if (filming && world.time() + 1e-9 >= next_frame_) capture(phase, world, true, false);
}

std::string PreparationFilm::finish() {
  // Named inside the run folder: the folder is published under its own name when the run ends.
  std::string log = fmt::format("frames: {} in frames/", frames_);
  files::write_csv_file(files::run_folder::frames_list(run_dir_), csv_);
  if (recipe_.frames.movie && frames_ > 1) {
    const render::MovieResult movie =
        render::make_movie(dir_.string(), "frame_%05d.png", recipe_.frames.fps, (files::run_folder::movie(run_dir_)).string());
    log += movie.made ? "; movie.mp4" : "; no movie: " + movie.message;
  }
  if (!panels_.empty()) {
    render::MontageOptions opt;
    opt.title = fmt::format("{}: the bed at the end of each phase", recipe_.name);
    opt.font_size = 14;
    // One scale for all, the tallest bed kPanelHeight pixels tall.
    double tallest = 0.0;  // [d_g]
    for (const render::Panel& p : panels_) tallest = std::max(tallest, p.image.height / p.pixels_per_unit);
    const double scale = tallest > 0.0 ? kPanelHeight / tallest : 1.0;
    std::vector<render::Panel> panels;
    for (const render::Panel& p : panels_) {
      if (p.pixels_per_unit <= scale) {
        panels.push_back(p);
        continue;
      }
      const int w = std::max(1, static_cast<int>(std::lround(p.image.width * scale / p.pixels_per_unit)));
      render::Image shrunk = render::downscale(p.image, w);
      const double ppu = p.pixels_per_unit * shrunk.width / p.image.width;
      panels.push_back({std::move(shrunk), p.caption, ppu});
    }
    if (legend_) panels.push_back({*legend_, "colour"});
    const int n = static_cast<int>(panels.size());
    const int columns = n <= 8 ? n : 6;  // a short protocol in one row
    render::write_png((files::run_folder::montage(run_dir_)).string(), render::montage(panels, columns, opt));
    log += "; montage.png";
  }
  return log;
}

}  // namespace crater::runs
