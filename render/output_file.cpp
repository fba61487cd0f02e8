#include "render/output_file.hpp"

#include "render/render_error.hpp"
#include "sim/io/atomic_file.hpp"

namespace crater::render {

void write_output_file(const std::filesystem::path& path, std::string_view bytes) {
  try {
    sim::write_file_atomic(path, bytes);
  } catch (const sim::FileWriteError& e) {
    throw RenderError(e.what());
  }
}

void publish_output(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  try {
    sim::publish(temporary, target);
  } catch (const sim::FileWriteError& e) {
    throw RenderError(e.what());
  }
}

}  // namespace crater::render
