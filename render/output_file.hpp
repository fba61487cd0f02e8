#pragma once
// render/'s side of the one atomic write (sim/io/atomic_file.hpp): the same
// rules, with a failure reported as a RenderError like every other failure
// to draw, so a caller catches one type.
#include <filesystem>
#include <string_view>

namespace crater::render {

// sim::write_file_atomic; throws RenderError with its message (path first).
void write_output_file(const std::filesystem::path& path, std::string_view bytes);
// sim::publish (a temporary that gnuplot or ffmpeg wrote); throws RenderError.
void publish_output(const std::filesystem::path& temporary, const std::filesystem::path& target);

}  // namespace crater::render
