#pragma once
// "Record" in the Run panel: the scene view's images as numbered PNG frames
// in a folder, one per UI frame that shows a new simulation state (a paused
// run adds none, so the movie's time is the simulation's pacing, not the
// wall clock's), assembled into DIR/movie.mp4 by render::make_movie on stop.
#include <string>

#include "render/image.hpp"
#include "render/movie.hpp"

namespace crater::gui {

class Recorder {
 public:
  static constexpr double kFps = 30.0;
  // Creates `dir` and starts numbering from 0 (ffmpeg's %05d wants that).
  void start(const std::string& dir);
  // Writes the next frame if recording and `steps` (the state's step count)
  // differs from the last recorded one.
  void add(const render::Image& image, unsigned long long steps);
  // Ends the recording and encodes the movie (a missing ffmpeg is reported,
  // the frames stay).
  render::MovieResult stop();
  bool recording() const { return recording_; }
  int frames() const { return frames_; }
  const std::string& dir() const { return dir_; }

 private:
  bool recording_ = false;
  std::string dir_;
  int frames_ = 0;
  unsigned long long last_steps_ = ~0ull;
};

}  // namespace crater::gui
