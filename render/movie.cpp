#include "render/movie.hpp"

#include <cstdio>
#include <filesystem>

#include "render/output_file.hpp"
#include "render/process.hpp"
#include "render/render_error.hpp"
#include "sim/io/atomic_file.hpp"

namespace fs = std::filesystem;

namespace crater::render {

namespace {

// The file name `pattern` gives for frame n. Only %d / %0Nd are expanded
// (what ffmpeg's image2 reader accepts), so no user text reaches printf.
std::string frame_name(const std::string& pattern, int n) {
  const auto pos = pattern.find('%');
  if (pos == std::string::npos) return pattern;
  std::size_t end = pos + 1;
  int width = 0;
  while (end < pattern.size() && pattern[end] >= '0' && pattern[end] <= '9') width = width * 10 + (pattern[end++] - '0');
  if (end >= pattern.size() || pattern[end] != 'd') return pattern;
  std::string digits = std::to_string(n);
  if (static_cast<int>(digits.size()) < width) digits.insert(0, static_cast<std::size_t>(width) - digits.size(), '0');
  return pattern.substr(0, pos) + digits + pattern.substr(end + 1);
}

}  // namespace

MovieResult make_movie(const std::string& frames_dir, const std::string& pattern, double fps,
                       const std::string& out_mp4) {
  if (!fs::is_directory(frames_dir)) return {false, "no movie: frames folder does not exist: " + frames_dir};
  bool have_first = false;
  for (int n = 0; n <= 4 && !have_first; ++n) have_first = fs::exists(fs::path(frames_dir) / frame_name(pattern, n));
  if (!have_first)
    return {false, "no movie: no frames matching " + pattern + " (numbered from 0..4) in " + frames_dir};
  if (!(fps > 0.0)) return {false, "no movie: frame rate must be positive, got " + std::to_string(fps)};
  const fs::path out_folder = fs::path(out_mp4).has_parent_path() ? fs::path(out_mp4).parent_path() : fs::path(".");
  if (!fs::is_directory(out_folder)) return {false, "no movie: output folder does not exist: " + out_folder.string()};
  const std::string ffmpeg = find_program("ffmpeg");
  if (ffmpeg.empty())
    return {false, "no movie: ffmpeg not found (apt-get install ffmpeg); the frames are kept in " + frames_dir};

  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  // The temporary keeps the extension ffmpeg picks the container by.
  const std::string part = sim::temporary_for(out_mp4, /*keep_extension=*/true).string();
  const std::string cmd = shell_quote(ffmpeg) + " -nostdin -hide_banner -loglevel error -y -framerate " + rate +
                          " -i " + shell_quote((fs::path(frames_dir) / pattern).string()) +
                          " -c:v libx264 -pix_fmt yuv420p -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2'" +
                          " -movflags +faststart " + shell_quote(part);
  CommandOutput run;
  try {
    run = run_captured(cmd);
  } catch (const std::exception& e) {
    return {false, std::string("no movie: ") + e.what()};
  }
  std::error_code ec;
  if (run.exit_code != 0 || !fs::exists(part) || fs::file_size(part, ec) == 0) {
    fs::remove(part, ec);
    return {false, "no movie: ffmpeg failed (exit " + std::to_string(run.exit_code) + "): " + run.output};
  }
  try {
    publish_output(part, out_mp4);
  } catch (const RenderError& e) {
    return {false, std::string("no movie: ") + e.what()};
  }
  return {true, "wrote " + out_mp4};
}

}  // namespace crater::render
