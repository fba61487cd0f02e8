#pragma once
// Frames of a bed preparation: attached to a bed recipe's
// preparation when it asks for [frames]. A frame every frames.every of
// preparation time, and one at the end of any phase that got none (the
// instant phases, insertion and wall removal, among them), so every phase is
// on film; each captioned with the phase, the time and the bulk packing.
// At the end: frames.csv (file, time, phase), movie.mp4, and montage.png with
// one panel per phase, each the state the phase left.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "render/montage.hpp"
#include "sim/core/world.hpp"
#include "workbench/runs/frame_painter.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

class PreparationFilm {
 public:
  PreparationFilm(const recipe::Recipe& r, const std::filesystem::path& run_dir);
  // The preparation's sampler (sim::PreparationSampler).
  void on_step(const std::string& phase, bool phase_end, const sim::World& world);
  // frames.csv, the movie and the montage; returns a line for the log.
  std::string finish();

 private:
  void capture(const std::string& phase, const sim::World& world, bool write_frame, bool keep_for_montage);
  recipe::Recipe recipe_;
  std::filesystem::path run_dir_, dir_;
  FramePainter painter_;
  render::Camera camera_;
  bool have_camera_ = false;
  double next_frame_ = 0.0;
  int frames_ = 0;
  std::string csv_ = "file,time,phase\n";
  std::string last_framed_phase_;
  std::vector<render::Panel> panels_;
  std::optional<render::Image> legend_;  // the montage's colour bar
};

}  // namespace crater::runs
