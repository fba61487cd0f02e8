#include "workbench/files/output_folder.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace crater::files {

namespace fs = std::filesystem;

void ensure_writable_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create output folder " + dir.string() + ": " + ec.message());
  if (!fs::is_directory(dir)) throw OutputError("output path " + dir.string() + " is not a folder");
  if (::access(dir.c_str(), W_OK) != 0)
    throw OutputError("output folder " + dir.string() + " is not writable: " + std::strerror(errno));
}

}  // namespace crater::files
