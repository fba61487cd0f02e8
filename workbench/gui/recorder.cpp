#include "workbench/gui/recorder.hpp"

#include <cstdio>
#include <filesystem>

#include "render/png_io.hpp"
#include "workbench/files/run_folder.hpp"

namespace crater::gui {

namespace {
constexpr const char* kPattern = "frame_%05d.png";
}

void Recorder::start(const std::string& dir) {
  std::filesystem::create_directories(dir);
  dir_ = dir;
  frames_ = 0;
  last_steps_ = ~0ull;
  recording_ = true;
}

void Recorder::add(const render::Image& image, unsigned long long steps) {
  if (!recording_ || steps == last_steps_ || image.width <= 0) return;
  char name[32];
  std::snprintf(name, sizeof name, kPattern, frames_);
  render::write_png((std::filesystem::path(dir_) / name).string(), image);
  last_steps_ = steps;
  ++frames_;
}

render::MovieResult Recorder::stop() {
  if (!recording_) return {false, "not recording"};
  recording_ = false;
  if (frames_ == 0) return {false, "no frames were recorded (the run did not advance)"};
  return render::make_movie(dir_, kPattern, kFps, files::run_folder::movie(dir_).string());
}

}  // namespace crater::gui
