#pragma once
// Frame sequences to H.264 MP4 through the ffmpeg program. A missing ffmpeg is
// reported, not thrown: the frames are the real output and stay on disk.
#include <string>

namespace crater::render {

struct MovieResult {
  bool made = false;
  std::string message;  // what was written, or why not (ffmpeg's own words if it failed)
};

// Encodes frames_dir/pattern (printf-style, e.g. "frame_%05d.png", numbered
// from 0..4 as ffmpeg expects) at `fps` into out_mp4, via a temporary
// "out.<pid>.part.mp4" that is published on success. Odd frame sizes are padded to even ones (yuv420p needs them).
MovieResult make_movie(const std::string& frames_dir, const std::string& pattern, double fps,
                       const std::string& out_mp4);

}  // namespace crater::render
